// The sizes of the first released version of the def structs that later versions
// appended to: read_def (barrier.hpp) accepts a caller's struct from this size up.
#pragma once

#include <cstddef>

#include "demoplan.h"

namespace dp::capi {

constexpr size_t rank_def_v1_size = offsetof(dp_rank_def, time_limit_s);
constexpr size_t plan_def_v1_size = offsetof(dp_plan_def, split_try_time);
constexpr size_t robot_plan_def_v1_size = offsetof(dp_robot_plan_def, velocity_scaling);

}  // namespace dp::capi
