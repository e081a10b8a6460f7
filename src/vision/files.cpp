#include "vision/files.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace dp::vision {

void require_readable_file(const std::string &path, const std::string &what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  require(std::filesystem::exists(status), DP_ERR_IO, "cannot open " + what + " '" + path + "': no such file");
  require(std::filesystem::is_regular_file(status), DP_ERR_IO,
          "cannot open " + what + " '" + path + "': not a regular file");
  require(std::ifstream(path, std::ios::binary).good(), DP_ERR_IO,
          "cannot open " + what + " '" + path + "': permission denied or unreadable");
}

std::string read_text_file(const std::string &path, const std::string &what) {
  require_readable_file(path, what);
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  require(!f.bad(), DP_ERR_IO, "error while reading " + what + " '" + path + "'");
  return s.str();
}

}  // namespace dp::vision
