// Marker objects: rigid parts carrying several square markers, read from JSON.
//
//   {"units": "mm",                          optional: m (default), cm, mm
//    "dictionary": "DICT_6X6_250",           or {"file": "my_dict.yml"} (relative to the file)
//    "objects": [{"name": "L",
//                 "dictionary": ...,         optional, overrides the top-level one
//                 "markers": [{"id": 3, "side": 40,
//                              "pose": {"xyz": [0, 0, 20], "rpy_deg": [0, 0, 0]}}]}]}
//
// "side" is the outer edge of the marker's black border; "pose" is object_T_marker
// (any pose form of io/json_fields.hpp; identity when absent), the marker frame being
// OpenCV's: origin at the centre, x right, y up, z out of the face.
#pragma once

#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/pose.hpp"
#include "vision/dictionary.hpp"

namespace dp::vision {

struct Marker {
  int id = 0;
  double side = 0;  // metres
  Isometry object_T_marker = Isometry::Identity();
  std::array<Eigen::Vector3d, 4> corners;  // in the object frame, detectMarkers' order
};

struct MarkerObject {
  std::string name;
  size_t dictionary = 0;  // index into MarkerLayout::dictionaries
  std::vector<Marker> markers;
  bool planar = false;  // all marker corners in one plane: poses may be ambiguous
};

struct MarkerLayout {
  std::vector<Dictionary> dictionaries;
  std::vector<MarkerObject> objects;
  // (dictionary index, marker id) -> (object index, marker index)
  std::map<std::pair<size_t, int>, std::pair<size_t, size_t>> by_id;

  // Index of the object called `name`; throws UNKNOWN_NAME listing the names.
  size_t object_index(const std::string &name) const;
};

// Corners of a square marker of side `s` in its own frame, detectMarkers' order:
// top-left, top-right, bottom-right, bottom-left = the order SOLVEPNP_IPPE_SQUARE needs.
std::array<Eigen::Vector3d, 4> marker_corners(double side);

// Loads and validates a layout. Throws IO, PARSE (naming the field), UNKNOWN_NAME
// (dictionary, units), OUT_OF_RANGE (side <= 0, id outside the dictionary),
// INVALID_ARGUMENT (duplicate object names or marker ids).
MarkerLayout load_marker_layout(const std::string &path);

// The same from parsed JSON; `source` names it in messages, `base_dir` resolves
// dictionary files.
MarkerLayout parse_marker_layout(const nlohmann::json &j, const std::string &source,
                                 const std::string &base_dir);

// Builds the lookup tables and checks the invariants above; for layouts made in code.
void finalize_layout(MarkerLayout &layout, const std::string &source);

}  // namespace dp::vision
