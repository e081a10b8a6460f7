// Reading a path file ("demoplan.path", version 1) back: the inverse of path_to_json in
// path_json.cpp. Strict: every key the dp_path accessors need must be there with its
// type; the report's other keys are optional (a hand-made file may leave them out) but
// checked when present. Unknown keys are ignored: later writers of format 1 may add
// keys (docs/file-formats.md). Errors name the file and the field, e.g.
// "path.json: poses[3]: quaternion norm is 1.2, expected 1 (within 1e-6)".
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/input_limits.hpp"
#include "core/json_fields.hpp"
#include "core/pose.hpp"
#include "io/path_json.hpp"

namespace dp::io {
using namespace dp::plan;  // the results a path file holds

namespace {

using json_fields::describe;
using json_fields::field;
using json_fields::index;
using json_fields::member;
using json_fields::optional_member;
using nlohmann::json;

std::string read_text(const std::string &file) {
  return read_input_file(file, "path file", input_limit(DP_INPUT_JSON));
}

json parse(const std::string &text) { return json_fields::parse_json(text, "not JSON"); }

std::string text_of(const json &j, const std::string &where) {
  require(j.is_string(), DP_ERR_PARSE, where + ": expected a string, got " + describe(j));
  return j.get<std::string>();
}

bool bool_of(const json &j, const std::string &where) {
  require(j.is_boolean(), DP_ERR_PARSE, where + ": expected true or false, got " + describe(j));
  return j.get<bool>();
}

std::uint64_t count_of(const json &j, const std::string &where) {
  require(j.is_number_unsigned() || (j.is_number_integer() && j.get<std::int64_t>() >= 0),
          DP_ERR_PARSE,
          where + ": expected a non-negative integer, got " +
              (j.is_number() ? "the number " + j.dump() : describe(j)));
  return j.get<std::uint64_t>();
}

// A number where the writer may have put null: nlohmann writes NaN and infinity as null.
double number_of(const json &j, const std::string &where) {
  require(!j.is_null(), DP_ERR_NOT_FINITE,
          where + ": null (a NaN or infinite number when written)");
  require(j.is_number(), DP_ERR_PARSE, where + ": expected a number, got " + describe(j));
  const double v = j.get<double>();
  require(std::isfinite(v), DP_ERR_NOT_FINITE, where + ": the number is not finite");
  return v;
}

double time_of(const json &j, const std::string &where) {
  const double v = number_of(j, where);
  require(v >= 0, DP_ERR_OUT_OF_RANGE, where + ": a time must be >= 0, got " + j.dump());
  return v;
}

const json &array_of(const json &obj, const std::string &key) {
  const json &a = member(obj, key, "");
  require(a.is_array(), DP_ERR_PARSE, key + ": expected an array, got " + describe(a));
  return a;
}

// 7 numbers x y z qw qx qy qz with a unit quaternion: copied to out7 exactly as written,
// returned as an isometry.
Isometry pose_of(const json &j, const std::string &where, double *out7) {
  require(j.is_array() && j.size() == 7, DP_ERR_PARSE,
          where + ": expected 7 numbers x y z qw qx qy qz, got " + describe(j));
  for (size_t k = 0; k < 7; ++k) out7[k] = number_of(j[k], index(where, k));
  return pose_from7(out7, where);  // BAD_QUATERNION: "where: quaternion norm is ..."
}

void poses_of(const json &obj, const std::string &key, std::vector<Isometry> &poses,
              std::vector<double> &poses7) {
  const json &a = array_of(obj, key);
  poses7.assign(7 * a.size(), 0.0);
  poses.clear();
  for (size_t i = 0; i < a.size(); ++i)
    poses.push_back(pose_of(a[i], index(key, i), &poses7[7 * i]));
}

std::vector<std::size_t> indices_of(const json &obj, const std::string &key) {
  const json &a = array_of(obj, key);
  std::vector<std::size_t> v;
  for (size_t i = 0; i < a.size(); ++i) {
    const std::uint64_t x = count_of(a[i], index(key, i));
    require(x <= std::numeric_limits<std::size_t>::max(), DP_ERR_OUT_OF_RANGE,
            index(key, i) + ": too large");
    v.push_back(static_cast<std::size_t>(x));
  }
  return v;
}

// "start", "goal" or "key <demonstration index>" (guided_planner.cpp's labels) -> the
// dp_path_segment id: -1, -2 or the index.
std::int64_t waypoint_of(const std::string &label, const std::string &where) {
  if (label == "start") return -1;
  if (label == "goal") return -2;
  if (label == "goal approach") return -3;
  if (label == "start departure") return -4;
  const std::string digits = label.rfind("key ", 0) == 0 ? label.substr(4) : std::string();
  bool ok = !digits.empty() && digits.size() <= 18;  // fits int64
  for (char c : digits) ok = ok && c >= '0' && c <= '9';
  require(ok, DP_ERR_PARSE,
          where + ": \"" + label +
              "\" is not a waypoint (expected \"start\", \"goal\", \"goal approach\", \"start "
              "departure\" or \"key <index>\")");
  return std::stoll(digits);
}

SegmentReport segment_of(const json &s, const std::string &where) {
  require(s.is_object(), DP_ERR_PARSE, where + ": expected an object, got " + describe(s));
  SegmentReport r;
  r.from = text_of(member(s, "from", where), field(where, "from"));
  r.to = text_of(member(s, "to", where), field(where, "to"));
  r.from_index = waypoint_of(r.from, field(where, "from"));
  r.to_index = waypoint_of(r.to, field(where, "to"));
  require(r.from_index != -2, DP_ERR_PARSE,
          field(where, "from") + ": a segment cannot start at the goal");
  require(r.to_index != -1, DP_ERR_PARSE,
          field(where, "to") + ": a segment cannot end at the start");
  r.planner = text_of(member(s, "planner", where), field(where, "planner"));
  r.time = time_of(member(s, "time_s", where), field(where, "time_s"));
  const std::uint64_t attempts = count_of(member(s, "attempts", where), field(where, "attempts"));
  require(attempts <= static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()),
          DP_ERR_OUT_OF_RANGE, field(where, "attempts") + ": too large");
  r.attempts = static_cast<int>(attempts);
  r.solved = bool_of(member(s, "solved", where), field(where, "solved"));
  if (const json *p = optional_member(s, "poses", where))
    r.states = count_of(*p, field(where, "poses"));
  return r;
}

AttemptReport attempt_of(const json &a, const std::string &where) {
  require(a.is_object(), DP_ERR_PARSE, where + ": expected an object, got " + describe(a));
  AttemptReport r;
  r.from = text_of(member(a, "from", where), field(where, "from"));
  r.to = text_of(member(a, "to", where), field(where, "to"));
  r.planner = text_of(member(a, "planner", where), field(where, "planner"));
  r.budget = time_of(member(a, "budget_s", where), field(where, "budget_s"));
  r.time = time_of(member(a, "time_s", where), field(where, "time_s"));
  r.solved = bool_of(member(a, "solved", where), field(where, "solved"));
  r.outcome = text_of(member(a, "outcome", where), field(where, "outcome"));
  return r;
}

ReplacedCandidate replaced_of(const json &c, const std::string &where, double *original7,
                              double *replacement7) {
  require(c.is_object(), DP_ERR_PARSE, where + ": expected an object, got " + describe(c));
  ReplacedCandidate r;
  r.index = count_of(member(c, "index", where), field(where, "index"));
  r.original = pose_of(member(c, "original", where), field(where, "original"), original7);
  r.replacement =
      pose_of(member(c, "replacement", where), field(where, "replacement"), replacement7);
  r.distance = number_of(member(c, "distance", where), field(where, "distance"));
  r.translation_m = number_of(member(c, "translation_m", where), field(where, "translation_m"));
  r.rotation_rad = number_of(member(c, "rotation_rad", where), field(where, "rotation_rad"));
  if (const json *m = optional_member(c, "method", where))
    r.method = text_of(*m, field(where, "method"));
  return r;
}

PlanStatus status_of(const std::string &name) {
  for (PlanStatus s :
       {PlanStatus::solved, PlanStatus::timeout, PlanStatus::infeasible, PlanStatus::cancelled})
    if (name == to_string(s)) return s;
  throw Error(DP_ERR_UNKNOWN_NAME,
              "status: unknown status \"" + name +
                  "\" (expected \"solved\", \"timeout\", \"infeasible\" or \"cancelled\")");
}

// An optional key that, when present, must hold exactly `expected`.
void require_fixed(const json &doc, const std::string &key, const std::string &expected) {
  const json *v = optional_member(doc, key, "");
  if (!v) return;
  const std::string got = text_of(*v, key);
  require(got == expected, DP_ERR_UNSUPPORTED,
          key + ": \"" + got + "\" is not supported (path files use \"" + expected + "\")");
}

PathFile read(const json &doc) {
  require(doc.is_object(), DP_ERR_PARSE,
          "the document must be a JSON object, got " + describe(doc));
  const std::string format = text_of(member(doc, "format", ""), "format");
  require(format == "demoplan.path", DP_ERR_PARSE,
          "format: \"" + format + "\", expected \"demoplan.path\" (not a demoplan path file)");
  const json &version = member(doc, "version", "");
  require(version.is_number_integer(), DP_ERR_PARSE,
          "version: expected an integer, got " +
              (version.is_number() ? version.dump() : describe(version)));
  require(version.get<std::int64_t>() == 1, DP_ERR_UNSUPPORTED,
          "version: " + version.dump() + " is not supported (this build reads version 1)");
  require_fixed(doc, "units", "m");
  require_fixed(doc, "pose_layout", "x y z qw qx qy qz");

  PathFile f;
  ObjectPlanResult &o = f.result;
  GuidedResult &g = o.guided;
  g.status = status_of(text_of(member(doc, "status", ""), "status"));
  g.message = text_of(member(doc, "message", ""), "message");
  g.planner = text_of(member(doc, "planner", ""), "planner");
  g.seed = count_of(member(doc, "seed", ""), "seed");
  poses_of(doc, "poses", g.path, f.poses7);
  poses_of(doc, "raw_poses", g.raw_path, f.raw7);
  require(g.status != PlanStatus::solved || g.path.size() >= 2, DP_ERR_PARSE,
          "poses: a solved path has at least the start and the goal, got " +
              std::to_string(g.path.size()) + " pose(s)");
  g.used_key_poses = indices_of(doc, "used_key_poses");
  o.candidates = indices_of(doc, "candidates");
  const json &segments = array_of(doc, "segments");
  for (size_t i = 0; i < segments.size(); ++i)
    g.segments.push_back(segment_of(segments[i], index("segments", i)));
  const json &replaced = array_of(doc, "replaced");
  f.replaced7.resize(replaced.size());
  for (size_t i = 0; i < replaced.size(); ++i)
    g.replaced.push_back(replaced_of(replaced[i], index("replaced", i), f.replaced7[i].data(),
                                     f.replaced7[i].data() + 7));
  g.validity_checks = count_of(member(doc, "validity_checks", ""), "validity_checks");
  g.total_time = time_of(member(doc, "total_time_s", ""), "total_time_s");

  // The rest of the report: optional.
  if (const json *a = optional_member(doc, "attempts", "")) {
    require(a->is_array(), DP_ERR_PARSE, "attempts: expected an array, got " + describe(*a));
    for (size_t i = 0; i < a->size(); ++i)
      g.attempts.push_back(attempt_of((*a)[i], index("attempts", i)));
  }
  if (const json *a = optional_member(doc, "skipped", "")) {
    require(a->is_array(), DP_ERR_PARSE, "skipped: expected an array, got " + describe(*a));
    for (size_t i = 0; i < a->size(); ++i) {
      const std::string where = index("skipped", i);
      SkippedCandidate c;
      c.index = count_of(member((*a)[i], "index", where), field(where, "index"));
      c.reason = text_of(member((*a)[i], "reason", where), field(where, "reason"));
      g.skipped.push_back(c);
    }
  }
  if (const json *v = optional_member(doc, "subdivision_candidates", ""))
    o.subdivision_candidates = count_of(*v, "subdivision_candidates");
  if (const json *v = optional_member(doc, "postprocess_time_s", ""))
    g.postprocess_time = time_of(*v, "postprocess_time_s");
  if (const json *v = optional_member(doc, "postprocessed", ""))
    g.postprocessed = bool_of(*v, "postprocessed");
  if (const json *v = optional_member(doc, "rotation_length_m", ""))
    o.rotation_length = number_of(*v, "rotation_length_m");
  o.min_clearance = std::numeric_limits<double>::quiet_NaN();
  if (const json *c = optional_member(doc, "certification", "")) {
    require(c->is_object(), DP_ERR_PARSE, "certification: expected an object, got " + describe(*c));
    auto read = [&](const char *key, double &to) {
      if (const json *v = optional_member(*c, key, "certification")) {
        if (v->is_null()) return;  // min_clearance_m without a path
        to = number_of(*v, field("certification", key));
      }
    };
    read("resolution_m", o.resolution);
    read("part_radius_m", o.part_radius);
    read("min_clearance_m", o.min_clearance);
    read("clearance_step_m", o.clearance_step);
    read("clearance_margin_m", o.clearance_margin);
  }
  return f;
}

}  // namespace

PathFile read_path_json(const std::string &file) {
  try {
    return read(parse(read_text(file)));
  } catch (const Error &e) {
    throw Error(e.status(), file + ": " + e.what());
  }
}

}  // namespace dp::io
