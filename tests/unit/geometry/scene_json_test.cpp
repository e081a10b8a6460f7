// Scene JSON: valid scenes in every pose form and unit, and every missing or mistyped field
// reported with its status and its path.
#include "io/scene_json.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/log.hpp"
#include "geometry/mesh_files.hpp"

namespace {

using nlohmann::json;
using testfiles::TempDir;

class SceneJson : public ::testing::Test {
 protected:
  TempDir dir{"scene"};

  void SetUp() override {
    std::filesystem::create_directory(dir.path("meshes"));
    testfiles::write_file(dir.path("meshes/cube.stl"),
                          testfiles::stl_binary(testfiles::make_box(1, 1, 1)));
    testfiles::write_file(dir.path("meshes/cube_mm.stl"),
                          testfiles::stl_binary(testfiles::make_box(1000, 1000, 1000)));
  }

  // Unit cubes [0,1]^3; the object's mesh pose centres its cube on the object frame.
  static json valid() {
    return json::parse(R"({
      "units": "m",
      "description": "a test scene",
      "obstacles": [
        {"name": "base", "mesh": "meshes/cube.stl", "pose": {"xyz": [0, 0, 0]}},
        {"name": "wall", "mesh": "meshes/cube.stl", "scale": 2,
         "pose": {"xyz": [5, 0, 0], "rpy_deg": [0, 0, 90]}}
      ],
      "object": {"name": "peg", "mesh": "meshes/cube.stl",
                 "mesh_pose": {"xyz": [-0.5, -0.5, -0.5]}},
      "start": {"xyz": [0.5, 0.5, 3], "rpy": [0, 0, 0]},
      "goal": {"xyz": [0.5, 0.5, 2], "quat_wxyz": [1, 0, 0, 0]},
      "bounds": {"min": [-5, -5, -5], "max": [5, 5, 5]}
    })");
  }

  std::string write(const json &j, const std::string &name = "scene.json") {
    testfiles::write_file(dir.path(name), j.dump(2));
    return dir.path(name);
  }

  dp_status status_of(const json &j, std::string *msg) {
    try {
      dp::load_scene_json(write(j));
      return DP_OK;
    } catch (const dp::Error &e) {
      *msg = e.what();
      return e.status();
    }
  }
};

TEST_F(SceneJson, LoadsAValidScene) {
  const auto s = dp::load_scene_json(write(valid()));
  ASSERT_TRUE(s->committed());
  ASSERT_EQ(s->obstacles().size(), 2u);
  EXPECT_EQ(s->obstacles()[0].name, "base");
  EXPECT_EQ(s->obstacles()[1].name, "wall");
  EXPECT_EQ(s->obstacles()[0].mesh->triangles.size(), 12u);
  EXPECT_EQ(s->obstacles()[1].mesh->max, Eigen::Vector3d(2, 2, 2));  // scale 2
  EXPECT_EQ(s->object()->mesh, s->obstacles()[0].mesh);              // same file and scale: shared
  const dp::Isometry wall = s->obstacles()[1].pose;
  EXPECT_TRUE(wall.translation().isApprox(Eigen::Vector3d(5, 0, 0)));
  EXPECT_TRUE(wall.linear().isApprox(dp::rpy_to_matrix(0, 0, M_PI / 2), 1e-12));
  EXPECT_TRUE(s->object()->mesh_pose.translation().isApprox(Eigen::Vector3d(-0.5, -0.5, -0.5)));
  EXPECT_EQ(s->start()->translation(), Eigen::Vector3d(0.5, 0.5, 3));
  EXPECT_EQ(s->goal()->translation(), Eigen::Vector3d(0.5, 0.5, 2));
  EXPECT_EQ(s->bounds()->min, Eigen::Vector3d(-5, -5, -5));
  EXPECT_NO_THROW(s->validate());
  // The object (centred at its frame) over the base cube at z = 1.2: 0.2 - 0.5 apart.
  dp::Isometry p = dp::Isometry::Identity();
  p.translation() = Eigen::Vector3d(0.5, 0.5, 1.7);
  EXPECT_NEAR(s->world().distance(p).distance, 0.2, 1e-9);
}

