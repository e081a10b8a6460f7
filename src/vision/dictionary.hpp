// Marker dictionaries: OpenCV's predefined ArUco and AprilTag families by name, or a
// custom dictionary file (nmarkers, markersize, marker_i as cv::FileStorage writes it).
#pragma once

#include <opencv2/aruco/dictionary.hpp>
#include <string>
#include <vector>

namespace dp::vision {

struct Dictionary {
  std::string name;                     // canonical: "DICT_6X6_250", or the file path
  cv::Ptr<cv::aruco::Dictionary> dict;  // never null
  bool apriltag = false;                // an AprilTag family (DICT_APRILTAG_*)
  int size() const { return dict->bytesList.rows; }
};

// Looks a predefined dictionary up by name: "DICT_6X6_250", "6x6_250", "APRILTAG_36h11",
// "tag36h11" (case-insensitive). Throws UNKNOWN_NAME listing the valid names.
Dictionary dictionary_by_name(const std::string &name);

// Reads a custom dictionary file. Throws IO (missing) or PARSE (malformed).
Dictionary dictionary_from_file(const std::string &path);

// A predefined name, else an existing custom dictionary file; a name that is neither
// stays UNKNOWN_NAME. (The C API's and the CLI's rule for a "dictionary" string.)
Dictionary dictionary_by_name_or_file(const std::string &name);

// The canonical names of all predefined dictionaries, in OpenCV's enum order.
const std::vector<std::string> &dictionary_names();

}  // namespace dp::vision
