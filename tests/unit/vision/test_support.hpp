// Helpers for the vision tests: shared data lookup (skip, or fail under CI=true),
// temporary files, and status assertions.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace dp::vision::test {

inline bool under_ci() {
  const char *ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

// Path of a file below DEMOPLAN_SHARED_DIR, or "" if it is missing.
inline std::string shared_file(const std::string &relative) {
  const std::filesystem::path p = std::filesystem::path(DEMOPLAN_SHARED_DIR) / relative;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

// Declares `var` = path of a shared file; skips the test without it (fails under CI).
#define DP_SHARED_FILE(var, relative)                                                              \
  const std::string var = ::dp::vision::test::shared_file(relative);                               \
  if (var.empty()) {                                                                               \
    const std::string why =                                                                        \
        std::string("shared test data ") + DEMOPLAN_SHARED_DIR + "/" + (relative) + " is missing"; \
    if (::dp::vision::test::under_ci()) FAIL() << why << " (CI=true: shared data is required)";    \
    GTEST_SKIP() << why << "; set -DDEMOPLAN_SHARED_DIR=... to run this test";                     \
  }

// A file in a per-process temporary directory, removed with the directory at exit.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::temp_directory_path() / ("demoplan_vision_" + std::to_string(getpid()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

inline std::string temp_path(const std::string &name) {
  static const TempDir dir;
  return (dir.path / name).string();
}

inline std::string write_temp(const std::string &name, const std::string &content) {
  const std::string p = temp_path(name);
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

// Runs `expr`, expects a dp::Error with `expected_status` whose message contains `text`.
#define EXPECT_DP_ERROR(expr, expected_status, text)                  \
  do {                                                                \
    try {                                                             \
      expr;                                                           \
      ADD_FAILURE() << #expr << " did not throw";                     \
    } catch (const ::dp::Error &e) {                                  \
      EXPECT_EQ(e.status(), expected_status) << e.what();             \
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos)  \
          << "message '" << e.what() << "' lacks '" << (text) << "'"; \
    }                                                                 \
  } while (0)

}  // namespace dp::vision::test
