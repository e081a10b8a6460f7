// A small rendering of the example recording (the L insertion, three cameras, 640x360,
// 11 frames): the one the ctest fixture vision.small_recording.make wrote (environment
// DEMOPLAN_SMALL_RECORDING), or else rendered once per test process (about a second).
// Tests only read it; what they derive from it goes to `scratch`, per process.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace dp::vision::test {

struct SmallRecording {
  std::string dir;      // rig.json, objects.json, camera<i>.yml, camera<i>/, truth.csv
  std::string scratch;  // a per-process folder for derived files
  nlohmann::json rig;   // rig.json with absolute paths
  nlohmann::json objects;
};

const SmallRecording &small_recording();

// Writes `j` as `name` in the scratch folder; returns the path.
std::string write_json(const std::string &name, const nlohmann::json &j);

// world_T_camera of rig camera c as x y z qw qx qy qz, and back.
void rig_pose(const nlohmann::json &rig, size_t c, double out7[7]);
void set_rig_pose(nlohmann::json &rig, size_t c, const double pose7[7]);

}  // namespace dp::vision::test
