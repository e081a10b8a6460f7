#include "vision/video_backend.hpp"

#include <cstdlib>
#include <mutex>

#include "core/log.hpp"

namespace dp::vision {

bool open_video_quietly(cv::VideoCapture &capture, const std::string &path) {
  static std::once_flag once;
  std::call_once(once, [] {
    if (std::getenv("OPENCV_FFMPEG_LOGLEVEL") || std::getenv("OPENCV_FFMPEG_DEBUG")) return;
    // setenv once, before any video of ours is opened; overwrite = 0 keeps a racing
    // value set by the host.
    ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);
    log(DP_LOG_DEBUG,
        "set OPENCV_FFMPEG_LOGLEVEL=-8: FFmpeg's messages would bypass the log callback");
  });
  return capture.open(path, cv::CAP_FFMPEG);
}

}  // namespace dp::vision
