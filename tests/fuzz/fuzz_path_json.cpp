// Path JSON (dp_path_load_json). Whatever it accepts must write back and load again with
// the same poses bit for bit (the format's documented promise).
#include <cstring>
#include <vector>

#include "fuzz_common.hpp"

namespace {
std::vector<double> poses_of(const dp_path *path) {
  size_t n = 0;
  dp_path_poses(path, nullptr, 0, &n);
  std::vector<double> poses(n * 7);
  if (n) fuzz::require(dp_path_poses(path, poses.data(), n, &n) == DP_OK, "dp_path_poses");
  return poses;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const std::string file = fuzz::write_file("path.json", data, size);
  dp_path *path = nullptr;
  const dp_status s = dp_path_load_json(file.c_str(), &path);
  fuzz::require_expected(s, "dp_path_load_json");
  fuzz::require((s == DP_OK) == (path != nullptr), "handle and status disagree");
  if (!path) return 0;
  const std::string again = fuzz::dir() + "/again.json";
  fuzz::require(dp_path_write_json(path, again.c_str()) == DP_OK,
                "dp_path_write_json of a loaded path");
  dp_path *reread = nullptr;
  const dp_status s2 = dp_path_load_json(again.c_str(), &reread);
  if (s2 != DP_OK) fuzz::fail(std::string("a written path does not load: ") + dp_last_error());
  const std::vector<double> a = poses_of(path), b = poses_of(reread);
  fuzz::require(a.size() == b.size() &&
                    (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0),
                "poses changed through write and load");
  fuzz::require(dp_path_status(path) == dp_path_status(reread),
                "status changed through write and load");
  dp_path_destroy(reread);
  dp_path_destroy(path);
  return 0;
}
