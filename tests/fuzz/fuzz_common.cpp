#include "fuzz_common.hpp"

#include <unistd.h>

#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#ifndef DEMOPLAN_SOURCE_DIR
#error "DEMOPLAN_SOURCE_DIR must name the source tree"
#endif

namespace fuzz {

const std::string &dir() {
  static const std::string d = [] {
    const char *tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/demoplan-fuzz-XXXXXX";
    if (!mkdtemp(templ.data())) fail("cannot make a scratch folder under " + templ);
    return templ;
  }();
  return d;
}

std::string write_file(const std::string &name, const uint8_t *data, size_t size) {
  const std::string path = dir() + "/" + name;
  FILE *f = std::fopen(path.c_str(), "wb");
  if (!f) fail("cannot write " + path);
  if (size && std::fwrite(data, 1, size, f) != size) fail("short write to " + path);
  std::fclose(f);
  return path;
}

std::string copy_project_file(const std::string &relative, const std::string &name) {
  std::ifstream in(std::string(DEMOPLAN_SOURCE_DIR) + "/" + relative, std::ios::binary);
  if (!in) fail("cannot read " + relative);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  return write_file(name, reinterpret_cast<const uint8_t *>(bytes.data()), bytes.size());
}

void set_isolation(bool on) { setenv("DEMOPLAN_ISOLATION", on ? "on" : "off", 1); }

bool expected_status(dp_status s) {
  // Every documented error of the loaders; DP_ERR_INTERNAL means a bug by definition.
  return s < 0 && s >= DP_ERR_NO_SOLUTION && s != DP_ERR_INTERNAL;
}

void fail(const std::string &what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

namespace {
// FUZZ_STATUS_TALLY=1 (with -runs=0 over a corpus: docs/reliability.md): how often each
// call returned each status, printed at exit.
std::map<std::pair<std::string, dp_status>, long> &tally() {
  static auto *t = new std::map<std::pair<std::string, dp_status>, long>;
  return *t;
}
void print_tally() {
  for (const auto &[key, n] : tally())
    std::fprintf(stderr, "tally: %s %s %ld\n", key.first.c_str(), dp_status_string(key.second), n);
}
bool tally_on() {
  static const bool on = [] {
    const char *v = std::getenv("FUZZ_STATUS_TALLY");
    if (!v || !*v || *v == '0') return false;
    std::atexit(print_tally);
    return true;
  }();
  return on;
}
}  // namespace

void require_expected(dp_status s, const char *call) {
  if (tally_on()) ++tally()[{call, s}];
  if (s == DP_OK) return;
  if (!expected_status(s))
    fail(std::string(call) + " returned " + dp_status_string(s) + ": " + dp_last_error());
  // Bad input gets a message a user can act on, never an empty one.
  if (!*dp_last_error())
    fail(std::string(call) + " returned " + dp_status_string(s) + " without a message");
}

}  // namespace fuzz
