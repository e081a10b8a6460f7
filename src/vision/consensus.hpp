// Cross-camera consistency of one object in one frame: the fused pose must reproject
// into every camera that saw the object within a gate. A camera that does not is
// dropped for the frame and the pose fused again; what is kept must be a strict
// majority of the cameras (with two that disagree, nobody can tell which is right), and
// a lone camera's own fit must be within the gate too. Otherwise the object is
// rejected for the frame: missing, never a guess.
#pragma once

#include <string>
#include <vector>

#include "vision/object_pose.hpp"

namespace dp::vision {

// How one camera's view of the object fared.
struct CameraCheck {
  size_t camera = 0;
  double rms_px = 0;     // median per-marker RMS of its corners at the final pose
  bool dropped = false;  // disagreed with the pose of the others
  // For a dropped camera (diagnosis): the camera's own fit, and the world_T_camera at
  // which its own fit would agree with the others (when the others found a pose).
  bool own_found = false;
  double own_rms_px = 0;
  bool has_implied = false;
  Isometry implied_world_T_camera = Isometry::Identity();
};

struct ConsensusEstimate {
  ObjectEstimate estimate;          // found == false when nothing or rejected
  std::vector<CameraCheck> checks;  // one per camera that saw the object
  bool rejected = false;            // seen, but no fit within the gate / no majority
};

// estimate_object over the views, then the gate above (gate_px > 0).
ConsensusEstimate estimate_with_consensus(const std::vector<Camera> &cameras,
                                          const MarkerObject &object,
                                          const std::vector<ViewObservation> &views,
                                          const Isometry *prior, const PoseOptions &options,
                                          double gate_px);

}  // namespace dp::vision
