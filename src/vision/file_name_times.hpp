// Frame times read from image file names ("timestamps": {"from": "file_names"} in a rig
// file): capture programs often name each frame by its clock, e.g. cam0_1702890000.125.png
// or frame_000042_1702890000125.jpg.
#pragma once

#include <string>
#include <vector>

namespace dp::vision {

// Per file (in the given order), the last number in its name without the extension
// (digits, optionally with a decimal fraction), times `unit_s` seconds. Throws PARSE for
// a name without a number and BAD_TIMESTAMPS for times that do not strictly increase,
// naming the files; `what` names the camera in messages.
std::vector<double> times_from_file_names(const std::vector<std::string> &files, double unit_s,
                                          const std::string &what);

// "s", "ms", "us", "ns" in seconds; throws UNKNOWN_NAME naming `field`.
double time_unit_seconds(const std::string &unit, const std::string &field);

}  // namespace dp::vision
