// Scene JSON reader (docs/file-formats.md, "Scene JSON"): units, obstacles, object, start,
// goal, bounds. Lengths are converted to metres once, here.
#pragma once

#include <memory>
#include <string>

#include "core/deadline.hpp"
#include "geometry/scene.hpp"

namespace dp {

// Reads, validates and commits a scene. Mesh paths are relative to the file's directory.
// Throws dp::Error with the file and the field in the message (for example
// "scene.json: obstacles[1].pose.xyz: expected 3 numbers, got 2"): IO, PARSE (bad JSON,
// a missing or mistyped field), UNKNOWN_NAME (units, up_axis), every error of the mesh
// loader, NOT_FINITE, BAD_QUATERNION, INVALID_ARGUMENT (names), OUT_OF_RANGE (scale,
// bounds); TIMEOUT / CANCELLED when `limits` (may be null) say stop: polled before and
// while each mesh loads, not during the commit (collision structures). Start and goal
// are not checked against bounds or collisions here.
std::unique_ptr<Scene> load_scene_json(const std::string &path, CallLimits *limits = nullptr);

// Parses JSON text; `path` names the file in messages and locates the meshes.
std::unique_ptr<Scene> parse_scene_json(const std::string &text, const std::string &path,
                                        CallLimits *limits = nullptr);

}  // namespace dp
