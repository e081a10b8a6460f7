#include "vision/capture.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "vision/frame_source.hpp"

namespace dp::vision {

std::unique_ptr<Tracker> run_capture(const std::vector<RigCamera> &rig, const MarkerLayout &layout,
                                     const TrackerOptions &options, const CaptureCallbacks &callbacks) {
  std::vector<Camera> cameras;
  std::vector<std::unique_ptr<FrameSource>> sources;
  long total = 0;
  for (const RigCamera &rc : rig) {
    cameras.push_back(rc.camera);
    sources.push_back(rc.video.empty() ? open_image_folder(rc.images, rc.fps) : open_video(rc.video, rc.fps));
    const long n = sources.back()->count();
    total = n < 0 || total < 0 ? -1 : std::max(total, n);
  }
  auto tracker = std::make_unique<Tracker>(cameras, layout, options);
  std::vector<bool> done(sources.size(), false);
  std::vector<long> delivered(sources.size(), 0);
  cv::Mat gray;
  double t = 0;
  for (long frame = 0;; ++frame) {
    bool any = false;
    for (size_t c = 0; c < sources.size(); ++c) {
      if (callbacks.should_stop && callbacks.should_stop())
        throw Error(DP_ERR_CANCELLED, "capture cancelled after " + std::to_string(frame) + " frames");
      if (done[c]) continue;
      if (!sources[c]->next(gray, t)) {
        done[c] = true;
        continue;
      }
      tracker->push_frame(c, t, gray);
      ++delivered[c];
      any = true;
    }
    if (!any) break;
    if (callbacks.progress) callbacks.progress(frame + 1, total);
  }
  // A source that gave nothing (an undecodable or empty video) is an error, not a
  // capture of 0 frames.
  for (size_t c = 0; c < sources.size(); ++c)
    require(delivered[c] > 0, DP_ERR_PARSE,
            "camera " + std::to_string(c) + ": no frame could be read from '" + sources[c]->name() +
                "' (undecodable, empty or not a video OpenCV reads)");
  tracker->flush();
  return tracker;
}

}  // namespace dp::vision
