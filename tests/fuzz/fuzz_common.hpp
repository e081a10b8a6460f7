// Shared by the libFuzzer targets: each one writes the input to a file in its own
// temporary folder (most entry points take a path) and calls the public C API.
// A finding is a crash, a sanitizer report, a hang or a broken invariant checked with
// fuzz_require(); any status the header documents for bad input is a pass.
#pragma once

#include <demoplan.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace fuzz {

// The process's scratch folder, made once (libFuzzer runs one input at a time).
const std::string &dir();

// Writes bytes to dir()/name and returns the path; aborts if the disk refuses.
std::string write_file(const std::string &name, const uint8_t *data, size_t size);

// Copies a project file (path relative to the source tree) into dir()/name.
std::string copy_project_file(const std::string &relative, const std::string &name);

// DEMOPLAN_ISOLATION for this process: the isolated helpers (the default users get) or
// the parser in the fuzzer's own process, where libFuzzer sees its coverage.
void set_isolation(bool on);

// Statuses a documented bad-input path may return; anything else (DP_ERR_INTERNAL, an
// unknown code) is a finding.
bool expected_status(dp_status s);

// Aborts with the message so libFuzzer records the input.
[[noreturn]] void fail(const std::string &what);
inline void require(bool ok, const std::string &what) {
  if (!ok) fail(what);
}
// A call's status must be DP_OK or one of expected_status().
void require_expected(dp_status s, const char *call);

}  // namespace fuzz
