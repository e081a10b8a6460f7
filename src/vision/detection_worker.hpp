// Marker detection under a call's time limit and should_stop.
//
// Detection cannot be polled finely enough on the calling thread: OpenCV's threshold and
// contour passes (and its AprilTag quad search) are single calls that take up to about a
// second on a 1 MP noise image. So the detection runs on a worker thread, and the calling
// thread waits for it, polling the call's limits (and so the user's should_stop, which
// only ever runs on the calling thread) every half millisecond. When the limits say stop,
// the call returns at once; the worker is told to stop and ends at the next step of the
// detection (vision/aruco_stages.hpp), having touched nothing of the caller's: it owns
// copies of everything it reads. At most kMaxDetectionWorkers workers run at a time; a
// call that finds them all busy (abandoned detections still finishing their step) waits
// for one, under its own limits.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "core/deadline.hpp"
#include "vision/aruco_stages.hpp"
#include "vision/detector.hpp"

namespace dp::vision {

constexpr size_t kMaxDetectionWorkers = 8;

using DetectionWork = std::function<std::vector<MarkerDetection>(const DetectionStop &stop)>;

// work(stop) on a worker thread; its result, or its exception rethrown. Throws TIMEOUT /
// CANCELLED (limits; the message says what was waited for), OUT_OF_MEMORY (no thread
// could be started). work must own what it uses (it may outlive this call) and poll stop.
std::vector<MarkerDetection> detect_on_worker(DetectionWork work, CallLimits &limits);

// Detection workers alive now, finished or not (for tests: an abandoned one ends).
size_t detection_workers_running();

// Blocks until no detection worker is alive (for tests; also done at process exit).
void wait_for_detection_workers();

}  // namespace dp::vision
