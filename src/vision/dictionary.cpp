#include "vision/dictionary.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <opencv2/core/persistence.hpp>

#include "core/error.hpp"
#include "core/isolated_loader.hpp"
#include "vision/calibration_import.hpp"
#include "vision/files.hpp"

namespace dp::vision {

namespace {

std::string upper(std::string s) {
  for (char &c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// Index in dictionary_names() of a canonical upper-case key, or -1.
int find_predefined(const std::string &key) {
  const auto &names = dictionary_names();
  for (size_t i = 0; i < names.size(); ++i)
    if (upper(names[i]) == key) return static_cast<int>(i);
  return -1;
}

}  // namespace

const std::vector<std::string> &dictionary_names() {
  // Order = cv::aruco::PREDEFINED_DICTIONARY_NAME (OpenCV 4.6).
  static const std::vector<std::string> names = {
      "DICT_4X4_50",       "DICT_4X4_100",        "DICT_4X4_250",        "DICT_4X4_1000",
      "DICT_5X5_50",       "DICT_5X5_100",        "DICT_5X5_250",        "DICT_5X5_1000",
      "DICT_6X6_50",       "DICT_6X6_100",        "DICT_6X6_250",        "DICT_6X6_1000",
      "DICT_7X7_50",       "DICT_7X7_100",        "DICT_7X7_250",        "DICT_7X7_1000",
      "DICT_ARUCO_ORIGINAL", "DICT_APRILTAG_16h5", "DICT_APRILTAG_25h9", "DICT_APRILTAG_36h10",
      "DICT_APRILTAG_36h11"};
  return names;
}

Dictionary dictionary_by_name(const std::string &name) {
  std::string key = upper(name);
  if (key.rfind("DICT_", 0) != 0) key = "DICT_" + key;
  // apriltag's own spelling: tag36h11 -> DICT_APRILTAG_36H11
  if (key.rfind("DICT_TAG", 0) == 0) key = "DICT_APRILTAG_" + key.substr(8);
  const int index = find_predefined(key);
  if (index < 0) {
    std::string list;
    for (const auto &n : dictionary_names()) list += (list.empty() ? "" : ", ") + n;
    throw Error(DP_ERR_UNKNOWN_NAME, "unknown marker dictionary '" + name +
                                         "'; expected one of " + list +
                                         " (or {\"file\": ...} for a custom one)");
  }
  Dictionary d;
  d.name = dictionary_names()[static_cast<size_t>(index)];
  d.dict = cv::aruco::getPredefinedDictionary(index);
  d.apriltag = d.name.rfind("DICT_APRILTAG", 0) == 0;
  return d;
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
    require(count >= 1 && count <= 100000 && d.marker_size >= 2 && d.marker_size <= 16, DP_ERR_PARSE,
            where + ": nmarkers must be 1..100000 and markersize 2..16");
    if (fs["maxCorrectionBits"].isInt()) d.max_correction = static_cast<int>(fs["maxCorrectionBits"]);
    const int bits_n = d.marker_size * d.marker_size;
    cv::Mat bits(d.marker_size, d.marker_size, CV_8UC1);
    for (int i = 0; i < count; ++i) {
      const std::string key = "marker_" + std::to_string(i);
      const cv::FileNode node = fs[key];
      require(node.isString(), DP_ERR_PARSE, where + ": missing string " + key);
      const std::string code = static_cast<std::string>(node);
      require(code.size() == static_cast<size_t>(bits_n) &&
                  code.find_first_not_of("01") == std::string::npos,
              DP_ERR_PARSE,
              where + ": " + key + " must be " + std::to_string(bits_n) + " characters 0 or 1");
      for (int j = 0; j < bits_n; ++j) bits.data[j] = code[j] == '1' ? 1 : 0;
      d.bytes.push_back(cv::aruco::Dictionary::getByteListFromBits(bits));
    }
  } catch (const cv::Exception &e) {
    throw Error(DP_ERR_PARSE, where + " is not valid YAML/XML/JSON: " + e.err);
  }
  return d;
}

Dictionary dictionary_from_file(const std::string &path) {
  const std::string text = read_text_file(path, "dictionary file", DP_MAX_CALIBRATION_BYTES);
  const std::string where = "dictionary file '" + path + "'";
  screen_filestorage_text(text, where);
  const DictionaryData data = isolation_enabled()
                                  ? decode_dictionary(run_isolated(calibration_loader, "dictionary", path, {where}, where), where)
                                  : parse_dictionary_text(text, where);
  Dictionary d;
  d.name = path;
  d.dict = cv::makePtr<cv::aruco::Dictionary>(data.bytes, data.marker_size, data.max_correction);
  return d;
}

Dictionary dictionary_by_name_or_file(const std::string &name) {
  try {
    return dictionary_by_name(name);
  } catch (const Error &) {
    std::error_code ec;
    if (!std::filesystem::exists(name, ec)) throw;
    return dictionary_from_file(name);
  }
}

}  // namespace dp::vision
