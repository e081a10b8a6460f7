// A whole recording through the tracker: every camera of a rig, frame by frame, with
// progress reports and cancellation.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "vision/rig.hpp"
#include "vision/tracker.hpp"

namespace dp::vision {

struct CaptureCallbacks {
  // frames done and total (-1 if unknown); called after every multi-camera frame.
  std::function<void(long, long)> progress;
  // polled between images; true stops the capture with DP_ERR_CANCELLED.
  std::function<bool()> should_stop;
};

// Reads frame i of every camera (in camera order) as one multi-camera frame, until
// every source is exhausted. Throws as the sources and the tracker do, CANCELLED.
std::unique_ptr<Tracker> run_capture(const std::vector<RigCamera> &rig, const MarkerLayout &layout,
                                     const TrackerOptions &options, const CaptureCallbacks &callbacks = {});

}  // namespace dp::vision
