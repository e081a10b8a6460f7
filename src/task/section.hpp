// Checked reading of one object of a task file: each read names the key it knows, and
// finish() rejects every key nobody asked for, naming it (a typo in a task file must not
// be silently ignored). Keys starting with '_' and "description" / "comment" are notes.
// All reads throw dp::Error naming the field's path ("planning.segment_time").
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/pose.hpp"

namespace dp::task {

class Section {
 public:
  // `obj` must be an object (else PARSE naming `where`); `dir` resolves relative paths.
  Section(const nlohmann::json &obj, std::string where, std::string dir);

  // The member, or nullptr when absent; marks the key as known.
  const nlohmann::json *find(const char *key);
  // The path of the member `key` ("planning.seed").
  std::string at(const char *key) const;

  // Each leaves `value` unchanged when the key is absent and returns whether it was there.
  bool number(const char *key, double &value);
  bool positive(const char *key, double &value);      // > 0
  bool non_negative(const char *key, double &value);  // >= 0
  bool count(const char *key, uint32_t &value);       // an integer >= 0
  bool count64(const char *key, uint64_t &value);
  bool integer(const char *key, int32_t &value);
  bool flag(const char *key, int32_t &value);  // true / false as 1 / 0
  bool text(const char *key, std::string &value);
  // A file that must exist, resolved against the task file's folder.
  bool file(const char *key, std::string &value);
  bool pose(const char *key, double pose7[7]);  // {"xyz", "rpy" | "rpy_deg" | "quat_wxyz"}
  bool numbers(const char *key, std::vector<double> &value);  // an array of >= 1 numbers

  // Throws PARSE for the first member no read asked for, listing the known keys.
  void finish() const;

 private:
  const nlohmann::json &obj_;
  std::string where_, dir_;
  std::vector<std::string> known_;
};

// `path` resolved against `dir` unless absolute.
std::string resolve(const std::string &dir, const std::string &path);

}  // namespace dp::task
