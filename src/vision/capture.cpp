#include "vision/capture.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "vision/frame_source.hpp"
#include "vision/sync.hpp"

namespace dp::vision {

namespace {

// One camera's frames with their times (timestamps file or index / fps).
struct CameraStream {
  std::unique_ptr<FrameSource> source;
  const std::vector<double> *timestamps = nullptr;  // null: index / fps
  std::string camera;
  cv::Mat image;
  double t = 0;
  long delivered = 0;
  bool ready = false;  // `image` holds the next frame

  void advance() {
    double t_index = 0;
    ready = source->next(image, t_index);
    if (!ready) {
      require(!timestamps || static_cast<size_t>(delivered) == timestamps->size(),
              DP_ERR_BAD_TIMESTAMPS,
              camera + ": '" + source->name() + "' has " + std::to_string(delivered) +
                  " frames but its timestamps file " +
                  std::to_string(timestamps ? timestamps->size() : 0) + " times");
      return;
    }
    require(
        !timestamps || static_cast<size_t>(delivered) < timestamps->size(), DP_ERR_BAD_TIMESTAMPS,
        camera + ": '" + source->name() + "' has more frames than the " +
            std::to_string(timestamps ? timestamps->size() : 0) + " times of its timestamps file");
    t = timestamps ? (*timestamps)[static_cast<size_t>(delivered)] : t_index;
    ++delivered;
  }
};

}  // namespace

std::unique_ptr<Tracker> run_capture(const std::vector<RigCamera> &rig, const MarkerLayout &layout,
                                     const TrackerOptions &options,
                                     const CaptureCallbacks &callbacks) {
  std::vector<Camera> cameras;
  std::vector<CameraStream> streams;
  std::vector<StreamTiming> timing;
  long total = 0;
  for (const RigCamera &rc : rig) {
    cameras.push_back(rc.camera);
    CameraStream s;
    s.source = rc.video.empty() ? open_image_folder(rc.images, rc.fps)
                                : open_video(rc.video, rc.fps, rc.video_times);
    s.timestamps = rc.timestamps.empty() ? nullptr : &rc.timestamps;
    s.camera = rc.camera.name;
    const long n = s.source->count();
    if (s.timestamps && n >= 0)
      require(static_cast<size_t>(n) == rc.timestamps.size(), DP_ERR_BAD_TIMESTAMPS,
              s.camera + ": '" + s.source->name() + "' has " + std::to_string(n) +
                  " frames but its timestamps file " + std::to_string(rc.timestamps.size()) +
                  " times");
    timing.push_back(StreamTiming{s.camera, s.source->name(), n, rc.fps,
                                  s.timestamps != nullptr || rc.video_times});
    total = n < 0 || total < 0 ? -1 : std::max(total, n);
    streams.push_back(std::move(s));
  }
  // Before any frame is decoded: counts that cannot pair (sync.hpp).
  check_stream_durations(timing);
  auto tracker = std::make_unique<Tracker>(cameras, layout, options);
  for (CameraStream &s : streams) s.advance();
  size_t reported = 0;
  while (true) {
    if (callbacks.should_stop && callbacks.should_stop())
      throw Error(DP_ERR_CANCELLED, "capture cancelled after " +
                                        std::to_string(tracker->frames().size()) + " frames");
    // The earliest next image of all cameras (ties: camera order).
    size_t next = streams.size();
    for (size_t c = 0; c < streams.size(); ++c)
      if (streams[c].ready && (next == streams.size() || streams[c].t < streams[next].t)) next = c;
    if (next == streams.size()) break;
    tracker->push_frame(next, streams[next].t, streams[next].image);
    streams[next].advance();
    if (callbacks.progress && tracker->frames().size() > reported)
      callbacks.progress(static_cast<long>(reported = tracker->frames().size()), total);
  }
  // A source that gave nothing (an undecodable or empty video) is an error, not a
  // capture of 0 frames.
  for (size_t c = 0; c < streams.size(); ++c)
    require(streams[c].delivered > 0, DP_ERR_PARSE,
            "camera " + std::to_string(c) + ": no frame could be read from '" +
                streams[c].source->name() + "' (undecodable, empty or not a video OpenCV reads)");
  // Videos whose count was unknown: the same rule on what they delivered.
  for (size_t c = 0; c < streams.size(); ++c) timing[c].frames = streams[c].delivered;
  check_stream_durations(timing);
  tracker->flush();
  if (callbacks.progress && tracker->frames().size() > reported)
    callbacks.progress(static_cast<long>(tracker->frames().size()), total);
  tracker->check_consistency();
  return tracker;
}

}  // namespace dp::vision
