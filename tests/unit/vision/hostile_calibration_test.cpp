// Issue 15: calibration and dictionary files that crashed, hung or exhausted the
// process through cv::FileStorage (tests/data/hostile/). Features no calibration file
// needs (NUL bytes, base64 blocks, YAML anchors and aliases) are rejected before OpenCV
// sees the text; the rest is parsed in the isolated loader, whose crash is reported.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/sanitizers.hpp"
#include "test_support.hpp"
#include "vision/camera.hpp"
#include "vision/dictionary.hpp"

namespace dp::vision {
namespace {

const std::string hostile = std::string(DEMOPLAN_SOURCE_DIR) + "/tests/data/hostile/";

TEST(HostileCalibration, TruncatedXmlCrashesTheLoaderNotUs) {
  // OpenCV's XML parser segfaults on a file that ends after an attribute's '='.
  const std::string f = hostile + "xml_truncated_after_attribute.xml";
  // (ASan catches the segfault itself; its report is the helper's exit code.)
  const std::string crash = built_with_asan ? "': the loader was stopped by AddressSanitizer"
                                            : "': the loader crashed with SIGSEGV";
  EXPECT_DP_ERROR(load_camera(f), DP_ERR_PARSE, "calibration file '" + f + crash);
  EXPECT_DP_ERROR(dictionary_from_file(f), DP_ERR_PARSE, "dictionary file '" + f + crash);
}

TEST(HostileCalibration, YamlAliasesAreRejectedBeforeOpenCv) {
  // Ten levels of ten aliases each: 10^10 values once expanded.
  const std::string f = hostile + "yaml_alias_bomb.yml";
  EXPECT_DP_ERROR(load_camera(f), DP_ERR_PARSE, "line 2: a YAML anchor ('&l0 ");
  EXPECT_DP_ERROR(dictionary_from_file(f), DP_ERR_PARSE, "a YAML anchor");
  EXPECT_DP_ERROR(load_camera(test::write_temp("alias.yml", "%YAML:1.0\nimage_width: *w\n")),
                  DP_ERR_PARSE, "line 2: a YAML alias ('*w");
}

TEST(HostileCalibration, Base64BlocksAreRejectedBeforeOpenCv) {
  EXPECT_DP_ERROR(load_camera(hostile + "yaml_base64_block.yml"), DP_ERR_PARSE,
                  "a base64 block ('$base64$' at offset");
}

TEST(HostileCalibration, ANulByteIsAParseErrorNotAnInternalOne) {
  EXPECT_DP_ERROR(load_camera(hostile + "yaml_nul_byte.yml"), DP_ERR_PARSE,
                  "contains a NUL byte at offset 30");
  EXPECT_DP_ERROR(dictionary_from_file(hostile + "yaml_nul_byte.yml"), DP_ERR_PARSE, "NUL byte");
}

TEST(HostileCalibration, PlainTextThatMerelyLooksLikeAnAliasIsRead) {
  // '*' and '&' inside quotes or comments, or not starting a value, are not YAML nodes.
  const std::string text =
      "%YAML:1.0\n# calibrated by R&D *today*\nimage_width: 640\nimage_height: 480\n"
      "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
      "   data: [ 500., 0., 320., 0., 510., 240., 0., 0., 1. ]\n"
      "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
      "   data: [ 0.1, -0.2, 0., 0., 0.05 ]\nnote: \"a *b* &c\"\n";
  const std::string f = test::write_temp("lookalike.yml", text);
  const Camera isolated = load_camera(f);
  setenv("DEMOPLAN_ISOLATION", "off", 1);
  const Camera in_process = load_camera(f);
  unsetenv("DEMOPLAN_ISOLATION");
  EXPECT_EQ(isolated.K, in_process.K);
  EXPECT_EQ(isolated.dist, in_process.dist);
  EXPECT_EQ(isolated.size, cv::Size(640, 480));
  EXPECT_EQ(isolated.K(1, 1), 510.0);
  EXPECT_EQ(isolated.dist[4], 0.05);
}

TEST(HostileCalibration, ADictionaryFileReadsTheSameIsolatedOrNot) {
  const std::string f =
      test::write_temp("dict3.yml",
                       "%YAML:1.0\nnmarkers: 2\nmarkersize: 3\nmaxCorrectionBits: 1\n"
                       "marker_0: \"101010101\"\nmarker_1: \"110011001\"\n");
  const Dictionary isolated = dictionary_from_file(f);
  setenv("DEMOPLAN_ISOLATION", "off", 1);
  const Dictionary in_process = dictionary_from_file(f);
  unsetenv("DEMOPLAN_ISOLATION");
  ASSERT_EQ(isolated.size(), 2);
  EXPECT_EQ(isolated.dict->markerSize, 3);
  EXPECT_EQ(isolated.dict->maxCorrectionBits, 1);
  EXPECT_EQ(cv::norm(isolated.dict->bytesList, in_process.dict->bytesList, cv::NORM_INF), 0);
}

}  // namespace
}  // namespace dp::vision