TEST_F(SceneJson, UnitsScalePositionsAndMeshes) {
  for (const auto &[units, factor] : {std::pair<std::string, double>{"mm", 1e-3}, {"cm", 1e-2}}) {
    SCOPED_TRACE(units);
    json j = valid();
    j["units"] = units;
    j["obstacles"][1]["scale"] = 1;
    j["obstacles"][1]["mesh"] = "meshes/cube_mm.stl";  // 1000 units on a side
    j["bounds"] = {{"min", {-9000, -9000, -9000}}, {"max", {9000, 9000, 9000}}};
    const auto s = dp::load_scene_json(write(j));
    EXPECT_TRUE(s->obstacles()[1].mesh->max.isApprox(Eigen::Vector3d::Constant(1000 * factor)));
    EXPECT_TRUE(s->obstacles()[0].mesh->max.isApprox(Eigen::Vector3d::Constant(factor)));
    EXPECT_TRUE(s->obstacles()[1].pose.translation().isApprox(Eigen::Vector3d(5 * factor, 0, 0)));
    EXPECT_TRUE(s->start()->translation().isApprox(Eigen::Vector3d(0.5, 0.5, 3) * factor));
    EXPECT_TRUE(
        s->object()->mesh_pose.translation().isApprox(Eigen::Vector3d::Constant(-0.5 * factor)));
    EXPECT_NEAR(s->bounds()->max.x(), 9000 * factor, 1e-12);
  }
  // No "units" means metres.
  json j = valid();
  j.erase("units");
  EXPECT_EQ(dp::load_scene_json(write(j))->start()->translation(), Eigen::Vector3d(0.5, 0.5, 3));
}

std::vector<std::string> warnings;
void collect_warning(int32_t, const char *msg, void *) { warnings.emplace_back(msg); }

TEST_F(SceneJson, UnknownKeysOutsidePosesAreWarnings) {
  json j = valid();
  j["colour"] = "red";
  j["_note"] = "ignored silently";
  j["obstacles"][0]["material"] = "steel";
  j["bounds"]["margin"] = 1;
  warnings.clear();
  dp::set_log_sink(collect_warning, nullptr, DP_LOG_WARNING);
  EXPECT_NO_THROW(dp::load_scene_json(write(j)));
  dp::set_log_sink(nullptr, nullptr, DP_LOG_WARNING);
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_NE(warnings[0].find("ignoring unknown key \"colour\""), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("obstacles[0]: ignoring unknown key \"material\""), std::string::npos)
      << warnings[1];
  EXPECT_NE(warnings[2].find("bounds: ignoring unknown key \"margin\""), std::string::npos)
      << warnings[2];
}

