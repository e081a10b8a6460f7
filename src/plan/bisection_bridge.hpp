// Joining two nearby free poses in a narrow passage without a sampling planner. Between
// neighbouring key poses inside a groove or a mortise the straight edge often grazes
// the walls because of the small rotation and offset differences that tremor leaves:
// a sampling planner then has to find a thin 6-D tunnel, which can take seconds. The
// bridge bisects instead: if a -> b is blocked, its midpoint is repaired to the nearest
// free pose (free_pose_search.hpp, tiny shells first) and both halves are joined the
// same way, down to max_depth levels (at most 2^max_depth edges). The repair tries the
// midpoint's position with either end's rotation first (turn where there is room, then
// slide), then a search in tiny shells. Every edge is checked by the setup's certified
// motion check. Deterministic for a seed.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>

#include "core/stop_check.hpp"
#include "plan/path_postprocess.hpp"
#include "plan/se3_setup.hpp"

namespace dp::plan {

struct BridgeOptions {
  int max_depth = 6;
  // Midpoint repair: shells from first_radius, growing by 1.5, up to max_radius or
  // radius_fraction of the edge's length (distance units), whichever is smaller.
  double first_radius = 5e-5;
  double max_radius = 2e-3;
  double radius_fraction = 0.25;
  int samples_per_shell = 24;
};

// The path a ... b (a and b included), or nothing if the bisection did not close, or
// `stop` fired.
std::optional<Path> bridge_by_bisection(const Se3Setup &setup, const Eigen::Isometry3d &a,
                                        const Eigen::Isometry3d &b, std::uint64_t seed,
                                        const StopCheck &stop,
                                        const BridgeOptions &options = BridgeOptions());

}  // namespace dp::plan
