#include "io/joint_limits_yaml.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/error.hpp"
#include "core/log.hpp"

namespace dp::io {
namespace {

// One node of the parsed tree: a scalar or a block map (keys in file order).
struct Node {
  int line = 0;
  bool is_map = false;
  std::string scalar;
  std::vector<std::pair<std::string, std::unique_ptr<Node>>> entries;
};

[[noreturn]] void parse_error(const std::string &source, int line, const std::string &what) {
  throw Error(DP_ERR_PARSE, source + ":" + std::to_string(line) + ": " + what);
}

const char *const subset_hint =
    " (this reader takes MoveIt's joint_limits.yaml: nested 'key: value' maps of numbers and "
    "booleans)";

// A scalar as written: plain, or in single or double quotes (no escapes). `rest` is the
// text after the colon; returns the scalar and checks nothing but a comment follows.
std::string read_scalar(const std::string &rest, const std::string &source, int line,
                        const std::string &key) {
  size_t i = rest.find_first_not_of(' ');
  if (i == std::string::npos) return "";
  const char c = rest[i];
  if (c == '"' || c == '\'') {
    const size_t end = rest.find(c, i + 1);
    if (end == std::string::npos)
      parse_error(source, line, "'" + key + "': unterminated quoted value");
    std::string value = rest.substr(i + 1, end - i - 1);
    const size_t after = rest.find_first_not_of(' ', end + 1);
    if (after != std::string::npos && rest[after] != '#')
      parse_error(source, line, "'" + key + "': text after the quoted value");
    return value;
  }
  if (c == '[' || c == '{' || c == '&' || c == '*' || c == '|' || c == '>' || c == '!' ||
      c == '@' || c == '`')
    parse_error(
        source, line,
        "'" + key + "': '" + std::string(1, c) + "' values are not supported" + subset_hint);
  // Plain scalar: up to a comment (" #") or the end, trailing blanks dropped.
  std::string value = rest.substr(i);
  const size_t hash = value.find(" #");
  if (hash != std::string::npos) value.erase(hash);
  while (!value.empty() && value.back() == ' ') value.pop_back();
  if (value.find(": ") != std::string::npos || (!value.empty() && value.back() == ':'))
    parse_error(source, line,
                "'" + key + "': a map on the same line is not supported" + subset_hint);
  return value;
}

std::unique_ptr<Node> parse_tree(const std::string &text, const std::string &source) {
  auto root = std::make_unique<Node>();
  root->is_map = true;
  root->line = 1;
  // Open maps with the indentation of their keys (-1: not known yet, set by the
  // first key under a "key:" line).
  struct Open {
    Node *map;
    int indent;
  };
  std::vector<Open> stack{{root.get(), -1}};
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  bool content_seen = false;
  Node *pending = nullptr;  // a "key:" map waiting for its first entry
  std::string pending_key;
  int pending_line = 0;
  while (std::getline(in, raw)) {
    ++line;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    size_t indent = 0;
    while (indent < raw.size() && raw[indent] == ' ') ++indent;
    if (indent < raw.size() && raw[indent] == '\t')
      parse_error(source, line, "a tab in the indentation (YAML indents with spaces)");
    if (indent == raw.size() || raw[indent] == '#') continue;  // blank or comment line
    const std::string body = raw.substr(indent);
    if (body == "---" || body.rfind("--- ", 0) == 0) {
      if (content_seen)
        parse_error(source, line, "a second YAML document ('---') is not supported");
      continue;
    }
    if (body == "...") break;
    if (body[0] == '-')
      parse_error(source, line, "lists ('- item') are not supported" + std::string(subset_hint));
    content_seen = true;
    // The key: up to the first ':' followed by a blank or the end.
    std::string key;
    size_t colon = std::string::npos;
    if (body[0] == '"' || body[0] == '\'') {
      const size_t end = body.find(body[0], 1);
      if (end == std::string::npos) parse_error(source, line, "unterminated quoted key");
      key = body.substr(1, end - 1);
      if (end + 1 < body.size() && body[end + 1] == ':') colon = end + 1;
    } else {
      for (size_t i = 0; i < body.size(); ++i)
        if (body[i] == ':' && (i + 1 == body.size() || body[i + 1] == ' ')) {
          colon = i;
          break;
        }
      if (colon != std::string::npos) key = body.substr(0, colon);
      while (!key.empty() && key.back() == ' ') key.pop_back();
    }
    if (colon == std::string::npos || key.empty())
      parse_error(source, line,
                  "expected 'key: value' or 'key:', got '" + body + "'" + subset_hint);
    const std::string rest = body.substr(colon + 1);
    if (!rest.empty() && rest[0] != ' ')
      parse_error(source, line, "expected a blank after ':' of '" + key + "'");

    const int ind = static_cast<int>(indent);
    if (pending) {
      if (ind <= stack.back().indent)
        parse_error(source, pending_line, "'" + pending_key + "' has no value");
      stack.push_back({pending, ind});
      pending = nullptr;
    } else {
      while (stack.size() > 1 && ind < stack.back().indent) stack.pop_back();
      if (stack.back().indent < 0) stack.back().indent = ind;
      if (ind != stack.back().indent)
        parse_error(source, line, "the indentation of '" + key + "' matches no enclosing map");
    }
    Node &map = *stack.back().map;
    for (const auto &e : map.entries)
      if (e.first == key)
        parse_error(
            source, line,
            "duplicate key '" + key + "' (first on line " + std::to_string(e.second->line) + ")");
    auto child = std::make_unique<Node>();
    child->line = line;
    const std::string value = read_scalar(rest, source, line, key);
    if (value.empty()) {
      child->is_map = true;
      pending = child.get();
      pending_key = key;
      pending_line = line;
    } else {
      child->scalar = value;
    }
    map.entries.emplace_back(key, std::move(child));
  }
  if (pending) parse_error(source, pending_line, "'" + pending_key + "' has no value");
  return root;
}

struct Reader {
  const std::string &source;

