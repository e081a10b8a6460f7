// A small rendering of the example recording (the L insertion, three cameras, 640x360,
// 11 frames) written to disk once per test process (well under a second), and helpers
// that derive the rigs of a user's slips from its rig.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace dp::vision::test {

struct SmallRecording {
  std::string dir;      // rig.json, objects.json, camera<i>.yml, camera<i>/, truth.csv
  nlohmann::json rig;   // rig.json with absolute paths
  nlohmann::json objects;
};

const SmallRecording &small_recording();

// Writes `j` as `name` in the recording's folder; returns the path.
std::string write_json(const std::string &name, const nlohmann::json &j);

// world_T_camera of rig camera c as x y z qw qx qy qz, and back.
void rig_pose(const nlohmann::json &rig, size_t c, double out7[7]);
void set_rig_pose(nlohmann::json &rig, size_t c, const double pose7[7]);

}  // namespace dp::vision::test
