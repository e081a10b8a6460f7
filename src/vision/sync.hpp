// The pairing rule of a capture across cameras, and its checks before any frame is read.
//
// Each camera's frame k has the time timestamps[k] (its "timestamps" file) or k / fps.
// The cameras' images are taken in time order (ties in camera order); images within
// sync_tolerance_s of the first image of a frame form that frame, at most one per camera
// (tracker.hpp). A camera whose image is missing from a frame is simply absent from it.
//
// Without timestamps a dropped or extra frame cannot be located: every later frame of
// that camera would pair with the wrong instant. So the last frames of cameras timed by
// fps, at (frames - 1) / fps, must be less than one frame period of the slower camera
// apart: equal counts at equal rates, or counts in proportion to the rates (30 and 15
// fps over the same seconds pair every other frame of the faster camera).
#pragma once

#include <string>
#include <vector>

namespace dp::vision {

struct StreamTiming {
  std::string name;    // the camera, for messages ("camera 2 (cam2.yml)")
  std::string source;  // its folder or video
  long frames = -1;    // -1: unknown (some videos)
  double fps = 30;
  bool timestamps = false;
};

// Throws BAD_TIMESTAMPS naming the camera(s) whose last frame is not where the others'
// is (the majority's; all of them when there is no majority), with counts, rates and the
// likely cause. Streams with timestamps or an unknown count are not compared.
void check_stream_durations(const std::vector<StreamTiming> &streams);

}  // namespace dp::vision
