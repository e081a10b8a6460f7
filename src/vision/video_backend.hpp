// Opening videos without third-party output on the host's stderr. OpenCV 4.6 offers no
// sink for its own log, and FFmpeg's messages reach demoplan only through OpenCV (which
// prints them itself); demoplan links neither libavutil nor GStreamer, so neither can be
// routed to the log callback. What can be done: videos are opened with OpenCV's FFmpeg
// backend alone (after an FFmpeg failure OpenCV would try GStreamer, which prints a
// warning and an exception through OpenCV's log), and FFmpeg is asked to be quiet through
// OPENCV_FFMPEG_LOGLEVEL, which OpenCV reads at every open. A failure is still reported,
// by the status and message of the call. docs/c-api.md ("Third-party output") lists what
// stays unrouted.
#pragma once

#include <opencv2/videoio.hpp>
#include <string>

namespace dp::vision {

// Sets OPENCV_FFMPEG_LOGLEVEL=-8 (AV_LOG_QUIET) once per process unless the user set it
// or OPENCV_FFMPEG_DEBUG (their choice wins), then opens `path` with CAP_FFMPEG.
bool open_video_quietly(cv::VideoCapture &capture, const std::string &path);

}  // namespace dp::vision
