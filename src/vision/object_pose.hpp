// Pose of one marker object in one frame, from every camera that sees some of its
// markers.
//
// Per camera, the corners of all visible markers of the object give candidate poses:
// one marker -> SOLVEPNP_IPPE_SQUARE (both planar solutions), several coplanar markers
// -> SOLVEPNP_IPPE (both), markers on several faces -> SOLVEPNP_SQPNP (unique).
// (cv::aruco::estimatePoseSingleMarkers is avoided: it returns NaN with IPPE_SQUARE
// in OpenCV 4.6.) When IPPE's best fit is poor -- it fails within 1e-6 rad of a half
// turn, a marker squarely facing the camera -- SQPnP's pose is a candidate too. Every
// candidate of every camera seeds a refinement over all cameras (fusion.hpp); the
// lowest cost wins, so a wrong planar flip in one camera is voted down by the others.
// When the best alternative fits nearly as well (one camera, one planar face, far away)
// the choice is ambiguous: the candidate closest to the previous pose of the object
// wins, and the confidence is halved.
#pragma once

#include <array>
#include <vector>

#include "vision/camera.hpp"
#include "vision/fusion.hpp"
#include "vision/marker_objects.hpp"

namespace dp::vision {

// The corners of one detected marker of the object, in one camera.
struct MarkerObservation {
  size_t marker = 0;  // index into MarkerObject::markers
  std::array<Eigen::Vector2d, 4> corners;
  bool refined = true;  // MarkerDetection::refined
};

// What one camera saw of the object.
struct ViewObservation {
  size_t camera = 0;  // index into the camera list
  std::vector<MarkerObservation> markers;
};

struct PoseOptions {
  RefineOptions refine;
  // An alternative pose is a plausible one if its RMS is below
  // max(ambiguity_ratio * best RMS, best RMS + ambiguity_gap_px).
  double ambiguity_ratio = 2.5;
  double ambiguity_gap_px = 0.5;
  // A marker whose RMS after refinement exceeds this is dropped and the pose refined
  // again (occlusion or a misread id), if markers remain.
  double outlier_marker_px = 4.0;
};

struct ObjectEstimate {
  bool found = false;  // false: no camera saw the object in this frame
  Isometry world_T_object = Isometry::Identity();
  double rms_px = 0;
  double confidence = 0;                      // 0..1, see estimate_object
  int cameras = 0, markers = 0, corners = 0;  // used in the final fit
  int rejected_markers = 0;
  bool ambiguous = false;
  double sigma_position_m = 0, sigma_rotation_rad = 0;
};

// camera_T_object poses of cv::solvePnPGeneric with pnp_method (a cv::SolvePnPMethod),
// finite ones only, ordered by their reprojection RMS in pixels; when the best is worse
// than 0.5 px (IPPE fails near a half turn, see above), SQPnP's pose too if it is new.
// Empty for corners the solvers refuse (collinear, too few).
std::vector<Isometry> pnp_candidates(const Camera &camera, const std::vector<cv::Point3d> &obj,
                                     const std::vector<cv::Point2d> &img, int pnp_method);

// Candidate camera_T_object poses from one camera's corners, best fit first (1 to 3:
// IPPE's two planar solutions, SQPnP's when they fit poorly).
std::vector<Isometry> view_candidates(const Camera &camera, const MarkerObject &object,
                                      const std::vector<MarkerObservation> &markers);

// The object's pose from all views (cameras without observations may be omitted).
// `prior` (may be null) is a recent world_T_object used to resolve ambiguity.
// confidence = inlier fraction * 1 / (1 + (rms / huber)^2), halved when ambiguous.
ObjectEstimate estimate_object(const std::vector<Camera> &cameras, const MarkerObject &object,
                               const std::vector<ViewObservation> &views, const Isometry *prior,
                               const PoseOptions &options = {});

// Rotation angle (rad) between two poses.
double rotation_distance(const Isometry &a, const Isometry &b);

}  // namespace dp::vision