TEST_F(SceneJson, MatrixPoseAndAbsoluteMeshPath) {
  json j = valid();
  // Rotation of 90 degrees about z, translation (1, 2, 3).
  j["obstacles"][1]["pose"] = {{"matrix", {0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1}}};
  j["obstacles"][0]["mesh"] = dir.path("meshes/cube.stl");
  const auto s = dp::load_scene_json(write(j));
  const dp::Isometry T = s->obstacles()[1].pose;
  EXPECT_EQ(T.translation(), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(T.linear().isApprox(dp::rpy_to_matrix(0, 0, M_PI / 2), 1e-12));
}

TEST_F(SceneJson, StartAndGoalProblemsDoNotFailTheLoad) {
  json j = valid();
  j["start"]["xyz"] = {0.5, 0.5, 0.5};  // inside the base cube's surface region
  j["goal"]["xyz"] = {0.5, 0.5, 7};
  const auto s = dp::load_scene_json(write(j));
  try {
    s->validate();
    FAIL() << "expected a validation error";
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_IN_COLLISION);
    EXPECT_NE(std::string(e.what()).find("start"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'base'"), std::string::npos) << e.what();
  }
  j["start"]["xyz"] = {0.5, 0.5, 3};
  try {
    dp::load_scene_json(write(j))->validate();
    FAIL() << "expected a validation error";
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_OUT_OF_BOUNDS);
    EXPECT_NE(std::string(e.what()).find("goal pose at (0.5, 0.5, 7)"), std::string::npos)
        << e.what();
  }
}

struct Mutation {
  std::string label;
  std::function<void(json &)> edit;
  dp_status status;
  std::string part;  // expected in the message
};

std::vector<Mutation> mutations() {
  const auto rm = [](std::initializer_list<const char *> path) {
    std::vector<std::string> p(path.begin(), path.end());
    return [p](json &j) {
      json *cur = &j;
      for (size_t i = 0; i + 1 < p.size(); ++i)
        cur = std::isdigit(p[i][0]) ? &(*cur)[std::stoul(p[i])] : &(*cur)[p[i]];
      cur->erase(p.back());
    };
  };
  return {
      {"units unknown", [](json &j) { j["units"] = "inch"; }, DP_ERR_UNKNOWN_NAME,
       "units: unknown unit \"inch\""},
      {"units number", [](json &j) { j["units"] = 1; }, DP_ERR_PARSE,
       "units: expected a string, got a number"},
      {"obstacles missing", rm({"obstacles"}), DP_ERR_PARSE, "obstacles: missing"},
      {"obstacles object", [](json &j) { j["obstacles"] = json::object(); }, DP_ERR_PARSE,
       "obstacles: expected an array, got an object"},
      {"obstacle not object", [](json &j) { j["obstacles"][1] = 3; }, DP_ERR_PARSE,
       "obstacles[1]: expected an object, got a number"},
      {"obstacle name missing", rm({"obstacles", "1", "name"}), DP_ERR_PARSE,
       "obstacles[1].name: missing"},
      {"obstacle name number", [](json &j) { j["obstacles"][1]["name"] = 7; }, DP_ERR_PARSE,
       "obstacles[1].name: expected a string, got a number"},
      {"obstacle name empty", [](json &j) { j["obstacles"][1]["name"] = ""; },
       DP_ERR_INVALID_ARGUMENT, "obstacles[1].name: obstacle name must be 1..63 bytes"},
      {"obstacle name duplicate", [](json &j) { j["obstacles"][1]["name"] = "base"; },
       DP_ERR_INVALID_ARGUMENT, "obstacles[1].name: an obstacle named 'base' already exists"},
      {"mesh missing", rm({"obstacles", "1", "mesh"}), DP_ERR_PARSE, "obstacles[1].mesh: missing"},
      {"mesh array", [](json &j) { j["obstacles"][1]["mesh"] = json::array(); }, DP_ERR_PARSE,
       "obstacles[1].mesh: expected a string, got an array of 0"},
      {"mesh empty", [](json &j) { j["obstacles"][1]["mesh"] = ""; }, DP_ERR_PARSE,
       "obstacles[1].mesh: empty path"},
      {"mesh not found", [](json &j) { j["obstacles"][1]["mesh"] = "meshes/nope.stl"; }, DP_ERR_IO,
       "obstacles[1].mesh: "},
      {"mesh unsupported", [](json &j) { j["obstacles"][1]["mesh"] = "scene.json"; },
       DP_ERR_UNSUPPORTED, "obstacles[1].mesh: "},
      {"mesh garbage", [](json &j) { j["obstacles"][0]["mesh"] = "garbage.stl"; }, DP_ERR_PARSE,
       "obstacles[0].mesh: "},
      {"scale zero", [](json &j) { j["obstacles"][1]["scale"] = 0; }, DP_ERR_OUT_OF_RANGE,
       "obstacles[1].scale: must be > 0"},
      {"scale string", [](json &j) { j["obstacles"][1]["scale"] = "2"; }, DP_ERR_PARSE,
       "obstacles[1].scale: expected a number, got a string"},
      {"up_axis unknown", [](json &j) { j["obstacles"][1]["up_axis"] = "sideways"; },
       DP_ERR_UNKNOWN_NAME, "obstacles[1].up_axis: unknown value \"sideways\""},
      {"pose missing", rm({"obstacles", "1", "pose"}), DP_ERR_PARSE, "obstacles[1].pose: missing"},
      {"pose array",
       [](json &j) {
         j["obstacles"][1]["pose"] = {1, 2, 3};
       },
       DP_ERR_PARSE, "obstacles[1].pose: expected a pose object, got an array of 3"},
      {"xyz missing", rm({"obstacles", "1", "pose", "xyz"}), DP_ERR_PARSE,
       "obstacles[1].pose.xyz: missing"},
      {"xyz two numbers",
       [](json &j) {
         j["obstacles"][1]["pose"]["xyz"] = {1, 2};
       },
       DP_ERR_PARSE, "obstacles[1].pose.xyz: expected 3 numbers, got an array of 2"},
      {"xyz string element",
       [](json &j) {
         j["obstacles"][1]["pose"]["xyz"] = {1, "2", 3};
       },
       DP_ERR_PARSE,
       "obstacles[1].pose.xyz: expected 3 numbers, got an array whose element 1 is a string"},
      {"xyz null", [](json &j) { j["obstacles"][1]["pose"]["xyz"] = nullptr; }, DP_ERR_PARSE,
       "obstacles[1].pose.xyz: expected 3 numbers, got null"},
      {"rpy_deg four",
       [](json &j) {
         j["obstacles"][1]["pose"]["rpy_deg"] = {0, 0, 0, 0};
       },
       DP_ERR_PARSE, "obstacles[1].pose.rpy_deg: expected 3 numbers, got an array of 4"},
      {"two rotations",
       [](json &j) {
         j["obstacles"][1]["pose"]["rpy"] = {0, 0, 0};
       },
       DP_ERR_PARSE, "obstacles[1].pose: give only one of"},
      {"unknown pose key",
       [](json &j) {
         j["obstacles"][1]["pose"]["rpy_degs"] = {0, 0, 0};
       },
       DP_ERR_PARSE, "obstacles[1].pose: unknown key \"rpy_degs\""},
      {"quat not unit",
       [](json &j) {
         j["goal"]["quat_wxyz"] = {1, 1, 0, 0};
       },
       DP_ERR_BAD_QUATERNION, "goal.quat_wxyz: quaternion norm"},
      {"quat three",
       [](json &j) {
         j["goal"]["quat_wxyz"] = {1, 0, 0};
       },
       DP_ERR_PARSE, "goal.quat_wxyz: expected 4 numbers"},
      {"matrix not rotation",
       [](json &j) {
         j["start"] = {{"matrix", {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}};
       },
       DP_ERR_BAD_QUATERNION, "start.matrix: not a rotation"},
      {"matrix mirror",
       [](json &j) {
         j["start"] = {{"matrix", {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}};
       },
       DP_ERR_BAD_QUATERNION, "start.matrix: not a rotation"},
      {"matrix last row",
       [](json &j) {
         j["start"] = {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1}}};
       },
       DP_ERR_PARSE, "start.matrix: the last row must be 0 0 0 1"},
      {"matrix 12",
       [](json &j) {
         j["start"] = {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}}};
       },
       DP_ERR_PARSE, "start.matrix: expected 16 numbers, got an array of 12"},
      {"matrix and xyz",
       [](json &j) { j["start"]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; },
       DP_ERR_PARSE, "start: \"matrix\" cannot be combined"},
      {"object missing", rm({"object"}), DP_ERR_PARSE, "object: missing"},
      {"object string", [](json &j) { j["object"] = "peg"; }, DP_ERR_PARSE,
       "object: expected an object, got a string"},
      {"object name missing", rm({"object", "name"}), DP_ERR_PARSE, "object.name: missing"},
      {"object mesh missing", rm({"object", "mesh"}), DP_ERR_PARSE, "object.mesh: missing"},
      {"object mesh_pose bad", [](json &j) { j["object"]["mesh_pose"]["xyz"] = {0}; }, DP_ERR_PARSE,
       "object.mesh_pose.xyz: expected 3 numbers"},
      {"start missing", rm({"start"}), DP_ERR_PARSE, "start: missing"},
      {"goal missing", rm({"goal"}), DP_ERR_PARSE, "goal: missing"},
      {"goal rpy bool",
       [](json &j) {
         j["goal"] = {{"xyz", {0, 0, 0}}, {"rpy", {0, true, 0}}};
       },
       DP_ERR_PARSE, "goal.rpy: expected 3 numbers, got an array whose element 1 is a boolean"},
      {"bounds missing", rm({"bounds"}), DP_ERR_PARSE, "bounds: missing"},
      {"bounds array",
       [](json &j) {
         j["bounds"] = {1, 2};
       },
       DP_ERR_PARSE, "bounds: expected an object, got an array of 2"},
      {"bounds min missing", rm({"bounds", "min"}), DP_ERR_PARSE, "bounds.min: missing"},
      {"bounds max short",
       [](json &j) {
         j["bounds"]["max"] = {1, 2};
       },
       DP_ERR_PARSE, "bounds.max: expected 3 numbers"},
      {"bounds inverted",
       [](json &j) {
         j["bounds"]["max"] = {5, -6, 5};
       },
       DP_ERR_OUT_OF_RANGE, "bounds: bounds on y: min -5 is not below max -6"},
      {"document array", [](json &j) { j = json::array(); }, DP_ERR_PARSE,
       "the document must be a JSON object, got an array"},
  };
}

