// The OMPL SE(3) setup for the held part: position bounds, the rotation/translation
// weighting of the distance, a state validity checker over a PoseValidity function and
// a motion validator with a resolution in metres and radians.
//
// Distance. OMPL's SE(3) distance is w_t |dp| + w_r acos|q1.q2|, and acos|q1.q2| is half
// the rotation angle. We set w_t = 1 and w_r = 2 L, so the distance is |dp| + L theta:
// one radian counts like L metres. With L the part's radius (largest distance of a point
// of the part from its frame origin) the distance bounds how far any point of the part
// moves, which is what a clearance of a few millimetres cares about. The default
// L = 0.05 m suits hand-sized parts (about 10 cm across); set it from the mesh.
//
// Samplers. The space's sampler allocator is replaced by SeededStateSampler streams
// derived from seed_samplers(seed), so every OMPL planner that samples through the
// space is reproducible from our seed, not from OMPL's process-wide one.
#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>

#include "geometry/collision_world.hpp"
#include "geometry/task_constraints.hpp"

namespace dp::plan {

// True if the part at this pose is collision-free. Called from one thread at a time.
using PoseValidity = std::function<bool(const Eigen::Isometry3d &)>;

struct Se3Options {
  Eigen::Vector3d position_min{-1.0, -1.0, -1.0};  // bounds of the part's origin (m)
  Eigen::Vector3d position_max{1.0, 1.0, 1.0};
  double rotation_length = 0.05;  // L (m per rad), see above
  // Certified edge checks: consecutive checked poses of an edge are so close that no
  // point of the part moves more than `resolution` (m) between them. With linear
  // position and constant-speed slerp, a point at distance <= R from the part's origin
  // moves at most (|dp| + R theta) / n per step of an edge cut into n steps, so
  // n = ceil((|dp| + R theta) / resolution). R = part_radius (0: rotation_length).
  double resolution = 1e-4;
  double part_radius = 0;
  // Optional: the box (object frame) around every point of the part. When set (not
  // empty), a point's motion by a rotation is bounded by its distance from the rotation's
  // axis, at most that of the farthest box corner, instead of part_radius: a long shaft
  // turned about its own axis sweeps its few millimetres of radius, not its length.
  Eigen::Vector3d part_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d part_max = Eigen::Vector3d::Zero();
  // Optional extra caps (0 = none): translation (m) and rotation (rad) per step.
  double max_step_m = 0;
  double max_step_rad = 0;
  // Optional task constraints (rotation ranges, locked axes): states outside them are
  // invalid and samplers draw inside them.
  std::shared_ptr<const ConstraintFrame> constraints;
};

// The part radius the certification uses: part_radius, or rotation_length when 0.
double certified_radius(const Se3Options &options);

// The largest distance of a point of the part from the line through its origin along
// `body_axis` (unit, object frame): by the part box's corners when it is set, never more
// than certified_radius(). A rotation by theta about that axis moves no point farther
// than this times theta.
double radius_about(const Se3Options &options, const Eigen::Vector3d &body_axis);

// A lower bound on the distance from the part at a pose to the nearest obstacle (m, 0
// when colliding), given a cap: the caller only needs to know whether the distance
// reaches `cap`, so any value >= cap may be returned when it does (CollisionWorld::
// clearance returns cap and skips every pair that far apart; cap may be infinite). With
// one, edge checks are certified by the clearance (conservative advancement,
// se3_motion_validator.hpp), proven down to 1e-4 x resolution of motion, and shortcuts
// can keep a margin.
using PoseClearance = std::function<double(const Eigen::Isometry3d &, double cap)>;

// Where the part at a pose nears the obstacles (CollisionWorld::near_points): the pairs
// of nearest points within `reach` (m); false when the pose collides. Optional: it lets
// compliant_slide.hpp follow contacts.
using PoseNearPoints =
    std::function<bool(const Eigen::Isometry3d &, double reach, std::vector<NearPoints> &)>;

// Throws dp::Error (OUT_OF_RANGE / NOT_FINITE) naming the bad field.
void validate_options(const Se3Options &options);

// What the checker and the motion validator share: bounds, the user function, the
// count of its calls, and an interrupt hook that lets long edge checks end early.
class PoseChecker {
 public:
  PoseChecker(const Se3Options &options, PoseValidity validity, PoseClearance clearance = {});

  bool in_bounds(const Eigen::Vector3d &p) const;
  // Bounds, then the user function (counted). Out of bounds costs no call.
  bool valid(const Eigen::Isometry3d &pose) const;
  // The user function only, for poses known to be inside the (convex) bounds.
  bool valid_inside(const Eigen::Isometry3d &pose) const;

