#include "vision/timestamps.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/error.hpp"
#include "core/input_limits.hpp"
#include "vision/files.hpp"

namespace dp::vision {

std::vector<double> load_timestamps(const std::string &path, const std::string &what) {
  const std::string text = read_text_file(path, "timestamps file", input_limit(DP_INPUT_CSV));
  std::istringstream in(text);
  std::vector<double> out;
  std::string line;
  for (size_t n = 1; std::getline(in, line); ++n) {
    const size_t b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    const std::string where = what + ": timestamps file '" + path + "' line " + std::to_string(n);
    const char *start = line.c_str() + b;
    char *end = nullptr;
    errno = 0;
    const double t = std::strtod(start, &end);
    require(
        end != start && line.find_first_not_of(" \t\r", static_cast<size_t>(end - line.c_str())) ==
                            std::string::npos,
        DP_ERR_PARSE, where + ": '" + line.substr(b, 40) + "' is not one number (seconds)");
    require(std::isfinite(t) && errno != ERANGE, DP_ERR_NOT_FINITE, where + ": time is not finite");
    require(out.empty() || t > out.back(), DP_ERR_BAD_TIMESTAMPS,
            where + ": time " + line.substr(b, 40) + " is not later than the previous one");
    out.push_back(t);
  }
  require(!out.empty(), DP_ERR_TOO_FEW_POSES,
          what + ": timestamps file '" + path + "' holds no time");
  return out;
}

}  // namespace dp::vision
