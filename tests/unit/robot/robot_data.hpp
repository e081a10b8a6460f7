// Where the robot tests find their models: the shared vendor URDFs (DEMOPLAN_SHARED_DIR,
// overridable by the environment variable of the same name) and the project's own
// examples/robots. Missing shared data skips a test, or fails it under CI=true.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/error.hpp"

namespace dp_test {

inline bool under_ci() {
  const char *ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

inline std::string shared_dir() {
  const char *env = std::getenv("DEMOPLAN_SHARED_DIR");
  return env && *env ? env : DEMOPLAN_SHARED_DIR;
}

inline std::string shared_robot(const std::string &relative) {
  return shared_dir() + "/robots/" + relative;
}

inline std::string vendor_ur5e() { return shared_robot("ur5e/ur_description/urdf/ur5e.urdf"); }
inline std::string vendor_nextage() {
  return shared_robot("nextage/nextage_description/urdf/NextageOpen.urdf");
}
inline std::string project_robot(const std::string &name) {
  return std::string(DEMOPLAN_SOURCE_DIR) + "/examples/robots/" + name;
}

// Expects f() to throw dp::Error with this status and a message containing fragment.
template <class F>
void expect_error(F &&f, dp_status status, const std::string &fragment) {
  try {
    f();
    ADD_FAILURE() << "no error; expected status " << status << " with '" << fragment << "'";
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), status) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace dp_test

// Skips the test when `path` is missing (fails under CI=true).
#define REQUIRE_FILE(path)                                                                      \
  do {                                                                                          \
    const std::string p_ = (path);                                                              \
    if (!std::filesystem::exists(p_)) {                                                         \
      if (dp_test::under_ci()) FAIL() << p_ << " is missing (CI=true: shared data must exist)"; \
      GTEST_SKIP() << p_ << " is missing; set DEMOPLAN_SHARED_DIR to the shared data";          \
    }                                                                                           \
  } while (0)
