#include "cli_util.hpp"

#include <cstdio>
#include <iostream>
#include <sstream>

namespace cli {

void check(dp_status s) {
  if (s != DP_OK) throw CallError(s, dp_last_error());
}

std::vector<Registrar> &registrars() {
  static std::vector<Registrar> r;
  return r;
}

int &exit_code() {
  static int code = 0;
  return code;
}

void print_json(const nlohmann::json &j) { std::cout << j.dump(2) << "\n"; }

std::vector<double> parse_numbers(const std::string &text, size_t n, const std::string &what) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception &) {
      throw CLI::ValidationError(what, "'" + item + "' is not a number");
    }
  }
  if (v.size() != n)
    throw CLI::ValidationError(what, "expected " + std::to_string(n) + " comma-separated numbers, got " +
                                         std::to_string(v.size()));
  return v;
}

}  // namespace cli
