#include "task/section.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/json_fields.hpp"

namespace dp::task {

namespace fs = std::filesystem;
using json_fields::describe;
using nlohmann::json;

std::string resolve(const std::string &dir, const std::string &path) {
  const fs::path p(path);
  return p.is_absolute() || dir.empty() ? path : (fs::path(dir) / p).lexically_normal().string();
}

Section::Section(const json &obj, std::string where, std::string dir)
    : obj_(obj), where_(std::move(where)), dir_(std::move(dir)) {
  require(obj.is_object(), DP_ERR_PARSE,
          (where_.empty() ? std::string("the document") : where_) + ": expected an object, got " +
              describe(obj));
}

std::string Section::at(const char *key) const { return json_fields::field(where_, key); }

const json *Section::find(const char *key) {
  known_.emplace_back(key);
  const auto it = obj_.find(key);
  return it == obj_.end() ? nullptr : &*it;
}

bool Section::number(const char *key, double &value) {
  const json *j = find(key);
  if (j) value = json_fields::as_number(*j, at(key));
  return j != nullptr;
}

bool Section::positive(const char *key, double &value) {
  const bool has = number(key, value);
  require(!has || value > 0, DP_ERR_OUT_OF_RANGE, at(key) + ": must be > 0");
  return has;
}

bool Section::non_negative(const char *key, double &value) {
  const bool has = number(key, value);
  require(!has || value >= 0, DP_ERR_OUT_OF_RANGE, at(key) + ": must be >= 0");
  return has;
}

bool Section::count64(const char *key, uint64_t &value) {
  const json *j = find(key);
  if (!j) return false;
  require(j->is_number_integer(), DP_ERR_PARSE,
          at(key) + ": expected a whole number, got " + describe(*j));
  require(j->is_number_unsigned(), DP_ERR_OUT_OF_RANGE, at(key) + ": must be >= 0");
  value = j->get<uint64_t>();
  return true;
}

bool Section::count(const char *key, uint32_t &value) {
  uint64_t v = value;
  const bool has = count64(key, v);
  require(v <= UINT32_MAX, DP_ERR_OUT_OF_RANGE, at(key) + ": must be at most 4294967295");
  value = static_cast<uint32_t>(v);
  return has;
}

bool Section::integer(const char *key, int32_t &value) {
  const json *j = find(key);
  if (!j) return false;
  require(j->is_number_integer(), DP_ERR_PARSE,
          at(key) + ": expected a whole number, got " + describe(*j));
  const int64_t v = j->get<int64_t>();
  require(v >= INT32_MIN && v <= INT32_MAX, DP_ERR_OUT_OF_RANGE,
          at(key) + ": out of the range of a 32-bit integer");
  value = static_cast<int32_t>(v);
  return true;
}

bool Section::flag(const char *key, int32_t &value) {
  const json *j = find(key);
  if (!j) return false;
  require(j->is_boolean(), DP_ERR_PARSE, at(key) + ": expected true or false, got " + describe(*j));
  value = j->get<bool>() ? 1 : 0;
  return true;
}

bool Section::text(const char *key, std::string &value) {
  const json *j = find(key);
  if (j) value = json_fields::as_string(*j, at(key));
  require(!j || !value.empty(), DP_ERR_PARSE, at(key) + ": empty string");
  return j != nullptr;
}

bool Section::file(const char *key, std::string &value) {
  if (!text(key, value)) return false;
  value = resolve(dir_, value);
  std::error_code ec;
  require(fs::exists(value, ec), DP_ERR_IO,
          at(key) + ": '" + excerpt(value, 240) + "' does not exist");
  return true;
}

bool Section::pose(const char *key, double pose7[7]) {
  const json *j = find(key);
  if (j) pose_to7(json_fields::as_pose(*j, at(key), 1.0), pose7);
  return j != nullptr;
}

bool Section::numbers(const char *key, std::vector<double> &value) {
  const json *j = find(key);
  if (!j) return false;
  require(j->is_array() && !j->empty(), DP_ERR_PARSE,
          at(key) + ": expected an array of numbers, got " + describe(*j));
  value.clear();
  for (size_t i = 0; i < j->size(); ++i)
    value.push_back(json_fields::as_number((*j)[i], json_fields::index(at(key), i)));
  return true;
}

void Section::finish() const {
  for (const auto &kv : obj_.items()) {
    const std::string &k = kv.key();
    if ((!k.empty() && k[0] == '_') || k == "description" || k == "comment") continue;
    if (std::find(known_.begin(), known_.end(), k) != known_.end()) continue;
    std::string list;
    for (const std::string &n : known_) list += (list.empty() ? "" : ", ") + n;
    throw Error(DP_ERR_PARSE, json_fields::field(where_, excerpt(k, 60)) +
                                  ": unknown key (expected one of: " + list + ")");
  }
}

}  // namespace dp::task
