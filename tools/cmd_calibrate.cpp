// `demoplan calibrate --images DIR [--images DIR ...] [--board 5x7] [--square M]
//  [--marker M] [--dictionary NAME] [--out DIR] [--json]`: a camera rig from views of
//  a ChArUco board (one folder per camera, the f-th images of all folders taken
//  together): intrinsics per camera, then the extrinsics by bundle adjustment; the
//  reprojection RMS per camera. --out writes camera<i>.yml and rig.json.
#include <cstdio>
#include <memory>

#include "cli_util.hpp"

namespace {

struct CalibrateOptions {
  std::vector<std::string> images;
  std::string board = "5x7", dictionary = "DICT_6X6_250", out;
  double square = 0.04, marker = 0.02;
  int min_corners = 8;
  bool json = false;
};

struct Progress {
  bool show = false;     // print progress (not with --json)
  bool printed = false;  // a progress line is open and needs its newline
};

void progress(int64_t done, int64_t total, void *user) {
  Progress &p = *static_cast<Progress *>(user);
  if (!p.show || (done % 10 != 0 && done != total)) return;
  std::fprintf(stderr, "\rcalibrate: image %lld of %lld", static_cast<long long>(done),
               static_cast<long long>(total));
  std::fflush(stderr);
  p.printed = true;
}

void run(const CalibrateOptions &o) {
  dp_calibration_def def;
  dp_calibration_def_init(&def);
  int sx = 0, sy = 0;
  char tail = 0;
  if (std::sscanf(o.board.c_str(), "%dx%d%c", &sx, &sy, &tail) != 2)
    throw CLI::ValidationError("--board",
                               "'" + o.board + "': expected COLUMNSxROWS of squares, e.g. 5x7");
  def.squares_x = sx;
  def.squares_y = sy;
  def.square_m = o.square;
  def.marker_m = o.marker;
  def.dictionary = o.dictionary.c_str();
  def.min_corners = o.min_corners;
  std::vector<const char *> folders;
  for (const std::string &f : o.images) folders.push_back(f.c_str());
  std::vector<dp_camera_calibration> cams(folders.size());
  Progress shown;
  shown.show = cli::progress_enabled();
  const dp_status status =
      dp_calibrate_rig(folders.data(), folders.size(), &def,
                       o.out.empty() ? nullptr : o.out.c_str(), progress, &shown, cams.data());
  if (shown.printed) std::fprintf(stderr, "\n");  // end the progress line, also before an error
  cli::check(status);

  nlohmann::json list = nlohmann::json::array();
  for (size_t c = 0; c < cams.size(); ++c) {
    const dp_camera_calibration &r = cams[c];
    list.push_back(
        {{"images", o.images[c]},
         {"width", r.width},
         {"height", r.height},
         {"views", r.views},
         {"corners", r.corners},
         {"camera_matrix", std::vector<double>(r.camera_matrix, r.camera_matrix + 9)},
         {"distortion", std::vector<double>(r.distortion, r.distortion + 5)},
         {"intrinsic_rms_px", r.intrinsic_rms_px},
         {"rig_rms_px", r.rig_rms_px},
         {"world_T_camera", std::vector<double>(r.world_T_camera, r.world_T_camera + 7)}});
  }
  if (o.json) {
    cli::print_json({{"cameras", list}, {"out", o.out}});
    return;
  }
  std::printf("%zu cameras calibrated (world = camera 0)%s%s\n", cams.size(),
              o.out.empty() ? "" : "; files in ", o.out.c_str());
  for (size_t c = 0; c < cams.size(); ++c) {
    const dp_camera_calibration &r = cams[c];
    std::printf("  camera %zu: %dx%d, %d views, %d corners, fx %.2f fy %.2f cx %.2f cy %.2f\n", c,
                r.width, r.height, r.views, r.corners, r.camera_matrix[0], r.camera_matrix[4],
                r.camera_matrix[2], r.camera_matrix[5]);
    std::printf(
        "            reprojection RMS %.3f px (own views), %.3f px (rig); position %.4f %.4f %.4f "
        "m\n",
        r.intrinsic_rms_px, r.rig_rms_px, r.world_T_camera[0], r.world_T_camera[1],
        r.world_T_camera[2]);
  }
}

cli::Register reg([](CLI::App &app) {
  auto o = std::make_shared<CalibrateOptions>();
  auto *cmd =
      app.add_subcommand("calibrate", "Calibrate a camera rig from views of a ChArUco board");
  cmd->add_option("--images", o->images,
                  "Image folder of one camera (repeat per camera, camera 0 first)")
      ->required();
  cmd->add_option("--board", o->board, "Squares of the board, COLUMNSxROWS")->capture_default_str();
  cmd->add_option("--square", o->square, "Square side in metres")->capture_default_str();
  cmd->add_option("--marker", o->marker, "Marker side in metres")->capture_default_str();
  cmd->add_option("--dictionary", o->dictionary, "Dictionary of the board's markers (name or file)")
      ->capture_default_str();
  cmd->add_option("--min-corners", o->min_corners,
                  "Views with fewer chessboard corners are skipped")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Directory for camera<i>.yml and rig.json");
  cmd->add_flag("--json", o->json, "Machine-readable output");
  cmd->callback([o] { run(*o); });
});

}  // namespace
