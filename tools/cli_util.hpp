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

// Each cmd_*.cpp registers its subcommands through one of these, collected at start-up.
using Registrar = std::function<void(CLI::App &)>;
std::vector<Registrar> &registrars();
struct Register {
  explicit Register(Registrar r) { registrars().push_back(std::move(r)); }
};

// The process's exit code when the command returns normally (default 0; a command sets
// kNotReached when it ran but did not reach its goal, e.g. planning found no path).
int &exit_code();
constexpr int kNotReached = 3;

// Prints JSON (2-space indent) to stdout.
void print_json(const nlohmann::json &j);

// Parses "a,b,c,..." into exactly n numbers; throws CLI::ValidationError.
std::vector<double> parse_numbers(const std::string &text, size_t n, const std::string &what);

}  // namespace cli
