#include "vision/marker_objects.hpp"

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/input_limits.hpp"
#include "core/json_fields.hpp"
#include "vision/files.hpp"

namespace dp::vision {

namespace {

// Metres per unit of a layout's "units".
double unit_scale(const std::string &units, const std::string &field) {
  if (units == "m") return 1.0;
  if (units == "cm") return 0.01;
  if (units == "mm") return 0.001;
  throw Error(DP_ERR_UNKNOWN_NAME, field + ": unknown units '" + units + "'; expected m, cm or mm");
}

// A dictionary given by name or as {"file": path}; reuses an equal one already loaded.
size_t add_dictionary(MarkerLayout &layout, const nlohmann::json &j, const std::string &field,
                      const std::string &base_dir) {
  Dictionary d;
  if (j.is_string()) {
    d = dictionary_by_name(j.get<std::string>());
  } else {
    require(j.is_object() && j.contains("file") && j["file"].is_string(), DP_ERR_PARSE,
            field + " must be a dictionary name such as \"DICT_6X6_250\" or {\"file\": PATH}");
    std::filesystem::path p = j["file"].get<std::string>();
    if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
    d = dictionary_from_file(p.string());
  }
  for (size_t i = 0; i < layout.dictionaries.size(); ++i)
    if (layout.dictionaries[i].name == d.name) return i;
  layout.dictionaries.push_back(d);
  return layout.dictionaries.size() - 1;
}

// Largest distance of a corner from the plane of the first marker.
double planarity_error(const MarkerObject &o) {
  const Marker &m = o.markers.front();
  const Eigen::Vector3d n = m.object_T_marker.linear().col(2);
  const Eigen::Vector3d c = m.object_T_marker.translation();
  double worst = 0;
  for (const Marker &k : o.markers)
    for (const auto &p : k.corners) worst = std::max(worst, std::abs(n.dot(p - c)));
  return worst;
}

}  // namespace

std::array<Eigen::Vector3d, 4> marker_corners(double side) {
  const double h = 0.5 * side;
  return {Eigen::Vector3d(-h, h, 0), Eigen::Vector3d(h, h, 0), Eigen::Vector3d(h, -h, 0),
          Eigen::Vector3d(-h, -h, 0)};
}

size_t MarkerLayout::object_index(const std::string &name) const {
  std::string names;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].name == name) return i;
    names += (names.empty() ? "" : ", ") + objects[i].name;
  }
  throw Error(DP_ERR_UNKNOWN_NAME, "no marker object named '" + name + "'; the layout has " +
                                       (names.empty() ? std::string("none") : names));
}

void finalize_layout(MarkerLayout &layout, const std::string &source) {
  require(!layout.objects.empty(), DP_ERR_PARSE, source + ": no objects");
  layout.by_id.clear();
  for (size_t oi = 0; oi < layout.objects.size(); ++oi) {
    MarkerObject &o = layout.objects[oi];
    const std::string field = source + " objects[" + std::to_string(oi) + "] ('" + o.name + "')";
    require(!o.name.empty(), DP_ERR_PARSE, field + ": empty name");
    for (size_t k = 0; k < oi; ++k)
      require(layout.objects[k].name != o.name, DP_ERR_INVALID_ARGUMENT,
              field + ": duplicate object name (also objects[" + std::to_string(k) + "])");
    require(!o.markers.empty(), DP_ERR_PARSE, field + ": no markers");
    require(o.dictionary < layout.dictionaries.size(), DP_ERR_INTERNAL,
            field + ": bad dictionary index");
    const Dictionary &dict = layout.dictionaries[o.dictionary];
    for (size_t mi = 0; mi < o.markers.size(); ++mi) {
      Marker &m = o.markers[mi];
      const std::string mf = field + ".markers[" + std::to_string(mi) + "]";
      require(std::isfinite(m.side), DP_ERR_NOT_FINITE, mf + ".side is not finite");
      require(m.side > 0, DP_ERR_OUT_OF_RANGE,
              mf + ".side is " + std::to_string(m.side) + " m; a marker needs a positive size");
      require(m.id >= 0 && m.id < dict.size(), DP_ERR_OUT_OF_RANGE,
              mf + ".id " + std::to_string(m.id) + " is not in " + dict.name + " (ids 0.." +
                  std::to_string(dict.size() - 1) + ")");
      require_rotation(m.object_T_marker.linear(), mf + ".pose");
      require_finite(m.object_T_marker.translation().data(), 3, mf + ".pose");
      const auto local = marker_corners(m.side);
      for (int c = 0; c < 4; ++c) m.corners[c] = m.object_T_marker * local[c];
      const auto key = std::make_pair(o.dictionary, m.id);
      const auto it = layout.by_id.find(key);
      if (it != layout.by_id.end()) {
        const MarkerObject &other = layout.objects[it->second.first];
        throw Error(DP_ERR_INVALID_ARGUMENT, mf + ": marker id " + std::to_string(m.id) + " of " +
                                                 dict.name + " is also used by object '" +
                                                 other.name + "' (markers[" +
                                                 std::to_string(it->second.second) +
                                                 "]); every marker must identify one object");
      }
      layout.by_id[key] = {oi, mi};
    }
    double extent = 0;
    for (const Marker &m : o.markers) extent = std::max(extent, m.side);
    o.planar = planarity_error(o) <= 1e-6 + 1e-4 * extent;
  }
}

