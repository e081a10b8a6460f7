// A camera's timestamps file: one time in seconds per frame, in frame order (blank
// lines and lines starting with '#' ignored), strictly increasing.
#pragma once

#include <string>
#include <vector>

namespace dp::vision {

// Throws IO (missing, unreadable), PARSE (a line that is not one number, naming the
// line), NOT_FINITE, BAD_TIMESTAMPS (not strictly increasing, naming the line),
// TOO_FEW_POSES (no time at all). `what` names the camera in messages.
std::vector<double> load_timestamps(const std::string &path, const std::string &what);

}  // namespace dp::vision
