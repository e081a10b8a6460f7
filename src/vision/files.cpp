#include "vision/files.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace dp::vision {

void require_readable_file(const std::string &path, const std::string &what,
                           std::uint64_t max_bytes) {
  require_input_file(path, what, max_bytes);
}

std::string read_text_file(const std::string &path, const std::string &what,
                           std::uint64_t max_bytes) {
  return read_input_file(path, what, max_bytes);
}

}  // namespace dp::vision
