// Marker tracking speed on one 1080p stream and one core, beside plain
// cv::aruco::detectMarkers with default parameters on the same frames, plus accuracy
// against the renderer's exact ground truth (corners in pixels; the 3-camera relative
// pose of the insertion in mm and degrees).
// Prints one JSON object. Usage: bench_markers [tracked frames >= 10] [opencv frames >= 1]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <opencv2/aruco.hpp>
#include <opencv2/core/utility.hpp>
#include <string>
#include <vector>

#include "vision/detector.hpp"
#include "vision/render/scenario.hpp"
#include "vision/tracker.hpp"

namespace {

using dp::vision::MarkerDetection;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}

double rms(const std::vector<double> &v) {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

// The stream played forwards and backwards, so it can run longer than it was rendered
// without a jump that tracking would not see in a real video.
size_t ping_pong(size_t i, size_t n) {
  const size_t period = 2 * (n - 1);
  const size_t k = i % period;
  return k < n ? k : period - k;
}

// Corner errors (px) of detections against the scenario's ground truth. Marker 13 is
// left out: the hand covers part of it, so its true corners are not in the image.
void corner_errors(const dp::vision::render::Scenario &s, size_t frame, size_t camera,
                   const std::vector<MarkerDetection> &found, std::vector<double> &out) {
  for (const MarkerDetection &m : found) {
    const auto it = s.layout.by_id.find({0, m.id});
    if (it == s.layout.by_id.end() || m.id == 13) continue;
    const auto &mk = s.layout.objects[it->second.first].markers[it->second.second];
    const auto &world_T_object = it->second.first == 0 ? s.world_T_L[frame] : s.world_T_G[frame];
    const auto truth = dp::vision::render::project_marker(
        s.cameras[camera], world_T_object * mk.object_T_marker, mk.side);
    for (int k = 0; k < 4; ++k)
      out.push_back(std::hypot(m.corners[k].x - truth[k].x(), m.corners[k].y - truth[k].y()));
  }
}

}  // namespace

