#include "robot/resource_path.hpp"

#include <filesystem>

#include "core/error.hpp"

namespace dp {
namespace {

namespace fs = std::filesystem;

bool is_file(const fs::path &p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// Tries `candidate`, recording it; returns true when it exists.
bool try_path(const fs::path &candidate, std::vector<std::string> *tried, std::string &found) {
  if (tried) tried->push_back(candidate.lexically_normal().string());
  if (!is_file(candidate)) return false;
  found = candidate.lexically_normal().string();
  return true;
}

std::string resolve_package(const std::string &pkg, const std::string &rest,
                            const std::string &base_dir, const std::vector<std::string> &dirs,
                            std::vector<std::string> *tried) {
  std::vector<fs::path> folders(dirs.begin(), dirs.end());
  if (!base_dir.empty()) {
    std::error_code ec;
    fs::path p = fs::absolute(base_dir, ec).lexically_normal();
    for (;;) {
      folders.push_back(p);
      if (!p.has_parent_path() || p.parent_path() == p) break;
      p = p.parent_path();
    }
  }
  std::string found;
  for (const fs::path &dir : folders) {
    if (try_path(dir / pkg / rest, tried, found)) return found;
    // The folder may be the package itself (its name is the package's).
    fs::path named = dir;
    if (named.filename().empty()) named = named.parent_path();
    if (named.filename() == pkg && try_path(dir / rest, tried, found)) return found;
  }
  return "";
}

}  // namespace

std::string resolve_resource(const std::string &uri, const std::string &base_dir,
                             const std::vector<std::string> &package_dirs,
                             std::vector<std::string> *tried) {
  static const std::string package = "package://", file = "file://";
  std::string found;
  if (uri.rfind(package, 0) == 0) {
    const std::string tail = uri.substr(package.size());
    const size_t slash = tail.find('/');
    require(slash != std::string::npos && slash > 0 && slash + 1 < tail.size(), DP_ERR_PARSE,
            "'" + uri + "' is not package://<package>/<path>");
    return resolve_package(tail.substr(0, slash), tail.substr(slash + 1), base_dir, package_dirs,
                           tried);
  }
  std::string path = uri;
  if (uri.rfind(file, 0) == 0) {
    path = uri.substr(file.size());
  } else {
    const size_t colon = uri.find("://");
    require(colon == std::string::npos, DP_ERR_UNSUPPORTED,
            "'" + uri + "': only package://, file:// and plain paths are supported");
  }
  require(!path.empty(), DP_ERR_PARSE, "empty file name '" + uri + "'");
  const fs::path p(path);
  const fs::path candidate = p.is_absolute() || base_dir.empty() ? p : fs::path(base_dir) / p;
  return try_path(candidate, tried, found) ? found : "";
}

}  // namespace dp
