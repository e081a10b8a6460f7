#include "vision/file_name_times.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/error.hpp"

namespace dp::vision {

namespace {

// The last run of digits in `stem`, with a fraction when a '.' and digits follow it.
bool last_number(const std::string &stem, double &value) {
  size_t end = stem.size();
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(stem[end - 1]))) --end;
  if (end == 0) return false;
  size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  // "1702890000.125": the digits found are the fraction; take the integer part too.
  if (begin >= 2 && stem[begin - 1] == '.' &&
      std::isdigit(static_cast<unsigned char>(stem[begin - 2]))) {
    begin -= 1;
    while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  }
  const std::string digits = stem.substr(begin, end - begin);
  value = std::strtod(digits.c_str(), nullptr);
  return std::isfinite(value);
}

}  // namespace

double time_unit_seconds(const std::string &unit, const std::string &field) {
  if (unit == "s") return 1.0;
  if (unit == "ms") return 1e-3;
  if (unit == "us") return 1e-6;
  if (unit == "ns") return 1e-9;
  throw Error(DP_ERR_UNKNOWN_NAME,
              field + ": unknown time unit '" + unit + "'; expected s, ms, us or ns");
}

std::vector<double> times_from_file_names(const std::vector<std::string> &files, double unit_s,
                                          const std::string &what) {
  std::vector<double> times;
  times.reserve(files.size());
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string stem = std::filesystem::path(files[i]).stem().string();
    double v = 0;
    require(last_number(stem, v), DP_ERR_PARSE,
            what + ": image file name '" + std::filesystem::path(files[i]).filename().string() +
                "' holds no number to take as its time (timestamps from file names)");
    times.push_back(v * unit_s);
    require(i == 0 || times[i] > times[i - 1], DP_ERR_BAD_TIMESTAMPS,
            what + ": the times in the file names do not increase in name order: '" +
                std::filesystem::path(files[i - (i ? 1 : 0)]).filename().string() + "' then '" +
                std::filesystem::path(files[i]).filename().string() +
                "' (pad the numbers with zeros so that name order is time order)");
  }
  return times;
}

}  // namespace dp::vision
