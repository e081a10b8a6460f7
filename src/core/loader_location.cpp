// Where the isolated loader's helper executable is (core/isolated_loader.hpp).
#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/isolated_loader.hpp"

namespace dp {

// The build tree's helper folder for programs linked with the internal static library (tests,
// benchmarks); empty in the shipped library (loader_build_tree.cpp, compiled per target).
extern const char *const build_tree_loader_dir;

namespace {

// The file this code was loaded from: libdemoplan.so, or the program it is linked into.
std::filesystem::path this_module() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void *>(&this_module), &info) == 0 || !info.dli_fname) return {};
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::canonical(info.dli_fname, ec);
  return ec ? std::filesystem::path() : p;
}

bool executable(const std::string &path) {
  std::error_code ec;
  return !path.empty() && std::filesystem::is_regular_file(path, ec) &&
         ::access(path.c_str(), X_OK) == 0;
}

}  // namespace

std::string find_loader(const std::string &name) {
  std::vector<std::filesystem::path> dirs;
  if (const char *e = std::getenv("DEMOPLAN_LOADER_DIR"); e && *e) {
    dirs.push_back(e);  // explicit: the only place looked at
  } else {
    const std::filesystem::path module = this_module();
    if (!module.empty()) dirs.push_back(module.parent_path() / "demoplan");
    dirs.push_back(DEMOPLAN_INSTALLED_LOADER_DIR);
    if (*build_tree_loader_dir) dirs.push_back(build_tree_loader_dir);
  }
  std::string list;
  for (const std::filesystem::path &d : dirs) {
    std::string p = (d / name).string();
    if (executable(p)) return p;
    list += (list.empty() ? "" : ", ") + excerpt(p, 256);
  }
  throw Error(DP_ERR_UNSUPPORTED,
              "the isolated file loader " + name + " was not found (looked at " + list +
                  "); install it with the library, point DEMOPLAN_LOADER_DIR at its folder, or "
                  "set DEMOPLAN_ISOLATION=off to read trusted files in-process");
}

}  // namespace dp
