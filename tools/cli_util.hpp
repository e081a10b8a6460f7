// Shared pieces of the CLI: command registration, C-status checking, JSON output.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "demoplan.h"

namespace cli {

// A failed C call: carries the status for the exit code and the library's message.
struct CallError : std::runtime_error {
  dp_status status;
  CallError(dp_status s, const std::string &m) : std::runtime_error(m), status(s) {}
};

// Ends the command with this exit code after its output (main() catches it): e.g. 3 when
// a re-checked path collides (`demoplan bench`).
struct ExitCode {
  int code;
};

// Throws CallError with dp_last_error() when s is not DP_OK.
void check(dp_status s);

// Copies a buffer out by the header's rule (ask the count, then fill): `per_item` values
// per counted item. get(buffer, capacity, count) is the C call.
template <class T, class Get>
std::vector<T> fetch(Get get, size_t per_item = 1) {
  size_t n = 0;
  check(get(nullptr, 0, &n));
  std::vector<T> v(n * per_item);
  check(get(v.data(), n, &n));
  return v;
}

// dp_plan_def as dp_plan_def_init leaves it: flags take their defaults from here, so the
// CLI never restates the library's.
dp_plan_def default_plan_def();

// Each cmd_*.cpp registers its subcommands through one of these, collected at start-up.
using Registrar = std::function<void(CLI::App &)>;
std::vector<Registrar> &registrars();
struct Register {
  explicit Register(Registrar r) { registrars().push_back(std::move(r)); }
};

// Exit codes of every command (documented in `demoplan --help` and the README).
constexpr int kSolved = 0;      // done; for plan / trajectory / ik: a solution was found
constexpr int kError = 1;       // bad input or a failed library call (message says which)
constexpr int kUsage = 2;       // bad command line (unknown option, malformed value)
constexpr int kNotReached = 3;  // the command ran but found no solution within the limits
                                // (timeout, infeasible, no IK, a re-checked path collides)

// The process's exit code when the command returns normally (default 0; a command sets
// kNotReached when it ran but did not reach its goal, e.g. planning found no path).
int &exit_code();

// Whether the command line asked for --json (set by main() before parsing): errors are
// then also printed as JSON on stdout.
bool &json_mode();

// Whether progress lines go to stderr: with --progress, or when stderr is a terminal
// and --json is not given (set by main() before the command runs).
bool &progress_enabled();

// One progress line on stderr ("demoplan <command>: <text>") when progress is enabled.
void progress(const std::string &command, const std::string &text);

// The JSON printed on stdout for a failure under --json:
// {"ok": false, "exit_code": N, "error": {"kind", "status", "code", "message"}}.
nlohmann::json error_json(int exit_code, const std::string &kind, dp_status status,
                          const std::string &message);

// "DP_ERR_PARSE" for DP_ERR_PARSE (the name part of dp_status_string).
std::string status_name(dp_status s);

// Library messages name the C def's fields; the CLI user gave flags. rename() replaces
// each whole-word occurrence of a field name by the flag; user_terms() runs a command
// body and rethrows its CallError with the message renamed.
using Renames = std::vector<std::pair<std::string, std::string>>;
std::string rename(std::string message, const Renames &names);
template <class Body>
auto user_terms(const Renames &names, Body &&body) -> decltype(body()) {
  try {
    return body();
  } catch (const CallError &e) {
    throw CallError(e.status, rename(e.what(), names));
  }
}

// Prints JSON (2-space indent) to stdout.
void print_json(const nlohmann::json &j);

// Parses "a,b,c,..." into exactly n numbers; throws CLI::ValidationError.
std::vector<double> parse_numbers(const std::string &text, size_t n, const std::string &what);

}  // namespace cli
