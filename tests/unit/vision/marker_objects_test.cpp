// Marker layouts in JSON: units, dictionaries (predefined, AprilTag, custom files) and
// every rule that keeps a marker from naming two objects or having no size.
#include "vision/marker_objects.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace dp::vision {
namespace {

using nlohmann::json;

json two_objects() {
  return json::parse(R"({
    "units": "mm", "dictionary": "DICT_6X6_250",
    "objects": [
      {"name": "L", "markers": [
        {"id": 1, "side": 40, "pose": {"xyz": [0, 0, 30], "rpy_deg": [0, 0, 0]}},
        {"id": 2, "side": 40, "pose": {"xyz": [30, 0, 0], "rpy_deg": [0, 90, 0]}}]},
      {"name": "G", "markers": [
        {"id": 7, "side": 50, "pose": {"xyz": [0, 0, 0], "quat_wxyz": [1, 0, 0, 0]}},
        {"id": 8, "side": 50, "pose": {"xyz": [100, 0, 0]}}]}]})");
}

MarkerLayout parse(const json &j) { return parse_marker_layout(j, "layout.json", "."); }

TEST(MarkerLayout, ParsesUnitsPosesAndCorners) {
  const MarkerLayout l = parse(two_objects());
  ASSERT_EQ(l.objects.size(), 2u);
  EXPECT_EQ(l.dictionaries.size(), 1u);
  EXPECT_EQ(l.dictionaries[0].name, "DICT_6X6_250");
  const Marker &m = l.objects[0].markers[0];
  EXPECT_DOUBLE_EQ(m.side, 0.04);
  // top-left corner of a marker 30 mm up the z axis, unrotated: (-20, +20, 30) mm
  EXPECT_LT((m.corners[0] - Eigen::Vector3d(-0.02, 0.02, 0.03)).norm(), 1e-12);
  EXPECT_LT((m.corners[2] - Eigen::Vector3d(0.02, -0.02, 0.03)).norm(), 1e-12);
  // rotated 90 degrees about y: the marker's x axis points to -z
  const Marker &side = l.objects[0].markers[1];
  EXPECT_LT((side.corners[1] - Eigen::Vector3d(0.03, 0.02, -0.02)).norm(), 1e-12);
  EXPECT_FALSE(l.objects[0].planar);
  EXPECT_TRUE(l.objects[1].planar);
  EXPECT_EQ(l.object_index("G"), 1u);
  EXPECT_DP_ERROR(l.object_index("H"), DP_ERR_UNKNOWN_NAME, "L, G");
  const auto it = l.by_id.find({0, 8});
  ASSERT_NE(it, l.by_id.end());
  EXPECT_EQ(it->second, std::make_pair(size_t{1}, size_t{1}));
}

TEST(MarkerLayout, DictionaryNamesIncludeAprilTagFamilies) {
  for (const auto &[name, canonical] : std::vector<std::pair<std::string, std::string>>{
           {"DICT_4X4_50", "DICT_4X4_50"},
           {"6x6_250", "DICT_6X6_250"},
           {"dict_aruco_original", "DICT_ARUCO_ORIGINAL"},
           {"DICT_APRILTAG_36h11", "DICT_APRILTAG_36h11"},
           {"tag36h11", "DICT_APRILTAG_36h11"},
           {"APRILTAG_16H5", "DICT_APRILTAG_16h5"}}) {
    const Dictionary d = dictionary_by_name(name);
    EXPECT_EQ(d.name, canonical);
    EXPECT_EQ(d.apriltag, canonical.find("APRILTAG") != std::string::npos);
  }
  EXPECT_EQ(dictionary_by_name("tag36h11").size(), 587);
  EXPECT_EQ(dictionary_names().size(), 21u);
}

TEST(MarkerLayout, UnknownDictionaryIsNamed) {
  json j = two_objects();
  j["dictionary"] = "DICT_6X6_2500";
  EXPECT_DP_ERROR(parse(j), DP_ERR_UNKNOWN_NAME, "DICT_6X6_2500");
  EXPECT_DP_ERROR(parse(j), DP_ERR_UNKNOWN_NAME, "DICT_APRILTAG_36h11");
  j["dictionary"] = 42;
  EXPECT_DP_ERROR(parse(j), DP_ERR_PARSE, "dictionary");
}

TEST(MarkerLayout, CustomDictionaryFile) {
  DP_SHARED_FILE(path, "markers/opencv_contrib_4.6.0/tutorial_dict.yml");
  json j = two_objects();
  j["dictionary"] = {{"file", path}};
  const MarkerLayout l = parse(j);
  EXPECT_EQ(l.dictionaries[0].size(), 35);
  EXPECT_EQ(l.dictionaries[0].dict->markerSize, 6);
  j["dictionary"] = {{"file", "no_such_dict.yml"}};
  EXPECT_DP_ERROR(parse(j), DP_ERR_IO, "no_such_dict.yml");
}