  std::string where(const Node &n, const std::string &key) const {
    return source + ":" + std::to_string(n.line) + ": '" + key + "'";
  }

  bool boolean(const Node &n, const std::string &key) const {
    if (n.is_map) parse_error(source, n.line, "'" + key + "' must be true or false, not a map");
    const std::string &s = n.scalar;
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
    parse_error(source, n.line, "'" + key + "' must be true or false, got '" + s + "'");
  }

  double number(const Node &n, const std::string &key) const {
    if (n.is_map) parse_error(source, n.line, "'" + key + "' must be a number, not a map");
    const std::string &s = n.scalar;
    static const char *const non_finite[] = {".inf",  ".Inf",  ".INF",  "+.inf", "-.inf", "-.Inf",
                                             "+.Inf", "-.INF", "+.INF", ".nan",  ".NaN",  ".NAN"};
    for (const char *x : non_finite)
      require(s != x, DP_ERR_NOT_FINITE,
              where(n, key) + " is " + s + ": a finite number is needed");
    errno = 0;
    char *end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0' || s.find_first_of("xXnNiI") != std::string::npos)
      parse_error(source, n.line, "'" + key + "' must be a number, got '" + s + "'");
    require(std::isfinite(v) && errno != ERANGE, DP_ERR_NOT_FINITE,
            where(n, key) + " is not a finite number");
    return v;
  }

  const Node &map(const Node &n, const std::string &key) const {
    if (!n.is_map)
      parse_error(source, n.line, "'" + key + "' must be a map of keys, got '" + n.scalar + "'");
    return n;
  }

  double scaling(const Node &n, const std::string &key) const {
    const double v = number(n, key);
    require(v > 0 && v <= 1, DP_ERR_OUT_OF_RANGE,
            where(n, key) + " is " + n.scalar + ": it must be in (0, 1]");
    return v;
  }

