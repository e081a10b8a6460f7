// File checks shared by the vision loaders, so that every missing or unreadable input
// is DP_ERR_IO with the same wording (core/input_file.hpp: regular files only, a size
// cap per kind of file).
#pragma once

#include <cstdint>
#include <string>

namespace dp::vision {

// Throws IO unless `path` is an existing, readable regular file of at most max_bytes.
// `what` names it ("calibration file", "image").
void require_readable_file(const std::string &path, const std::string &what,
                           std::uint64_t max_bytes);

// Whole file as text. Throws IO.
std::string read_text_file(const std::string &path, const std::string &what,
                           std::uint64_t max_bytes);

}  // namespace dp::vision
