// Isolated loading of untrusted files. Third-party parsers (assimp for meshes,
// cv::FileStorage for calibration files) crash, hang or allocate without bound on hostile
// input, and demoplan runs inside cell controllers, so by default they run in a
// short-lived helper process, installed next to the library: demoplan-mesh-loader
// (assimp) and demoplan-calibration-loader (OpenCV), apart so that a mesh load does not
// pay for loading OpenCV's libraries. The helper
// limits its own CPU time and address space, the caller adds a wall-clock limit, and the
// result comes back over a pipe in one bounded frame. A crash, a hang or a limit becomes
// DP_ERR_PARSE naming the file and what happened; the caller's process is never touched.
//
// The helper is started with posix_spawn (no code of ours runs between fork and exec, so
// a multi-threaded host is safe) and looked for in $DEMOPLAN_LOADER_DIR alone when set,
// else in <directory of the library>/demoplan/, in the installed folder compiled in, and
// (for the build tree's statically linked test programs) in the build tree's folder.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/deadline.hpp"
#include "demoplan.h"

namespace dp {

struct LoaderLimits {
  double time_s = 30;                       // wall clock; the CPU-time limit is 1 s above it
  std::uint64_t memory_bytes = 4ull << 30;  // address space (under ASan: RSS, one allocation)
};

// False when DEMOPLAN_ISOLATION is 0, off, no or false: the parsers then run in the
// caller's process (trusted files, or speed). Anything else, or unset, is true.
bool isolation_enabled();

// The default limits, overridden by DEMOPLAN_LOADER_TIME_LIMIT_S (seconds, > 0) and
// DEMOPLAN_LOADER_MEMORY_LIMIT_MB (MiB, >= 64). Throws OUT_OF_RANGE for a malformed value.
LoaderLimits loader_limits();

// Path of the helper executable `name`. Throws UNSUPPORTED naming the places looked at.
std::string find_loader(const std::string &name);

// Runs `loader kind file args...` under `limits` and returns the payload of its reply.
// `what` names the file in messages ("mesh file 'a.ply'"). Throws PARSE for a crash,
// a signal, a limit or a malformed reply, IO when the helper cannot be started, and the
// helper's own error (its status and message) when it rejected the file.
// `call` (may be null) is the calling C function's limits, polled every millisecond
// while the helper works: when they say stop the helper is killed and TIMEOUT or
// CANCELLED thrown (the helper's own time limit stays PARSE: it is about the file).
std::string run_isolated(const std::string &loader, const LoaderLimits &limits,
                         const std::string &kind, const std::string &file,
                         const std::vector<std::string> &args, const std::string &what,
                         CallLimits *call = nullptr);

// run_isolated with find_loader(loader) and loader_limits().
std::string run_isolated(const char *loader, const std::string &kind, const std::string &file,
                         const std::vector<std::string> &args, const std::string &what,
                         CallLimits *call = nullptr);

// ---- the helper's side ----------------------------------------------------------

constexpr const char *mesh_loader = "demoplan-mesh-loader";
constexpr const char *calibration_loader = "demoplan-calibration-loader";
// The environment variable that hands the caller's input size caps to a helper.
constexpr const char *input_limits_variable = "DEMOPLAN_INPUT_LIMITS";

// The descriptor the reply is written to, and the exit code that means "out of memory".
constexpr int loader_reply_fd = 3;
constexpr int loader_exit_out_of_memory = 3;
// Under ASan builds: the exit code of an ASan or UBSan report in a helper.
constexpr int loader_exit_sanitizer = 86;

// Writes one reply frame to loader_reply_fd. Returns false when the write failed.
bool write_loader_reply(dp_status status, const std::string &message, const std::string &payload);

}  // namespace dp
