#include "io/scene_json.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/input_limits.hpp"
#include "core/json_fields.hpp"
#include "core/log.hpp"
#include "core/stop.hpp"

namespace dp {
namespace {

namespace fs = std::filesystem;
using namespace json_fields;

double unit_of(const json &doc) {
  const json *u = optional_member(doc, "units", "");
  if (!u) return 1.0;  // SI unless the file says otherwise
  const std::string name = as_string(*u, "units");
  if (name == "m") return 1.0;
  if (name == "cm") return 0.01;
  if (name == "mm") return 0.001;
  throw Error(DP_ERR_UNKNOWN_NAME,
              "units: unknown unit \"" + name + "\" (expected \"m\", \"cm\" or \"mm\")");
}

// Unknown keys are probably typos, but they may also be notes a tool added; report them
// without failing. Keys starting with '_' and "description" / "comment" are notes.
void warn_unknown_keys(const json &obj, std::initializer_list<const char *> known,
                       const std::string &where, const std::string &file) {
  if (!obj.is_object()) return;  // the caller reports the type
  for (const auto &kv : obj.items()) {
    const std::string &k = kv.key();
    if (k.empty() || k[0] == '_' || k == "description" || k == "comment") continue;
    if (std::find_if(known.begin(), known.end(), [&](const char *s) { return k == s; }) ==
        known.end())
      log(DP_LOG_WARNING,
          file + ": " + (where.empty() ? "" : where + ": ") + "ignoring unknown key \"" + k + "\"");
  }
}

// The "constraints" object (docs/file-formats.md). Unknown keys are errors here: a typo
// must not silently free an axis the task forbids.
TaskConstraints constraints_of(const json &c) {
  require(c.is_object(), DP_ERR_PARSE, "expected an object, got " + describe(c));
  static const char *known[] = {"frame", "roll_deg", "pitch_deg", "yaw_deg", "locked"};
  for (auto it = c.begin(); it != c.end(); ++it)
    require(
        std::find_if(std::begin(known), std::end(known),
                     [&](const char *k) { return it.key() == k; }) != std::end(known),
        DP_ERR_PARSE,
        "unknown key \"" + it.key() + "\" (expected frame, roll_deg, pitch_deg, yaw_deg, locked)");
  TaskConstraints t;
  if (const json *f = optional_member(c, "frame", "constraints")) {
    const std::string v = as_string(*f, "constraints.frame");
    require(v == "start" || v == "scene", DP_ERR_UNKNOWN_NAME,
            "constraints.frame: unknown frame \"" + v + "\" (expected \"start\" or \"scene\")");
    t.frame = v == "start" ? TaskConstraints::Frame::start : TaskConstraints::Frame::scene;
  }
  const char *ranges[] = {"roll_deg", "pitch_deg", "yaw_deg"};
  for (int i = 0; i < 3; ++i) {
    const json *r = optional_member(c, ranges[i], "constraints");
    if (!r) continue;
    const std::vector<double> v = as_numbers(*r, 2, std::string("constraints.") + ranges[i]);
    t.rotation_bounded[i] = true;
    t.rpy_min[i] = v[0] * M_PI / 180.0;
    t.rpy_max[i] = v[1] * M_PI / 180.0;
  }
  if (const json *l = optional_member(c, "locked", "constraints")) {
    require(l->is_array(), DP_ERR_PARSE,
            "constraints.locked: expected an array of axis names, got " + describe(*l));
    for (size_t k = 0; k < l->size(); ++k) {
      const std::string where = index("constraints.locked", k);
      const std::string name = as_string((*l)[k], where);
      int axis = -1;
      for (int a = 0; a < 6; ++a)
        if (name == constraint_axis_name(a)) axis = a;
      require(axis >= 0, DP_ERR_UNKNOWN_NAME,
              where + ": unknown axis \"" + name + "\" (expected x, y, z, roll, pitch or yaw)");
      t.locked[axis] = true;
    }
  }
  return t;
}

class SceneReader {
 public:
  SceneReader(const std::string &path, CallLimits *limits)
      : path_(path), dir_(fs::path(path).parent_path()), limits_(limits) {}

