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

// Runs every camera's frames through a tracker in time order, paired by the rule of
// sync.hpp, then checks the rig (Tracker::check_consistency). Throws as the sources and
// the tracker do, BAD_TIMESTAMPS (check_stream_durations, before any frame is read; a
// timestamps file whose count differs from the frames), INCONSISTENT, CANCELLED.
std::unique_ptr<Tracker> run_capture(const std::vector<RigCamera> &rig, const MarkerLayout &layout,
                                     const TrackerOptions &options,
                                     const CaptureCallbacks &callbacks = {});

}  // namespace dp::vision
