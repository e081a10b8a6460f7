// The cv::FileStorage parsers of calibration and dictionary files, on OpenCV's core
// module alone: they run in demoplan-calibration-loader, whose start costs less the
// fewer libraries it loads.
#include <opencv2/core/persistence.hpp>

#include "core/error.hpp"
#include "vision/calibration_import.hpp"

namespace dp::vision {

namespace {

// Reads a matrix field; PARSE when missing or not a matrix.
cv::Mat read_matrix(const cv::FileStorage &fs, const char *key, const std::string &where) {
  const cv::FileNode node = fs[key];
  require(!node.empty() && !node.isNone(), DP_ERR_PARSE, where + ": missing field '" + key + "'");
  cv::Mat m;
  node >> m;
  require(
      !m.empty() && m.channels() == 1, DP_ERR_PARSE,
      where + ": field '" + key + "' is not an OpenCV matrix (!!opencv-matrix / opencv-matrix)");
  m.convertTo(m, CV_64F);
  return m;
}

int read_int(const cv::FileStorage &fs, const char *key, const std::string &where) {
  const cv::FileNode node = fs[key];
  require(node.isInt(), DP_ERR_PARSE, where + ": missing or non-integer field '" + key + "'");
  return static_cast<int>(node);
}

}  // namespace

Camera parse_camera_text(const std::string &text, const std::string &where) {
  Camera c;
  try {
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    require(fs.isOpened(), DP_ERR_PARSE, where + " is not valid YAML/XML/JSON");
    const cv::Mat K = read_matrix(fs, "camera_matrix", where);
    require(K.rows == 3 && K.cols == 3, DP_ERR_PARSE,
            where + ": camera_matrix is " + std::to_string(K.rows) + "x" + std::to_string(K.cols) +
                ", expected 3x3");
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) c.K(r, k) = K.at<double>(r, k);
    const cv::Mat d = read_matrix(fs, "distortion_coefficients", where);
    require(d.rows == 1 || d.cols == 1, DP_ERR_PARSE,
            where + ": distortion_coefficients must be a row or a column");
    c.dist.assign(d.begin<double>(), d.end<double>());
    c.size.width = read_int(fs, "image_width", where);
    c.size.height = read_int(fs, "image_height", where);
  } catch (const cv::Exception &e) {
    throw Error(DP_ERR_PARSE, where + " is not valid YAML/XML/JSON: " + e.err);
  }
  return c;
}

// Parsed here rather than with Dictionary::readDictionary, which writes past its buffer
// when a marker string is longer than markersize^2.
DictionaryData parse_dictionary_text(const std::string &text, const std::string &where) {
  DictionaryData d;
  try {
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    require(fs.isOpened(), DP_ERR_PARSE, where + " is not valid YAML/XML/JSON");
    const cv::FileNode n = fs["nmarkers"], m = fs["markersize"];
    require(n.isInt() && m.isInt(), DP_ERR_PARSE, where + " lacks integer nmarkers and markersize");
    const int count = static_cast<int>(n);
    d.marker_size = static_cast<int>(m);
    require(count >= 1 && count <= 100000 && d.marker_size >= 2 && d.marker_size <= 16,
            DP_ERR_PARSE, where + ": nmarkers must be 1..100000 and markersize 2..16");
    if (fs["maxCorrectionBits"].isInt())
      d.max_correction = static_cast<int>(fs["maxCorrectionBits"]);
    const int bits_n = d.marker_size * d.marker_size;
    for (int i = 0; i < count; ++i) {
      const std::string key = "marker_" + std::to_string(i);
      const cv::FileNode node = fs[key];
      require(node.isString(), DP_ERR_PARSE, where + ": missing string " + key);
      const std::string code = static_cast<std::string>(node);
      require(code.size() == static_cast<size_t>(bits_n) &&
                  code.find_first_not_of("01") == std::string::npos,
              DP_ERR_PARSE,
              where + ": " + key + " must be " + std::to_string(bits_n) + " characters 0 or 1");
      d.codes.push_back(code);
    }
  } catch (const cv::Exception &e) {
    throw Error(DP_ERR_PARSE, where + " is not valid YAML/XML/JSON: " + e.err);
  }
  return d;
}

}  // namespace dp::vision
