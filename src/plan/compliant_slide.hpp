// Contact-following motion: the held part moved toward a target pose in small steps,
// each step the motion nearest to "straight at the target" that keeps every nearby
// surface pair from closing below a small gap. It does in planning what compliance does
// in a worker's hand or a force-controlled robot: a part pressed sideways in a tube
// slides along its wall instead of stopping, a part rotated in a mortise shifts about the
// contact instead of jamming. A sampling planner has to find such motions in a tunnel a
// fraction of a millimetre wide in four of six dimensions; the slide follows them.
//
// Each step: the pairs of nearest points of object and obstacle triangles within `reach`
// (CollisionWorld::near_points), each a linear constraint n . (v + w x r) >= keep - d on
// the step's translation v and rotation w (n the pair's direction from obstacle to
// object, d its gap, r the object point from the part's origin); the step is the
// least-squares projection of the whole way to the target onto those half-spaces (a QP, solved
// by dual coordinate ascent), cut so that no point of the part moves farther than `step`
// (|v| + rho |w|, rho the part's radius about the rotation axis, radius_about()); the
// reach is at least step + keep, so a pair beyond it cannot close in one step. Every step
// is a certified edge (Se3Setup::check_motion) inside the bounds and task constraints; a
// step the linearisation got wrong is halved. The step doubles after a step that passed
// whole (up to max_step) and shrinks to the size that passed otherwise. The slide
// ends at the target (its last edge straight to it), or when it makes no progress for
// `patience` steps, or at the stop.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "core/stop_check.hpp"
#include "plan/path_postprocess.hpp"
#include "plan/se3_setup.hpp"

namespace dp::plan {

struct SlideOptions {
  double step = 2e-4;            // m: largest motion of any point of the part per step at first
  double max_step = 1.6e-3;      // m: the step doubles after each whole step, up to this
  double reach = 8e-4;           // m: surface pairs nearer than this constrain a step (> step)
  double keep = 3e-5;            // m: gap every constrained pair keeps
  std::size_t max_points = 256;  // nearest pairs used per step
  int patience = 10;             // steps without progress before giving up
  double progress = 0.05;        // a step must bring the target this fraction of `step` nearer
  double finish = 2e-3;          // distance (|dp| + L theta) from which the straight edge is tried
  // Steps at most length_factor x (start-target distance / step) + 20, and max_steps:
  // a slide that wanders that far is not following a contact any more.
  double length_factor = 3.0;
  int max_steps = 4000;
};

struct SlideResult {
  Path path;  // from the start pose; every edge certified
  bool reached = false;
  bool stopped = false;  // the stop check fired
  std::string why;       // how it ended
};

// `from` must be valid. Needs the setup's near-points function (Se3Setup::checker()
// .has_near_points()); without it the result is just `from`, not reached.
SlideResult slide_toward(const Se3Setup &setup, const Eigen::Isometry3d &from,
                         const Eigen::Isometry3d &target, const StopCheck &stop,
                         const SlideOptions &options = SlideOptions());

}  // namespace dp::plan
