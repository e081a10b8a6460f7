#include "cli_util.hpp"

#include <cctype>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace cli {

dp_plan_def default_plan_def() {
  dp_plan_def def;
  dp_plan_def_init(&def);
  return def;
}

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

bool &json_mode() {
  static bool on = false;
  return on;
}

bool &progress_enabled() {
  static bool on = false;
  return on;
}

void progress(const std::string &command, const std::string &text) {
  if (!progress_enabled()) return;
  std::fprintf(stderr, "demoplan %s: %s\n", command.c_str(), text.c_str());
  std::fflush(stderr);
}

std::string status_name(dp_status s) {
  const std::string text = dp_status_string(s);
  const size_t colon = text.find(':');
  return colon == std::string::npos ? text : text.substr(0, colon);
}

nlohmann::json error_json(int exit_code, const std::string &kind, dp_status status,
                          const std::string &message) {
  return {
      {"ok", false},
      {"exit_code", exit_code},
      {"error",
       {{"kind", kind}, {"status", status_name(status)}, {"code", status}, {"message", message}}}};
}

std::string rename(std::string m, const Renames &names) {
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (const auto &[from, to] : names) {
    for (size_t at = m.find(from); at != std::string::npos; at = m.find(from, at)) {
      const size_t end = at + from.size();
      const bool whole = (at == 0 || !word(m[at - 1]) || !word(from.front())) &&
                         (end == m.size() || !word(m[end]) || !word(from.back()));
      if (!whole) {
        at = end;
        continue;
      }
      m.replace(at, from.size(), to);
      at += to.size();
    }
  }
  return m;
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
    throw CLI::ValidationError(what, "expected " + std::to_string(n) +
                                         " comma-separated numbers, got " +
                                         std::to_string(v.size()));
  return v;
}

}  // namespace cli