  std::uint64_t calls() const { return calls_.load(std::memory_order_relaxed); }

  // The clearance function (distance queries, counted as calls); empty if not given.
  bool has_clearance() const { return static_cast<bool>(clearance_); }
  // The clearance, or a value >= cap when it is at least cap (PoseClearance).
  double clearance(const Eigen::Isometry3d &pose,
                   double cap = std::numeric_limits<double>::infinity()) const;
  // The near-points function (counted as a call); empty if not set.
  void set_near_points(PoseNearPoints f) { near_points_ = std::move(f); }
  bool has_near_points() const { return static_cast<bool>(near_points_); }
  bool near_points(const Eigen::Isometry3d &pose, double reach, std::vector<NearPoints> &out) const;

  // Extra validity of a whole state (task constraints); poses on edges are not asked.
  void set_state_filter(std::function<bool(const Eigen::Isometry3d &)> filter) {
    state_filter_ = std::move(filter);
  }
  bool state_allowed(const Eigen::Isometry3d &pose) const {
    return !state_filter_ || state_filter_(pose);
  }

  // While set, edge checks poll `hook` every few poses and fail when it returns true
  // (planning is ending). interrupted() tells such a failure from a collision.
  void set_interrupt(std::function<bool()> hook);
  const std::function<bool()> &interrupt_hook() const { return interrupt_; }
  bool poll_interrupt() const;
  bool interrupted() const { return interrupted_.load(std::memory_order_relaxed); }
  void clear_interrupted() { interrupted_.store(false, std::memory_order_relaxed); }

  const Se3Options &options() const { return options_; }

 private:
  Se3Options options_;
  PoseValidity validity_;
  PoseClearance clearance_;
  PoseNearPoints near_points_;
  std::function<bool(const Eigen::Isometry3d &)> state_filter_;
  std::function<bool()> interrupt_;
  mutable std::atomic<std::uint64_t> calls_{0};
  mutable std::atomic<bool> interrupted_{false};
};

// Conversions between OMPL SE(3) states and poses (quaternion normalised on read).
Eigen::Isometry3d pose_of(const ompl::base::State *state);
void write_pose(const Eigen::Isometry3d &pose, ompl::base::State *state);

class Se3Setup {
 public:
  // Throws dp::Error for bad options or an empty validity function.
  Se3Setup(const Se3Options &options, PoseValidity validity, PoseClearance clearance = {});

  const ompl::base::SpaceInformationPtr &si() const { return si_; }
  const std::shared_ptr<ompl::base::SE3StateSpace> &space() const { return space_; }
  const Se3Options &options() const { return checker_->options(); }
  PoseChecker &checker() const { return *checker_; }

  // A SimpleSetup over the same space information (for users of OMPL's own tools).
  std::shared_ptr<ompl::geometric::SimpleSetup> simple_setup() const;

  bool in_bounds(const Eigen::Isometry3d &pose) const;
  bool is_valid(const Eigen::Isometry3d &pose) const;  // bounds + validity, counted
  // The straight edge (linear position, slerp rotation) at the validator's resolution.
  bool check_motion(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b) const;
  // As check_motion, and every pose of the edge keeps at least `margin` (m) from the
  // obstacles (needs a clearance function; margin 0 is check_motion).
  bool check_motion_clear(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b,
                          double margin) const;
  double distance(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b) const;

  std::uint64_t validity_calls() const { return checker_->calls(); }

  // Restarts the sampler streams: the k-th sampler allocated after this call is seeded
  // with mix_seed(seed, k).
  void seed_samplers(std::uint64_t seed);

 private:
  struct SamplerSeeds {
    std::atomic<std::uint64_t> base{0}, next{0};
  };
  std::shared_ptr<PoseChecker> checker_;
  std::shared_ptr<SamplerSeeds> seeds_;
  std::shared_ptr<ompl::base::SE3StateSpace> space_;
  ompl::base::SpaceInformationPtr si_;
};

// Distance |dp| + L theta between two poses (theta: rotation angle in [0, pi]).
double se3_distance(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b, double rotation_length);

// While alive, the checker's edge checks poll `hook`; restores the previous hook on exit.
class InterruptScope {
 public:
  InterruptScope(PoseChecker &checker, std::function<bool()> hook);
  ~InterruptScope();
  InterruptScope(const InterruptScope &) = delete;
  InterruptScope &operator=(const InterruptScope &) = delete;

 private:
  PoseChecker &checker_;
  std::function<bool()> previous_;
};

}  // namespace dp::plan