TEST(MarkerLayout, MalformedDictionaryFileIsRejectedSafely) {
  // A code longer than markersize^2 would overflow OpenCV's own reader.
  const std::string bad = test::write_temp(
      "long_code.yml", "%YAML:1.0\nnmarkers: 1\nmarkersize: 3\nmarker_0: \"1010101011111111\"\n");
  EXPECT_DP_ERROR(dictionary_from_file(bad), DP_ERR_PARSE, "marker_0 must be 9 characters");
  const std::string missing = test::write_temp(
      "missing_code.yml", "%YAML:1.0\nnmarkers: 2\nmarkersize: 3\nmarker_0: \"101010101\"\n");
  EXPECT_DP_ERROR(dictionary_from_file(missing), DP_ERR_PARSE, "marker_1");
}

TEST(MarkerLayout, DuplicateIdsAcrossObjectsAreRejected) {
  json j = two_objects();
  j["objects"][1]["markers"][0]["id"] = 2;
  EXPECT_DP_ERROR(parse(j), DP_ERR_INVALID_ARGUMENT,
                  "marker id 2 of DICT_6X6_250 is also used by object 'L'");
  // The same id in different dictionaries is fine: they are different markers.
  j["objects"][1]["dictionary"] = "DICT_APRILTAG_36h11";
  EXPECT_NO_THROW(parse(j));
}

TEST(MarkerLayout, DuplicateObjectNamesAreRejected) {
  json j = two_objects();
  j["objects"][1]["name"] = "L";
  EXPECT_DP_ERROR(parse(j), DP_ERR_INVALID_ARGUMENT, "duplicate object name");
}

TEST(MarkerLayout, MarkersNeedAPositiveSizeAndAValidId) {
  json j = two_objects();
  j["objects"][0]["markers"][1]["side"] = 0;
  EXPECT_DP_ERROR(parse(j), DP_ERR_OUT_OF_RANGE, "objects[0] ('L').markers[1].side is 0");
  j["objects"][0]["markers"][1]["side"] = -5;
  EXPECT_DP_ERROR(parse(j), DP_ERR_OUT_OF_RANGE, "positive size");
  j = two_objects();
  j["objects"][0]["markers"][0]["id"] = 250;
  EXPECT_DP_ERROR(parse(j), DP_ERR_OUT_OF_RANGE, "ids 0..249");
  j["objects"][0]["markers"][0]["id"] = -1;
  EXPECT_DP_ERROR(parse(j), DP_ERR_OUT_OF_RANGE, "-1");
  j["objects"][0]["markers"][0]["id"] = 1.5;
  EXPECT_DP_ERROR(parse(j), DP_ERR_PARSE, "integer \"id\"");
}

TEST(MarkerLayout, StructuralErrorsNameTheField) {
  json j = two_objects();
  j["objects"][1]["markers"] = json::array();
  EXPECT_DP_ERROR(parse(j), DP_ERR_PARSE, "no markers");
  j = two_objects();
  j["objects"][0]["markers"][0]["pose"]["xyz"] = {1, 2};
  EXPECT_DP_ERROR(parse(j), DP_ERR_PARSE, "objects[0].markers[0].pose.xyz");
  j = two_objects();
  j["objects"][0]["markers"][0]["pose"] = {{"xyz", {0, 0, 0}}, {"quat_wxyz", {2, 0, 0, 0}}};
  EXPECT_DP_ERROR(parse(j), DP_ERR_BAD_QUATERNION, "quat_wxyz");
  j = two_objects();
  j["units"] = "inch";
  EXPECT_DP_ERROR(parse(j), DP_ERR_UNKNOWN_NAME, "inch");
  j = two_objects();
  j.erase("dictionary");
  EXPECT_DP_ERROR(parse(j), DP_ERR_PARSE, "no dictionary");
  EXPECT_DP_ERROR(parse(json::array()), DP_ERR_PARSE, "objects");
}

TEST(MarkerLayout, FilesAreReadWithTheirErrors) {
  EXPECT_DP_ERROR(load_marker_layout("/nonexistent/layout.json"), DP_ERR_IO,
                  "/nonexistent/layout.json");
  EXPECT_DP_ERROR(load_marker_layout(test::write_temp("bad.json", "{\"objects\": [")), DP_ERR_PARSE,
                  "not valid JSON");
  const MarkerLayout l = load_marker_layout(test::write_temp("good.json", two_objects().dump()));
  EXPECT_EQ(l.objects.size(), 2u);
}

}  // namespace
}  // namespace dp::vision
