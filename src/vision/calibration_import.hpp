// The cv::FileStorage side of calibration and dictionary files, kept apart because it
// runs in the isolated loader by default (core/isolated_loader.hpp): OpenCV's parsers
// segfault on truncated XML, allocate gigabytes for a YAML alias bomb and hang on some
// base64 blocks. The parsed numbers cross the pipe through the encode/decode pairs.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vision/camera.hpp"

namespace dp::vision {

// The intrinsics of a calibration file's text; `where` prefixes messages. name and
// world_T_camera are left as defaults and nothing is validated. Throws PARSE.
Camera parse_camera_text(const std::string &text, const std::string &where);

// The contents of a custom dictionary file: each marker's markersize^2 bits as '0' and
// '1' characters, row by row, checked. Throws PARSE.
struct DictionaryData {
  std::vector<std::string> codes;
  int marker_size = 0;
  int max_correction = 0;
};
DictionaryData parse_dictionary_text(const std::string &text, const std::string &where);

// Throws PARSE, naming the file, for a NUL byte (OpenCV's parsers stop or fail inside),
// a base64 block ("$base64$") or a YAML anchor or alias, none of which a calibration
// or dictionary file needs; found before OpenCV sees the text.
void screen_filestorage_text(const std::string &text, const std::string &where);

std::string encode_camera(const Camera &camera);
Camera decode_camera(const std::string &bytes, const std::string &where);
std::string encode_dictionary(const DictionaryData &d);
DictionaryData decode_dictionary(const std::string &bytes, const std::string &where);

}  // namespace dp::vision
