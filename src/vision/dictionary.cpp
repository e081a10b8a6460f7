#include "vision/dictionary.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/error.hpp"
#include "core/input_limits.hpp"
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
      "DICT_4X4_50",         "DICT_4X4_100",       "DICT_4X4_250",       "DICT_4X4_1000",
      "DICT_5X5_50",         "DICT_5X5_100",       "DICT_5X5_250",       "DICT_5X5_1000",
      "DICT_6X6_50",         "DICT_6X6_100",       "DICT_6X6_250",       "DICT_6X6_1000",
      "DICT_7X7_50",         "DICT_7X7_100",       "DICT_7X7_250",       "DICT_7X7_1000",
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
    throw Error(DP_ERR_UNKNOWN_NAME, "unknown marker dictionary '" + name + "'; expected one of " +
                                         list + " (or {\"file\": ...} for a custom one)");
  }
  Dictionary d;
  d.name = dictionary_names()[static_cast<size_t>(index)];
  d.dict = cv::aruco::getPredefinedDictionary(index);
  d.apriltag = d.name.rfind("DICT_APRILTAG", 0) == 0;
  return d;
}

Dictionary dictionary_from_file(const std::string &path) {
  const std::string text =
      read_text_file(path, "dictionary file", input_limit(DP_INPUT_CALIBRATION));
  const std::string where = "dictionary file '" + path + "'";
  screen_filestorage_text(text, where);
  const DictionaryData data =
      isolation_enabled()
          ? decode_dictionary(run_isolated(calibration_loader, "dictionary", path, {where}, where),
                              where)
          : parse_dictionary_text(text, where);
  cv::Mat bits(data.marker_size, data.marker_size, CV_8UC1), bytes;
  for (const std::string &code : data.codes) {
    for (size_t j = 0; j < code.size(); ++j) bits.data[j] = code[j] == '1' ? 1 : 0;
    bytes.push_back(cv::aruco::Dictionary::getByteListFromBits(bits));
  }
  Dictionary d;
  d.name = path;
  d.dict = cv::makePtr<cv::aruco::Dictionary>(bytes, data.marker_size, data.max_correction);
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
