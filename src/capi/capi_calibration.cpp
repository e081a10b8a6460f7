// C entry points for rig calibration from ChArUco views (vision/calibration.hpp).
#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "capi/barrier.hpp"
#include "capi/call_limits.hpp"
#include "capi/progress_relay.hpp"
#include "core/worker.hpp"
#include "vision/calibration.hpp"

using dp::require;
using dp::capi::guard;
using dp::capi::require_ptr;
namespace v = dp::vision;

namespace {

constexpr size_t calibration_def_v1_size = offsetof(dp_calibration_def, time_limit_s);

v::RigCalibrationOptions options_of(const dp_calibration_def &def) {
  require_ptr(def.dictionary, "def->dictionary");
  const double sizes[] = {def.square_m, def.marker_m};
  dp::require_finite(sizes, 2, "def");
  require(def.squares_x >= 2 && def.squares_y >= 2 && def.squares_x <= 100 && def.squares_y <= 100,
          DP_ERR_OUT_OF_RANGE, "def->squares_x and squares_y must be 2..100");
  require(def.square_m > 0 && def.marker_m > 0 && def.marker_m < def.square_m, DP_ERR_OUT_OF_RANGE,
          "def: 0 < marker_m < square_m is required");
  require(def.min_corners >= 6, DP_ERR_OUT_OF_RANGE, "def->min_corners must be >= 6");
  v::RigCalibrationOptions o;
  o.board.squares_x = def.squares_x;
  o.board.squares_y = def.squares_y;
  o.board.square = def.square_m;
  o.board.marker = def.marker_m;
  o.board.dictionary = v::dictionary_by_name_or_file(def.dictionary);
  o.min_corners = static_cast<size_t>(def.min_corners);
  return o;
}

nlohmann::json pose_json(const dp::Isometry &T) {
  double p[7];
  dp::pose_to7(T, p);
  return {{"xyz", {p[0], p[1], p[2]}}, {"quat_wxyz", {p[3], p[4], p[5], p[6]}}};
}

// camera<i>.yml and rig.json in `dir`, the rig naming the calibration folders.
void write_outputs(const v::RigCalibration &rig, const std::vector<std::string> &folders,
                   const std::string &dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  require(!ec, DP_ERR_IO, "cannot create output directory '" + dir + "': " + ec.message());
  nlohmann::json cams = nlohmann::json::array();
  for (size_t c = 0; c < rig.cameras.size(); ++c) {
    const std::string name = "camera" + std::to_string(c) + ".yml";
    v::save_camera(rig.cameras[c].camera, (fs::path(dir) / name).string(),
                   rig.cameras[c].intrinsic_rms_px);
    cams.push_back({{"calibration", name},
                    {"world_T_camera", pose_json(rig.cameras[c].camera.world_T_camera)},
                    {"images", fs::absolute(folders[c], ec).string()},
                    {"reprojection_rms_px", rig.cameras[c].rig_rms_px}});
  }
  const std::string path = (fs::path(dir) / "rig.json").string();
  std::ofstream f(path, std::ios::binary);
  f << nlohmann::json({{"units", "m"}, {"cameras", cams}}).dump(2) << "\n";
  require(static_cast<bool>(f), DP_ERR_IO, "cannot write '" + path + "'");
}

}  // namespace

extern "C" {

dp_status dp_calibrate_rig(const char *const *image_folders, size_t camera_count,
                           const dp_calibration_def *def, const char *output_dir,
                           dp_frame_progress_fn progress, void *user, dp_camera_calibration *out) {
  return guard(__func__, [&] {
    require_ptr(image_folders, "image_folders");
    require_ptr(out, "out");
    require(camera_count >= 1 && camera_count <= 64, DP_ERR_OUT_OF_RANGE,
            "camera_count is " + std::to_string(camera_count) + "; expected 1..64");
    std::vector<std::string> folders;
    for (size_t i = 0; i < camera_count; ++i) {
      const std::string what = "image_folders[" + std::to_string(i) + "]";
      require_ptr(image_folders[i], what.c_str());
      folders.emplace_back(image_folders[i]);
    }
    const dp_calibration_def d =
        dp::capi::read_def(def, dp_calibration_def_init, calibration_def_v1_size, "def");
    dp::CallLimits limits = dp::capi::call_limits(d.time_limit_s, d.should_stop, d.user);
    const v::RigCalibrationOptions o = options_of(d);
    v::RigCalibration rig;
    if (!dp::capi::has_limits(d.time_limit_s, d.should_stop)) {
      // No limit: here, on the calling thread.
      std::function<void(long, long)> report;
      if (progress) report = [&](long done, long total) { progress(done, total, user); };
      rig = v::calibrate_rig_folders(folders, o, report);
    } else {
      // Image decoding and board detection, and cv::calibrateCamera, are single calls of
      // tens to hundreds of milliseconds: the calibration runs on a worker that this call
      // can stop waiting for (core/worker.hpp). The worker polls only its abandonment;
      // its progress is handed to the caller's callback here, on the calling thread.
      dp::capi::ProgressRelay relay(progress, user, 0);
      std::function<v::RigCalibration(const dp::Abandoned &)> work =
          [folders, o, record = relay.recorder()](const dp::Abandoned &abandoned) {
            dp::CallLimits own(dp::SteadyClock::time_point::max(), abandoned);
            v::RigCalibrationOptions wo = o;
            wo.limits = &own;
            return v::calibrate_rig_folders(folders, wo, record);
          };
      rig = dp::run_on_worker(std::move(work), limits, "calibrating the rig",
                              [&relay] { relay.forward(); });
    }
    if (output_dir) write_outputs(rig, folders, output_dir);
    for (size_t c = 0; c < camera_count; ++c) {
      const v::CameraCalibration &cc = rig.cameras[c];
      dp_camera_calibration &r = out[c];
      std::memset(&r, 0, sizeof r);
      r.width = cc.camera.size.width;
      r.height = cc.camera.size.height;
      r.views = static_cast<int32_t>(cc.views);
      r.corners = static_cast<int32_t>(cc.corners);
      for (int i = 0; i < 9; ++i) r.camera_matrix[i] = cc.camera.K.val[i];
      for (size_t i = 0; i < 5 && i < cc.camera.dist.size(); ++i)
        r.distortion[i] = cc.camera.dist[i];
      r.intrinsic_rms_px = cc.intrinsic_rms_px;
      r.rig_rms_px = cc.rig_rms_px;
      dp::pose_to7(cc.camera.world_T_camera, r.world_T_camera);
    }
  });
}

}  // extern "C"
