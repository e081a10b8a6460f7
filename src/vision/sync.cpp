#include "vision/sync.hpp"

#include <cmath>
#include <cstdio>

#include "core/error.hpp"

namespace dp::vision {

namespace {

std::string describe(const StreamTiming &s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, ": %ld frames at %g fps (the last at %.4g s)", s.frames, s.fps,
                static_cast<double>(s.frames - 1) / s.fps);
  return s.name + " ('" + s.source + "')" + buf;
}

}  // namespace

void check_stream_durations(const std::vector<StreamTiming> &streams) {
  std::vector<const StreamTiming *> timed;
  for (const StreamTiming &s : streams)
    if (!s.timestamps && s.frames > 0) timed.push_back(&s);
  if (timed.size() < 2) return;
  auto span = [](const StreamTiming *s) { return static_cast<double>(s->frames - 1) / s->fps; };
  // Two streams agree when their last frames are less than a frame of the slower apart.
  auto agree = [&](const StreamTiming *a, const StreamTiming *b) {
    return std::abs(span(a) - span(b)) < 0.999 / std::min(a->fps, b->fps);
  };
  // The largest group of streams that agree with one stream of it.
  size_t best = 0, best_count = 0;
  for (size_t i = 0; i < timed.size(); ++i) {
    size_t n = 0;
    for (const StreamTiming *t : timed) n += agree(timed[i], t);
    if (n > best_count) best = i, best_count = n;
  }
  if (best_count == timed.size()) return;
  const bool majority = 2 * best_count > timed.size();
  std::string odd, others;
  bool same_rate = true;
  for (const StreamTiming *t : timed) {
    const bool in = majority && agree(timed[best], t);
    (in ? others : odd) += (((in ? others : odd).empty()) ? "" : "; ") + describe(*t);
    same_rate = same_rate && t->fps == timed[best]->fps;
  }
  const std::string cause = same_rate ? "a dropped or extra frame, which without timestamps cannot "
                                        "be located and would pair every later "
                                        "frame with the wrong instant"
                                      : "a wrong \"fps\" or a dropped or extra frame";
  const std::string msg =
      majority ? "a camera's recording does not span the same time as the others': " + odd +
                     " (the others: " + others + ")"
               : "the cameras' recordings span different times: " + odd;
  throw Error(DP_ERR_BAD_TIMESTAMPS,
              msg + ". Likely " + cause +
                  ". Give each camera a \"timestamps\" file (frames are then paired by time within "
                  "sync_tolerance_s), or make the folders hold the same instants");
}

}  // namespace dp::vision
