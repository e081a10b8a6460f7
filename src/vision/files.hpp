// File checks shared by the vision loaders, so that every missing or unreadable input
// is DP_ERR_IO with the same wording.
#pragma once

#include <string>

namespace dp::vision {

// Throws IO unless `path` is an existing, readable regular file. `what` names it
// ("calibration file", "image").
void require_readable_file(const std::string &path, const std::string &what);

// Whole file as text. Throws IO.
std::string read_text_file(const std::string &path, const std::string &what);

}  // namespace dp::vision
