// `demoplan markers detect IMAGE [--dictionary NAME] [--refinement R] [--detector D]
//  [--camera CAMERA.yaml [--side M]] [--json]`
#include <algorithm>
#include <cstdio>
#include <memory>

#include "cli_util.hpp"

namespace {

struct MarkersOptions {
  std::string image, dictionary = "DICT_6X6_250", refinement = "edges", detector = "auto", camera;
  double side = 0;
  bool json = false;
};

int32_t refinement_code(const std::string &name) {
  const char *const names[] = {"edges", "none", "subpix", "contour", "apriltag"};
  for (int32_t i = 0; i < 5; ++i)
    if (name == names[i]) return i;  // DP_CORNERS_EDGES .. DP_CORNERS_APRILTAG
  throw CLI::ValidationError("--refinement",
                             "'" + name + "': expected edges, none, subpix, contour or apriltag");
}

int32_t detector_code(const std::string &name) {
  if (name == "auto") return DP_DETECTOR_AUTO;
  if (name == "opencv") return DP_DETECTOR_OPENCV;
  if (name == "apriltag") return DP_DETECTOR_APRILTAG;
  throw CLI::ValidationError("--detector", "'" + name + "': expected auto, opencv or apriltag");
}

const char *detector_name(int32_t code) {
  return code == DP_DETECTOR_APRILTAG ? "apriltag" : "opencv";
}

void run(const MarkersOptions &o) {
  dp_detect_def def;
  dp_detect_def_init(&def);
  def.dictionary = o.dictionary.c_str();
  def.refinement = refinement_code(o.refinement);
  def.detector = detector_code(o.detector);
  def.camera_file = o.camera.empty() ? nullptr : o.camera.c_str();
  def.marker_side = o.side;
  // Detect once into a generous buffer; a second call only if it was too small.
  std::vector<dp_marker> markers(256);
  std::vector<dp_marker_quality> quality(256);
  size_t n = 0;
  dp_status s = dp_detect_markers_ex(nullptr, o.image.c_str(), &def, markers.data(), quality.data(),
                                     markers.size(), &n);
  if (s == DP_ERR_BUFFER_TOO_SMALL) {
    markers.resize(n);
    quality.resize(n);
    s = dp_detect_markers_ex(nullptr, o.image.c_str(), &def, markers.data(), quality.data(),
                             markers.size(), &n);
  }
  cli::check(s);
  markers.resize(n);
  quality.resize(n);

  if (o.json) {
    nlohmann::json list = nlohmann::json::array();
    for (size_t i = 0; i < n; ++i) {
      const dp_marker &m = markers[i];
      nlohmann::json j = {{"id", m.id},
                          {"refined", m.refined == 1},
                          {"corners",
                           {{m.corners[0], m.corners[1]},
                            {m.corners[2], m.corners[3]},
                            {m.corners[4], m.corners[5]},
                            {m.corners[6], m.corners[7]}}},
                          {"detector", detector_name(quality[i].detector)}};
      if (quality[i].detector == DP_DETECTOR_APRILTAG) {
        j["hamming"] = quality[i].hamming;
        j["decision_margin"] = quality[i].decision_margin;
      }
      if (m.has_pose)
        j["pose"] = {{"camera_T_marker", std::vector<double>(m.pose, m.pose + 7)},
                     {"rms_px", m.rms_px},
                     {"alternative_rms_px", m.alternative_rms_px}};
      list.push_back(j);
    }
    cli::print_json({{"image", o.image},
                     {"dictionary", o.dictionary},
                     {"refinement", o.refinement},
                     {"detector", o.detector},
                     {"count", n},
                     {"markers", list}});
    return;
  }
  std::printf("%s: %zu markers of %s (corners: %s)\n", o.image.c_str(), n, o.dictionary.c_str(),
              o.refinement.c_str());
  for (size_t i = 0; i < n; ++i) {
    const dp_marker &m = markers[i];
    std::printf("  id %4d%s  (%.2f, %.2f) (%.2f, %.2f) (%.2f, %.2f) (%.2f, %.2f)", m.id,
                m.refined ? " " : "*", m.corners[0], m.corners[1], m.corners[2], m.corners[3],
                m.corners[4], m.corners[5], m.corners[6], m.corners[7]);
    if (quality[i].detector == DP_DETECTOR_APRILTAG)
      std::printf("  margin %.1f, %d bit(s) corrected", quality[i].decision_margin,
                  quality[i].hamming);
    std::printf("\n");
    if (m.has_pose)
      std::printf(
          "          camera_T_marker xyz %.4f %.4f %.4f m  q %.4f %.4f %.4f %.4f  rms %.2f px "
          "(mirror %.2f px)\n",
          m.pose[0], m.pose[1], m.pose[2], m.pose[3], m.pose[4], m.pose[5], m.pose[6], m.rms_px,
          m.alternative_rms_px);
  }
  if (std::any_of(markers.begin(), markers.end(), [](const dp_marker &m) { return !m.refined; }))
    std::printf("  * refinement refused (grazing view): the detector's raw corners\n");
}

cli::Register reg([](CLI::App &app) {
  auto o = std::make_shared<MarkersOptions>();
  auto *markers = app.add_subcommand("markers", "Marker detection");
  markers->require_subcommand(1);
  auto *cmd = markers->add_subcommand("detect", "Detect the markers of a dictionary in an image");
  cmd->add_option("image", o->image, "Image file")->required();
  cmd->add_option("--dictionary", o->dictionary,
                  "OpenCV dictionary name (DICT_6X6_250, tag36h11, ...) or file")
      ->capture_default_str();
  cmd->add_option("--refinement", o->refinement, "edges, none, subpix, contour or apriltag")
      ->capture_default_str();
  cmd->add_option(
         "--detector", o->detector,
         "auto (the AprilTag library for AprilTag families, else OpenCV), opencv or apriltag")
      ->capture_default_str();
  cmd->add_option("--camera", o->camera,
                  "Calibration file: checks the image size; with --side, marker poses");
  cmd->add_option("--side", o->side, "Marker side in metres (outer edge of the black square)");
  cmd->add_flag("--json", o->json, "Machine-readable output");
  cmd->callback([o] { run(*o); });
});

}  // namespace
