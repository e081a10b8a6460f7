// vision_recording: makes the example recording of the L insertion and checks what
// `demoplan capture` recovered from it (ctest runs both, see CMakeLists.txt).
//
//   vision_recording make SCENE_DIR OUT_DIR [EVERY | small]
//       renders SCENE_DIR/demo.csv (every EVERY-th pose, default 3: 10 Hz) with three (or
//       options.cameras) cameras into OUT_DIR: rig.json, objects.json, camera<i>.yml,
//       camera<i>/*.jpg, truth.csv; `small`: the capture checks' recording
//       (small_recording_options); `shipped`: examples/recordings/l_insertion
//       (shipped_recording_options, 2 cameras)
//   vision_recording check CAPTURED.csv TRUTH.csv [MAX_MEDIAN_MM MAX_MEDIAN_DEG]
//       compares the captured G_T_L with the truth frame by frame (matched by time);
//       fails unless at least 90% of the frames were captured and the median errors
//       are within the bounds (default 1 mm, 0.5 degree: the requirement)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "io/pose_csv.hpp"
#include "vision/object_pose.hpp"
#include "vision/render/recording.hpp"

namespace {

using namespace dp;

int make(const std::string &scene_dir, const std::string &out, const std::string &every) {
  const auto start = std::chrono::steady_clock::now();
  vision::render::RecordingOptions o;
  if (every == "small")
    o = vision::render::small_recording_options();
  else if (every == "shipped")
    o = vision::render::shipped_recording_options();
  else
    o.every = static_cast<size_t>(std::stoul(every));
  const auto rec = vision::render::l_insertion_recording(scene_dir + "/demo.csv", o);
  vision::render::write_recording(rec, out);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %zu frames x %zu cameras (%dx%d, %.1f Hz) in %.1f s\n", out.c_str(),
              rec.times.size(), rec.cameras.size(), o.image.width, o.image.height, rec.fps, s);
  return 0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? HUGE_VAL : v[v.size() / 2];
}

int check(const std::string &captured_csv, const std::string &truth_csv, double max_mm,
          double max_deg) {
  const Demo captured = load_pose_csv(captured_csv), truth = load_pose_csv(truth_csv);
  std::vector<double> mm, deg;
  size_t k = 0;
  for (size_t i = 0; i < captured.size(); ++i) {
    while (k < truth.size() && truth.times[k] < captured.times[i] - 1e-6) ++k;
    if (k == truth.size() || std::abs(truth.times[k] - captured.times[i]) > 1e-6) {
      std::fprintf(stderr, "captured pose at t = %.6f has no frame in the truth\n",
                   captured.times[i]);
      return 1;
    }
    const Isometry a = pose_from7(&captured.poses7[7 * i], "captured"),
                   b = pose_from7(&truth.poses7[7 * k], "truth");
    mm.push_back(1000 * (a.translation() - b.translation()).norm());
    deg.push_back(vision::rotation_distance(a, b) * 180 / 3.14159265358979323846);
  }
  const double fraction = static_cast<double>(captured.size()) / static_cast<double>(truth.size());
  const double med_mm = median(mm), med_deg = median(deg);
  std::printf(
      "{\"frames\": %zu, \"captured\": %zu, \"median_mm\": %.4f, \"median_deg\": %.4f, \"max_mm\": "
      "%.4f, "
      "\"max_deg\": %.4f}\n",
      truth.size(), captured.size(), med_mm, med_deg, *std::max_element(mm.begin(), mm.end()),
      *std::max_element(deg.begin(), deg.end()));
  bool ok = true;
  if (fraction < 0.9)
    std::fprintf(stderr, "only %.0f%% of the frames were captured\n", 100 * fraction), ok = false;
  if (med_mm > max_mm)
    std::fprintf(stderr, "median position error %.3f mm > %.3f mm\n", med_mm, max_mm), ok = false;
  if (med_deg > max_deg)
    std::fprintf(stderr, "median rotation error %.3f deg > %.3f deg\n", med_deg, max_deg),
        ok = false;
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char **argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "make" && (argc == 4 || argc == 5))
      return make(argv[2], argv[3], argc == 5 ? argv[4] : "3");
    if (mode == "check" && (argc == 4 || argc == 6))
      return check(argv[2], argv[3], argc == 6 ? std::stod(argv[4]) : 1.0,
                   argc == 6 ? std::stod(argv[5]) : 0.5);
    std::fprintf(stderr,
                 "usage: %s make SCENE_DIR OUT_DIR [EVERY|small|shipped] | check CAPTURED.csv "
                 "TRUTH.csv [MM DEG]\n",
                 argv[0]);
    return 2;
  } catch (const dp::Error &e) {
    std::fprintf(stderr, "vision_recording: %s\n", e.what());
    return 1;
  }
}
