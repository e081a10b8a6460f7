// Input files: only regular files are read, and none larger than the cap of its kind.
// A FIFO without a writer would block a plain open() forever and /dev/zero never ends,
// so the type and size are checked with stat() before anything opens the file, and the
// file is then opened with O_NONBLOCK and checked again with fstat() (it may have been
// replaced in between). Every loader reachable from the C API goes through here.
#pragma once

#include <cstdint>
#include <string>

#include "demoplan.h"

namespace dp {

// Throws DP_ERR_IO naming `what` ("scene file", "calibration file") and the path unless
// `path` is an existing regular file (symbolic links followed) of at most max_bytes.
// For loaders that hand the path to a library which opens it itself (assimp, OpenCV).
void require_input_file(const std::string &path, const std::string &what, std::uint64_t max_bytes);

// The whole file, after the checks of require_input_file; reads at most max_bytes.
// Throws DP_ERR_IO.
std::string read_input_file(const std::string &path, const std::string &what,
                            std::uint64_t max_bytes);

}  // namespace dp
