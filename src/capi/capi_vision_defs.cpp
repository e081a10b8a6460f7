// The vision stage's *_def_init functions. In the core, not in libdemoplan-vision
// (capi/vision_module.hpp): filling a def needs no OpenCV, and task files and bindings
// fill them without loading the vision module.
#include <cstring>

#include "demoplan.h"

extern "C" {

void dp_detect_def_init(dp_detect_def *def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  def->dictionary = "DICT_6X6_250";
  def->refinement = DP_CORNERS_EDGES;
  def->time_limit_s = DP_NO_TIME_LIMIT;
  def->detector = DP_DETECTOR_AUTO;
}

void dp_tracker_def_init(dp_tracker_def *def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  def->refinement = DP_CORNERS_EDGES;
  def->tracking = 1;
  def->sync_tolerance_s = 0.008;
  def->huber_px = 1.5;
  def->outlier_marker_px = 4.0;
  def->reprojection_gate_px = 4.0;
  def->max_marker_distance_m = 10.0;
  def->time_limit_s = DP_NO_TIME_LIMIT;
  def->detector = DP_DETECTOR_AUTO;
}

void dp_calibration_def_init(dp_calibration_def *def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  def->squares_x = 5;
  def->squares_y = 7;
  def->square_m = 0.04;
  def->marker_m = 0.02;
  def->dictionary = "DICT_6X6_250";
  def->min_corners = 8;
  def->time_limit_s = DP_NO_TIME_LIMIT;
  def->should_stop = nullptr;
  def->user = nullptr;
}

}  // extern "C"
