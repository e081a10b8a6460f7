// Typed access to JSON fields with messages that name the field's path
// (e.g. "obstacles[1].pose.xyz: expected 3 numbers, got a string"). All throw dp::Error.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/pose.hpp"

namespace dp::json_fields {

using nlohmann::json;

// Parses a JSON document. Throws PARSE: a syntax error (nlohmann's line and column, the
// quoted token cut to a short excerpt), or a number beyond the range of a double (1e400)
// naming the field where it stands ("cameras[0].world_T_camera.xyz[2]"). A syntax
// error's message starts with syntax_label.
json parse_json(const std::string &text, const std::string &syntax_label = "invalid JSON");

// "object", "array", "string", "number", "boolean" or "null", with an article.
std::string describe(const json &j);

// Required member of an object `obj` found at `where`. Throws PARSE if obj is not an
// object or the key is missing.
const json &member(const json &obj, const std::string &key, const std::string &where);
// Optional member; nullptr when absent.
const json *optional_member(const json &obj, const std::string &key, const std::string &where);

std::string as_string(const json &j, const std::string &where);
// A finite number. Throws PARSE (not a number) or NOT_FINITE.
double as_number(const json &j, const std::string &where);
// Exactly n finite numbers.
std::vector<double> as_numbers(const json &j, size_t n, const std::string &where);

// Child path: field(where, "pose") = "obstacles[1].pose"; index(where, 2) = "obstacles[2]".
std::string field(const std::string &where, const std::string &key);
std::string index(const std::string &where, size_t i);

// A pose: {"xyz", optional one of "rpy" | "rpy_deg" | "quat_wxyz"} or {"matrix": [16]}
// (row-major 4x4). Positions are multiplied by `length_unit` (metres per file unit).
// Throws PARSE, NOT_FINITE, BAD_QUATERNION (non-unit quaternion, not a rotation matrix).
Isometry as_pose(const json &j, const std::string &where, double length_unit);

}  // namespace dp::json_fields