MarkerLayout parse_marker_layout(const nlohmann::json &j, const std::string &source,
                                 const std::string &base_dir) {
  require(j.is_object(), DP_ERR_PARSE, source + ": expected a JSON object with \"objects\"");
  double unit = 1.0;
  if (j.contains("units")) {
    require(j["units"].is_string(), DP_ERR_PARSE, source + ": units must be a string");
    unit = unit_scale(j["units"].get<std::string>(), source + " units");
  }
  MarkerLayout layout;
  const bool has_default = j.contains("dictionary");
  size_t default_dict = 0;
  if (has_default)
    default_dict = add_dictionary(layout, j["dictionary"], source + " dictionary", base_dir);
  require(j.contains("objects") && j["objects"].is_array(), DP_ERR_PARSE,
          source + ": missing array \"objects\"");
  for (size_t oi = 0; oi < j["objects"].size(); ++oi) {
    const nlohmann::json &jo = j["objects"][oi];
    const std::string field = source + " objects[" + std::to_string(oi) + "]";
    require(jo.is_object() && jo.contains("name") && jo["name"].is_string(), DP_ERR_PARSE,
            field + ": needs a string \"name\"");
    MarkerObject o;
    o.name = jo["name"].get<std::string>();
    if (jo.contains("dictionary")) {
      o.dictionary = add_dictionary(layout, jo["dictionary"], field + ".dictionary", base_dir);
    } else {
      require(has_default, DP_ERR_PARSE,
              field + ": no dictionary (give one at the top or per object)");
      o.dictionary = default_dict;
    }
    require(jo.contains("markers") && jo["markers"].is_array(), DP_ERR_PARSE,
            field + ": missing array \"markers\"");
    for (size_t mi = 0; mi < jo["markers"].size(); ++mi) {
      const nlohmann::json &jm = jo["markers"][mi];
      const std::string mf = field + ".markers[" + std::to_string(mi) + "]";
      require(jm.is_object() && jm.contains("id") && jm["id"].is_number_integer(), DP_ERR_PARSE,
              mf + ": needs an integer \"id\"");
      require(jm.contains("side") && jm["side"].is_number(), DP_ERR_PARSE,
              mf + ": needs a number \"side\" (edge length of the black square)");
      Marker m;
      const auto id = jm["id"].get<long long>();
      require(id >= 0 && id <= 1000000, DP_ERR_OUT_OF_RANGE,
              mf + ".id " + std::to_string(id) + " is out of range");
      m.id = static_cast<int>(id);
      m.side = jm["side"].get<double>() * unit;
      if (jm.contains("pose"))
        m.object_T_marker = json_fields::as_pose(jm["pose"], mf + ".pose", unit);
      o.markers.push_back(m);
    }
    layout.objects.push_back(std::move(o));
  }
  finalize_layout(layout, source);
  return layout;
}

MarkerLayout load_marker_layout(const std::string &path) {
  const std::string text = read_text_file(path, "marker layout", input_limit(DP_INPUT_JSON));
  nlohmann::json j;
  try {
    j = json_fields::parse_json(text,
                                "not valid JSON");  // syntax errors and numbers beyond a double
  } catch (const Error &e) {
    throw Error(e.status(), "marker layout '" + path + "': " + e.what());
  }
  const std::string base = std::filesystem::path(path).parent_path().string();
  return parse_marker_layout(j, "'" + path + "'", base.empty() ? "." : base);
}

}  // namespace dp::vision
