#include "vision/rig.hpp"

#include <filesystem>

#include "core/error.hpp"
#include "core/input_limits.hpp"
#include "core/json_fields.hpp"
#include "vision/file_name_times.hpp"
#include "vision/files.hpp"
#include "vision/frame_source.hpp"
#include "vision/timestamps.hpp"
#include "vision/tracker.hpp"

namespace dp::vision {

std::vector<RigCamera> load_rig(const std::string &path) {
  namespace jf = json_fields;
  const std::string text = read_text_file(path, "rig file", input_limit(DP_INPUT_JSON));
  nlohmann::json j;
  try {
    j = jf::parse_json(text, "not valid JSON");  // syntax errors and numbers beyond a double
  } catch (const Error &e) {
    throw Error(e.status(), "rig file '" + path + "': " + e.what());
  }
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  auto resolve = [&](const std::string &p) {
    const std::filesystem::path f(p);
    return (f.is_relative() && !base.empty() ? base / f : f).string();
  };
  double unit = 1.0;
  if (const auto *u = jf::optional_member(j, "units", "")) {
    const std::string name = jf::as_string(*u, "units");
    if (name == "mm")
      unit = 0.001;
    else if (name == "cm")
      unit = 0.01;
    else
      require(name == "m", DP_ERR_UNKNOWN_NAME,
              "rig file '" + path + "': unknown units '" + name + "'; expected m, cm or mm");
  }
  const nlohmann::json &cams = jf::member(j, "cameras", "");
  require(cams.is_array() && !cams.empty(), DP_ERR_PARSE,
          "rig file '" + path + "': \"cameras\" must be a non-empty array");
  // Before any calibration file or frame source is opened.
  require(cams.size() <= kMaxCameras, DP_ERR_OUT_OF_RANGE,
          "rig file '" + path + "': " + std::to_string(cams.size()) +
              " cameras; a tracker takes 1.." + std::to_string(kMaxCameras));
  std::vector<RigCamera> out;
  for (size_t i = 0; i < cams.size(); ++i) {
    const std::string where = jf::index("cameras", i);
    RigCamera rc;
    rc.camera = load_camera(resolve(
        jf::as_string(jf::member(cams[i], "calibration", where), jf::field(where, "calibration"))));
    rc.camera.name = "camera " + std::to_string(i) + " (" + rc.camera.name + ")";
    rc.camera.world_T_camera = jf::as_pose(jf::member(cams[i], "world_T_camera", where),
                                           jf::field(where, "world_T_camera"), unit);
    const auto *images = jf::optional_member(cams[i], "images", where);
    const auto *video = jf::optional_member(cams[i], "video", where);
    require((images != nullptr) != (video != nullptr), DP_ERR_PARSE,
            "rig file '" + path + "': " + where +
                " needs exactly one of \"images\" (a folder) or \"video\" (a file)");
    if (images) rc.images = resolve(jf::as_string(*images, jf::field(where, "images")));
    if (video) rc.video = resolve(jf::as_string(*video, jf::field(where, "video")));
    if (const auto *fps = jf::optional_member(cams[i], "fps", where))
      rc.fps = jf::as_number(*fps, jf::field(where, "fps"));
    require(rc.fps > 0 && rc.fps <= 10000, DP_ERR_OUT_OF_RANGE,
            "rig file '" + path + "': " + where + ".fps must be in (0, 10000]");
    if (const auto *ts = jf::optional_member(cams[i], "timestamps", where)) {
      const std::string what = "rig file '" + path + "': " + where + " (" + rc.camera.name + ")";
      const std::string field = jf::field(where, "timestamps");
      if (!ts->is_object()) {
        rc.timestamps = load_timestamps(resolve(jf::as_string(*ts, field)), what);
      } else {
        const std::string from =
            jf::as_string(jf::member(*ts, "from", field), jf::field(field, "from"));
        if (from == "file_names") {
          require(images != nullptr, DP_ERR_PARSE,
                  what + ": timestamps from file names need \"images\" (a folder)");
          double unit_s = 1.0;
          if (const auto *u = jf::optional_member(*ts, "unit", field))
            unit_s = time_unit_seconds(jf::as_string(*u, jf::field(field, "unit")),
                                       jf::field(field, "unit"));
          rc.timestamps = times_from_file_names(image_files(rc.images), unit_s, what);
        } else {
          require(from == "video", DP_ERR_UNKNOWN_NAME,
                  what + ": " + jf::field(field, "from") + " is '" + from +
                      "'; expected file_names or video");
          require(video != nullptr, DP_ERR_PARSE,
                  what + ": timestamps from the video need \"video\" (a file)");
          rc.video_times = true;
        }
      }
    }
    out.push_back(std::move(rc));
  }
  return out;
}

}  // namespace dp::vision
