// demoplan-calibration-loader: camera calibration and marker dictionary files through
// cv::FileStorage (vision/calibration_import.hpp), isolated.
#include "core/error.hpp"
#include "core/input_limits.hpp"
#include "loader/loader_main.hpp"
#include "vision/calibration_import.hpp"
#include "vision/files.hpp"

namespace v = dp::vision;

int main(int argc, char **argv) {
  return dp::loader_main(
      argc, argv,
      [](const std::string &kind, const std::string &file, const std::vector<std::string> &args) {
        dp::require(
            (kind == "camera" || kind == "dictionary") && args.size() == 1, DP_ERR_INVALID_ARGUMENT,
            "demoplan-calibration-loader: expected kind 'camera' or 'dictionary' and a name");
        const std::string &where = args[0];  // the caller's name of the file, for messages
        const std::string text =
            v::read_text_file(file, where, dp::input_limit(DP_INPUT_CALIBRATION));
        v::screen_filestorage_text(text, where);
        return kind == "camera" ? v::encode_camera(v::parse_camera_text(text, where))
                                : v::encode_dictionary(v::parse_dictionary_text(text, where));
      });
}
