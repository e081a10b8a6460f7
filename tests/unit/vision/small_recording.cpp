#include "small_recording.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "test_support.hpp"
#include "vision/render/recording.hpp"

namespace dp::vision::test {

const SmallRecording &small_recording() {
  static const SmallRecording rec = [] {
    SmallRecording r;
    r.scratch = temp_path("scratch");
    std::filesystem::create_directories(r.scratch);
    const char *made = std::getenv("DEMOPLAN_SMALL_RECORDING");
    if (made && std::filesystem::exists(std::string(made) + "/rig.json")) {
      r.dir = made;
    } else {
      r.dir = temp_path("small_recording");
      render::write_recording(
          render::l_insertion_recording(
              std::string(DEMOPLAN_SOURCE_DIR) + "/examples/scenes/l_insertion/demo.csv",
              render::small_recording_options()),
          r.dir);
    }
    std::ifstream(r.dir + "/rig.json") >> r.rig;
    std::ifstream(r.dir + "/objects.json") >> r.objects;
    for (auto &c : r.rig["cameras"]) {
      c["calibration"] = r.dir + "/" + c["calibration"].get<std::string>();
      c["images"] = r.dir + "/" + c["images"].get<std::string>();
    }
    return r;
  }();
  return rec;
}

std::string write_json(const std::string &name, const nlohmann::json &j) {
  const std::string path = small_recording().scratch + "/" + name;
  std::ofstream(path) << j.dump(1);
  return path;
}

void rig_pose(const nlohmann::json &rig, size_t c, double out7[7]) {
  const auto &p = rig["cameras"][c]["world_T_camera"];
  for (int k = 0; k < 3; ++k) out7[k] = p["xyz"][k].get<double>();
  for (int k = 0; k < 4; ++k) out7[3 + k] = p["quat_wxyz"][k].get<double>();
}

void set_rig_pose(nlohmann::json &rig, size_t c, const double p[7]) {
  rig["cameras"][c]["world_T_camera"] = {{"xyz", {p[0], p[1], p[2]}},
                                         {"quat_wxyz", {p[3], p[4], p[5], p[6]}}};
}

}  // namespace dp::vision::test