  std::unique_ptr<Scene> read(const json &doc) {
    require(doc.is_object(), DP_ERR_PARSE,
            "the document must be a JSON object, got " + describe(doc));
    warn_unknown_keys(
        doc, {"units", "obstacles", "object", "start", "goal", "bounds", "constraints"}, "", path_);
    unit_ = unit_of(doc);
    auto scene = std::make_unique<Scene>();
    const json &obstacles = member(doc, "obstacles", "");
    require(obstacles.is_array(), DP_ERR_PARSE,
            "obstacles: expected an array, got " + describe(obstacles));
    for (size_t i = 0; i < obstacles.size(); ++i) {
      const std::string where = index("obstacles", i);
      const json &o = obstacles[i];
      require(o.is_object(), DP_ERR_PARSE, where + ": expected an object, got " + describe(o));
      warn_unknown_keys(o, {"name", "mesh", "pose", "scale", "up_axis"}, where, path_);
      const std::string name = as_string(member(o, "name", where), field(where, "name"));
      auto mesh = read_mesh(o, where);
      const Isometry pose = as_pose(member(o, "pose", where), field(where, "pose"), unit_);
      with_field(field(where, "name"), [&] { scene->add_obstacle(name, mesh, pose); });
    }
    const json &object = member(doc, "object", "");
    require(object.is_object(), DP_ERR_PARSE,
            "object: expected an object, got " + describe(object));
    warn_unknown_keys(object, {"name", "mesh", "mesh_pose", "scale", "up_axis"}, "object", path_);
    const std::string name = as_string(member(object, "name", "object"), "object.name");
    auto mesh = read_mesh(object, "object");
    const json *mp = optional_member(object, "mesh_pose", "object");
    const Isometry mesh_pose = mp ? as_pose(*mp, "object.mesh_pose", unit_) : Isometry::Identity();
    with_field("object.name", [&] { scene->set_object(name, mesh, mesh_pose); });
    scene->set_start(as_pose(member(doc, "start", ""), "start", unit_));
    scene->set_goal(as_pose(member(doc, "goal", ""), "goal", unit_));
    const json &b = member(doc, "bounds", "");
    warn_unknown_keys(b, {"min", "max"}, "bounds", path_);
    const std::vector<double> lo = as_numbers(member(b, "min", "bounds"), 3, "bounds.min");
    const std::vector<double> hi = as_numbers(member(b, "max", "bounds"), 3, "bounds.max");
    with_field("bounds", [&] {
      scene->set_bounds(Eigen::Vector3d(lo[0], lo[1], lo[2]) * unit_,
                        Eigen::Vector3d(hi[0], hi[1], hi[2]) * unit_);
    });
    if (const json *c = optional_member(doc, "constraints", ""))
      with_field("constraints", [&] { scene->set_constraints(constraints_of(*c)); });
    scene->commit();
    return scene;
  }

 private:
  // Runs f, prefixing any error with the field it concerns.
  template <class F>
  static void with_field(const std::string &where, F &&f) {
    try {
      f();
    } catch (const Error &e) {
      throw Error(e.status(), where + ": " + e.what());
    }
  }

  std::shared_ptr<const Mesh> read_mesh(const json &entry, const std::string &where) {
    const std::string file = as_string(member(entry, "mesh", where), field(where, "mesh"));
    require(!file.empty(), DP_ERR_PARSE, field(where, "mesh") + ": empty path");
    double scale = 1.0;
    if (const json *s = optional_member(entry, "scale", where)) {
      scale = as_number(*s, field(where, "scale"));
      require(scale > 0, DP_ERR_OUT_OF_RANGE,
              field(where, "scale") + ": must be > 0, got " + std::to_string(scale));
    }
    int32_t up_axis = DP_UP_AXIS_KEEP;
    if (const json *u = optional_member(entry, "up_axis", where)) {
      const std::string v = as_string(*u, field(where, "up_axis"));
      require(v == "keep" || v == "convert", DP_ERR_UNKNOWN_NAME,
              field(where, "up_axis") + ": unknown value \"" + v +
                  "\" (expected \"keep\" or \"convert\")");
      up_axis = v == "keep" ? DP_UP_AXIS_KEEP : DP_UP_AXIS_CONVERT;
    }
    const fs::path p = fs::path(file).is_absolute() ? fs::path(file) : dir_ / file;
    // Vertices are in the scene's units, times the entry's own scale.
    const auto key = std::make_tuple(p.lexically_normal().string(), scale * unit_, up_axis);
    auto &slot = meshes_[key];
    if (!slot)
      with_field(field(where, "mesh"), [&] {
        stop_if(limits_, "loading the scene's meshes");
        slot = std::make_shared<const Mesh>(
            load_mesh(std::get<0>(key), std::get<1>(key), up_axis, limits_));
      });
    return slot;
  }

  std::string path_;
  fs::path dir_;
  CallLimits *limits_;
  double unit_ = 1.0;
  std::map<std::tuple<std::string, double, int32_t>, std::shared_ptr<const Mesh>> meshes_;
};

}  // namespace

std::unique_ptr<Scene> parse_scene_json(const std::string &text, const std::string &path,
                                        CallLimits *limits) {
  try {
    const json doc = json_fields::parse_json(text);  // syntax errors and number overflow
    stop_if(limits, "parsing the scene file");
    return SceneReader(path, limits).read(doc);
  } catch (const Error &e) {
    throw Error(e.status(), path + ": " + e.what());
  }
}

std::unique_ptr<Scene> load_scene_json(const std::string &path, CallLimits *limits) {
  return parse_scene_json(read_input_file(path, "scene file", input_limit(DP_INPUT_JSON)), path,
                          limits);
}

}  // namespace dp