  JointLimitsEntry joint(const std::string &name, const Node &n) const {
    map(n, name);
    JointLimitsEntry e;
    e.joint = name;
    e.line = n.line;
    const Node *has_v = nullptr, *max_v = nullptr, *has_a = nullptr, *max_a = nullptr;
    bool position_limits = false;
    int position_line = 0;
    for (const auto &[key, child] : n.entries) {
      const std::string k = "joint_limits." + name + "." + key;
      if (key == "has_velocity_limits")
        has_v = child.get(), boolean(*child, k);
      else if (key == "max_velocity")
        max_v = child.get(), number(*child, k);
      else if (key == "has_acceleration_limits")
        has_a = child.get(), boolean(*child, k);
      else if (key == "max_acceleration")
        max_a = child.get(), number(*child, k);
      else if (key == "has_position_limits") {
        position_limits = boolean(*child, k);
        position_line = child->line;
      } else if (key == "min_position" || key == "max_position" || key == "max_jerk" ||
                 key == "max_effort" || key == "max_deceleration")
        number(*child, k);
      else if (key == "has_jerk_limits" || key == "has_effort_limits" ||
               key == "has_deceleration_limits" || key == "angle_wraparound")
        boolean(*child, k);
      else
        parse_error(
            source, child->line,
            "unknown key '" + key + "' of joint '" + name +
                "' (known: has_velocity_limits, max_velocity, has_acceleration_limits, "
                "max_acceleration, "
                "has_position_limits, min_position, max_position, has_jerk_limits, max_jerk, "
                "has_effort_limits, max_effort)");
    }
    if (position_limits)
      log(DP_LOG_WARNING, source + ":" + std::to_string(position_line) +
                              ": the position limits of joint '" + name +
                              "' are not applied: demoplan uses the URDF's");
    const auto limit = [&](const Node *has, const Node *max, const char *has_key,
                           const char *max_key, bool &flag, double &value, int &line) {
      const std::string prefix = "joint_limits." + name + ".";
      if (has && boolean(*has, prefix + has_key)) {
        if (!max)
          parse_error(
              source, has->line,
              "joint '" + name + "': " + has_key + " is true but " + max_key + " is missing");
        value = number(*max, prefix + max_key);
        require(value > 0, DP_ERR_OUT_OF_RANGE,
                where(*max, prefix + max_key) + " is " + max->scalar + ": it must be > 0");
        flag = true;
        line = max->line;
      } else if (max && !has) {
        log(DP_LOG_WARNING, where(*max, prefix + max_key) + " is ignored: " + has_key +
                                " is not given (MoveIt's rule: only 'true' applies it)");
      }
    };
    limit(has_v, max_v, "has_velocity_limits", "max_velocity", e.has_velocity, e.max_velocity,
          e.velocity_line);
    limit(has_a, max_a, "has_acceleration_limits", "max_acceleration", e.has_acceleration,
          e.max_acceleration, e.acceleration_line);
    return e;
  }
};

}  // namespace

JointLimitsFile parse_joint_limits_yaml(const std::string &text, const std::string &source) {
  const std::unique_ptr<Node> root = parse_tree(text, source);
  Reader r{source};
  JointLimitsFile f;
  f.source = source;
  bool has_joint_limits = false;
  for (const auto &[key, child] : root->entries) {
    if (key == "joint_limits") {
      has_joint_limits = true;
      for (const auto &[joint, node] : r.map(*child, key).entries)
        f.joints.push_back(r.joint(joint, *node));
    } else if (key == "default_velocity_scaling_factor") {
      f.default_velocity_scaling = r.scaling(*child, key);
    } else if (key == "default_acceleration_scaling_factor") {
      f.default_acceleration_scaling = r.scaling(*child, key);
    } else if (key == "cartesian_limits") {
      r.map(*child, key);  // pilz's Cartesian limits: not used by demoplan
    } else {
      parse_error(source, child->line,
                  "unknown key '" + key +
                      "' (known: joint_limits, default_velocity_scaling_factor, "
                      "default_acceleration_scaling_factor)");
    }
  }
  require(has_joint_limits || !root->entries.empty(), DP_ERR_PARSE,
          source + ": empty: expected 'joint_limits:' with one map per joint");
  return f;
}

JointLimitsFile read_joint_limits_yaml(const std::string &file) {
  std::error_code ec;
  require(!std::filesystem::is_directory(file, ec), DP_ERR_IO,
          file + ": is a folder, not a joint_limits.yaml file");
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  require(static_cast<bool>(in), DP_ERR_IO,
          file + ": cannot be read" +
              (errno ? std::string(": ") + std::strerror(errno) : std::string()));
  std::ostringstream text;
  text << in.rdbuf();
  require(!in.bad(), DP_ERR_IO, file + ": read error");
  return parse_joint_limits_yaml(text.str(), file);
}

}  // namespace dp::io
