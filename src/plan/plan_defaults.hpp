// The defaults of the planning options, defined once. GuidedOptions and
// ObjectPlanOptions start from them, dp_plan_def_init copies ObjectPlanOptions', and the
// CLI and the Python binding start from dp_plan_def_init, so a default changed here
// changes everywhere (a test compares dp_plan_def_init with these).
#pragma once

#include <cstddef>
#include <cstdint>

namespace dp::plan::defaults {

constexpr const char *planner = "DDRRTConnect";
constexpr std::uint64_t seed = 1;
constexpr double segment_time = 5.0;       // t_e (s)
constexpr double time_limit = 30.0;        // whole call (s)
constexpr double first_try_time = 0.005;   // s, the unguided first try
constexpr double budget_growth = 2.0;      // attempt budgets grow by this per failure
constexpr double split_try_time = 0;       // 0: split a segment at once
constexpr double range = 0;                // 0: each planner's own
constexpr double resolution = 1e-4;        // m, certified edge checks
constexpr double clearance_margin = 1e-4;  // m, kept by shortcut edges
constexpr std::size_t max_candidates = 10;
constexpr double min_separation_s = 0.2;
constexpr double free_pose_radius = 0.005;  // m (|dp| + L theta)

}  // namespace dp::plan::defaults