TEST_F(SceneJson, EveryMissingOrMistypedField) {
  testfiles::write_file(dir.path("garbage.stl"), "definitely not a mesh");
  for (const Mutation &m : mutations()) {
    SCOPED_TRACE(m.label);
    json j = valid();
    m.edit(j);
    std::string msg;
    EXPECT_EQ(status_of(j, &msg), m.status) << msg;
    EXPECT_NE(msg.find(m.part), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind(dir.path("scene.json") + ": ", 0), 0u)
        << "message starts with the file: " << msg;
  }
}

TEST_F(SceneJson, BadJsonAndBadFiles) {
  testfiles::write_file(dir.path("broken.json"), "{\n  \"units\": \"m\",\n}\n");
  try {
    dp::load_scene_json(dir.path("broken.json"));
    FAIL();
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_PARSE);
    EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  testfiles::write_file(dir.path("empty.json"), "");
  EXPECT_THROW(dp::load_scene_json(dir.path("empty.json")), dp::Error);
  // Numbers beyond double range are refused, as JSON has no infinity.
  json j = valid();
  j["start"]["xyz"] = {"HUGE", 0, 0};
  std::string text = j.dump();
  text.replace(text.find("\"HUGE\""), 6, "1e999");
  testfiles::write_file(dir.path("huge.json"), text);
  try {
    dp::load_scene_json(dir.path("huge.json"));
    FAIL();
  } catch (const dp::Error &e) {
    EXPECT_TRUE(e.status() == DP_ERR_PARSE || e.status() == DP_ERR_NOT_FINITE) << e.what();
  }
  for (const std::string &p : {dir.path("missing.json"), dir.dir()}) {
    try {
      dp::load_scene_json(p);
      FAIL();
    } catch (const dp::Error &e) {
      EXPECT_EQ(e.status(), DP_ERR_IO) << e.what();
    }
  }
}

}  // namespace
