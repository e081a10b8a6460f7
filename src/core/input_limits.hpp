// The size cap of each input kind (DP_INPUT_* of demoplan.h), set process-wide by
// dp_set_input_limit: files reach the loaders from many calls without a def struct
// (dp_demo_load_csv, dp_scene_load) and nested in other files (a scene's meshes, a task's
// CSV and URDF, a rig's calibrations), so one policy per process is what an integrator
// can set once and rely on. Atomics: any thread may read or set them at any time.
#pragma once

#include <cstdint>
#include <string>

#include "demoplan.h"

namespace dp {

// The cap of `kind` in bytes (DP_MAX_* until set). kind must be a DP_INPUT_* value.
std::uint64_t input_limit(int32_t kind);

// Sets the cap (0: the default again). Throws UNKNOWN_NAME for an unknown kind.
void set_input_limit(int32_t kind, std::uint64_t max_bytes);

// All caps as "v1,v2,...", for the isolated loader's helpers, and back (ignores text it
// cannot parse: the helper then keeps the defaults, which only ever reject more).
std::string encode_input_limits();
void apply_input_limits(const std::string &text);

}  // namespace dp