int main(int argc, char **argv) {
  const long tracked_frames = argc > 1 ? std::atol(argv[1]) : 600;
  const long opencv_frames = argc > 2 ? std::atol(argv[2]) : 60;
  if (tracked_frames < 10 || opencv_frames < 1) {
    std::fprintf(stderr, "usage: bench_markers [tracked frames >= 10] [opencv frames >= 1]\n");
    return 2;
  }
  cv::setNumThreads(1);  // one core, for both contenders (and the renderer)
  namespace render = dp::vision::render;

  // One camera, the insertion over 2 s at 30 Hz.
  render::ScenarioOptions so;
  so.frames = 60;
  so.cameras = 1;
  so.supersampling = 2;
  const render::Scenario s = render::insertion_scenario(so);
  const render::Renderer renderer(s.cameras[0]);
  std::vector<cv::Mat> frames;
  for (size_t f = 0; f < s.times.size(); ++f)
    frames.push_back(renderer.render(s.planes(f), s.render_options(f, 0)));
  const auto &dict = s.layout.dictionaries[0];

  // Plain OpenCV, default parameters, whole frames.
  std::vector<double> cv_ms, cv_err;
  size_t cv_markers = 0;
  const auto params = cv::aruco::DetectorParameters::create();
  for (long i = 0; i < opencv_frames; ++i) {
    const size_t f = ping_pong(static_cast<size_t>(i), frames.size());
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    const auto t0 = Clock::now();
    cv::aruco::detectMarkers(frames[f], dict.dict, corners, ids, params);
    cv_ms.push_back(ms_since(t0));
    std::vector<MarkerDetection> found(ids.size());
    for (size_t k = 0; k < ids.size(); ++k) {
      found[k].id = ids[k];
      for (int c = 0; c < 4; ++c) found[k].corners[c] = corners[k][c];
    }
    cv_markers += ids.size();
    corner_errors(s, f, 0, found, cv_err);
  }

  // demoplan's detector with tracking, then the whole tracker (detection + pose).
  dp::vision::MarkerDetector detector(dict);
  std::vector<double> det_ms, det_err;
  size_t det_markers = 0;
  for (long i = 0; i < tracked_frames; ++i) {
    const size_t f = ping_pong(static_cast<size_t>(i), frames.size());
    const auto t0 = Clock::now();
    const auto found = detector.detect(frames[f]);
    det_ms.push_back(ms_since(t0));
    det_markers += found.size();
    corner_errors(s, f, 0, found, det_err);
  }
  dp::vision::Tracker tracker(s.cameras, s.layout);
  std::vector<double> trk_ms;
  for (long i = 0; i < tracked_frames; ++i) {
    const size_t f = ping_pong(static_cast<size_t>(i), frames.size());
    const auto t0 = Clock::now();
    tracker.push_frame(0, static_cast<double>(i) / 30.0, frames[f]);
    if (i + 1 == tracked_frames) tracker.flush();  // the last frame's poses, in the timing too
    trk_ms.push_back(ms_since(t0));
  }
  size_t trk_found = 0;
  for (const auto &fr : tracker.frames()) trk_found += fr.objects[0].found && fr.objects[1].found;

  // Accuracy of the relative pose with the three cameras (fewer frames: rendering
  // three 1080p views per frame is the slow part of this program).
  render::ScenarioOptions so3;
  so3.frames = 12;
  const render::Scenario s3 = render::insertion_scenario(so3);
  std::vector<render::Renderer> renderers;
  for (const auto &c : s3.cameras) renderers.emplace_back(c);
  dp::vision::Tracker rig(s3.cameras, s3.layout);
  for (size_t f = 0; f < s3.times.size(); ++f)
    for (size_t c = 0; c < renderers.size(); ++c)
      rig.push_frame(c, s3.times[f], renderers[c].render(s3.planes(f), s3.render_options(f, c)));
  rig.flush();
  const auto rel = rig.relative_poses("L", "G");
  std::vector<double> mm, deg;
  for (size_t i = 0; i < rel.frames.size(); ++i) {
    const auto truth = s3.truth_G_T_L(rel.frames[i]);
    mm.push_back(1000 * (rel.fixed_T_moving[i].translation() - truth.translation()).norm());
    deg.push_back(dp::vision::rotation_distance(rel.fixed_T_moving[i], truth) * 180 /
                  3.14159265358979323846);
  }

  auto total_s = [](const std::vector<double> &ms) {
    double t = 0;
    for (double x : ms) t += x;
    return t / 1000;
  };
  const double cv_fps = static_cast<double>(cv_ms.size()) / total_s(cv_ms);
  const double det_fps = static_cast<double>(det_ms.size()) / total_s(det_ms);
  const double trk_fps = static_cast<double>(trk_ms.size()) / total_s(trk_ms);
  const auto &st = detector.stats();
  nlohmann::json j = {
      {"benchmark", "markers"},
      {"image", {so.image.width, so.image.height}},
      {"threads", 1},
      {"dictionary", dict.name},
      {"corner_errors_exclude", "marker 13 (partly behind the hand)"},
      {"opencv_detectMarkers_default",
       {{"frames", cv_ms.size()},
        {"fps", cv_fps},
        {"median_ms", median(cv_ms)},
        {"markers_per_frame", static_cast<double>(cv_markers) / static_cast<double>(cv_ms.size())},
        {"corner_rms_px", rms(cv_err)},
        {"corner_median_px", median(cv_err)},
        {"corner_p95_px", quantile(cv_err, 0.95)}}},
      {"demoplan_detector_tracking",
       {{"frames", det_ms.size()},
        {"fps", det_fps},
        {"median_ms", median(det_ms)},
        {"markers_per_frame",
         static_cast<double>(det_markers) / static_cast<double>(det_ms.size())},
        {"corner_rms_px", rms(det_err)},
        {"corner_median_px", median(det_err)},
        {"corner_p95_px", quantile(det_err, 0.95)},
        {"full_searches", st.full_searches},
        {"window_searches", st.window_searches},
        {"tracked_directly", st.tracked}}},
      {"demoplan_tracker_1_camera",
       {{"frames", trk_ms.size()},
        {"fps", trk_fps},
        {"median_ms", median(trk_ms)},
        {"frames_with_both_objects", trk_found}}},
      {"speedup_detector_vs_opencv", det_fps / cv_fps},
      {"speedup_tracker_vs_opencv", trk_fps / cv_fps},
      {"accuracy_3_cameras",
       {{"frames", mm.size()},
        {"median_mm", median(mm)},
        {"max_mm", *std::max_element(mm.begin(), mm.end())},
        {"median_deg", median(deg)},
        {"max_deg", *std::max_element(deg.begin(), deg.end())}}}};
  std::printf("%s\n", j.dump(2).c_str());
  return 0;
}
