// demoplan: command-line front end over the C API. Exit codes (cli_util.hpp, also in
// --help and the README): 0 success (solved), 1 bad input or a failed library call
// (message on stderr), 2 bad command line, 3 the command ran but found no solution within
// the limits (plan: no path; trajectory: no trajectory; robot ik: no IK solution; bench:
// a re-checked path collides). With --json, errors are also printed on stdout as JSON.
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <iostream>

#include "cli_util.hpp"

namespace {

const char *const exit_codes_help =
    "Exit codes:\n"
    "  0  success: the command did what was asked (plan, trajectory, run, robot ik: solved)\n"
    "  1  bad input or a failed library call (the message names the file and field)\n"
    "  2  bad command line (unknown option, malformed or missing value)\n"
    "  3  no solution within the limits: plan found no path (timeout, infeasible),\n"
    "     trajectory found no robot motion (no IK, timeout, collision), robot ik found no\n"
    "     solution, bench found a colliding path, run ended by its time limit or found no\n"
    "     path or robot motion\n"
    "With --json, every error is also printed on stdout as JSON:\n"
    "  {\"ok\": false, \"exit_code\": N, \"error\": {\"kind\", \"status\", \"code\", "
    "\"message\"}}\n"
    "Progress lines go to stderr when it is a terminal (not with --json), or with --progress;\n"
    "the library's warnings always go to stderr.";

// Library warnings always (a warning a scripted run never shows is lost: a mesh's dropped
// primitives, a still demonstration), and its errors too while progress is shown (the
// error that ends a command is printed by fail() anyway). OMPL's own chatter is left out.
void log_to_stderr(int32_t level, const char *message, void *) {
  if (std::strncmp(message, "OMPL: ", 6) == 0 && level < DP_LOG_ERROR) return;
  if (level >= DP_LOG_ERROR && !cli::progress_enabled()) return;
  std::fprintf(stderr, "demoplan: %s: %s\n",
               level >= DP_LOG_ERROR     ? "error"
               : level >= DP_LOG_WARNING ? "warning"
                                         : "note",
               message);
}

int fail(int code, const std::string &kind, dp_status status, const std::string &message) {
  std::cerr << "demoplan: " << message;
  if (kind == "library") std::cerr << " (" << dp_status_string(status) << ")";
  std::cerr << "\n";
  if (cli::json_mode()) {
    std::cout.flush();
    cli::print_json(cli::error_json(code, kind, status, message));
  }
  return code;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{"demoplan: motion planning from human assembly demonstrations"};
  app.footer(exit_codes_help);
  app.require_subcommand(1);
  app.fallthrough();  // --progress may follow the subcommand
  app.set_version_flag("--version", std::string("demoplan ") + dp_version_string(),
                       "Print the version and exit");
  bool progress_flag = false;
  app.add_flag("--progress", progress_flag,
               "Progress lines on stderr even when it is not a terminal");
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--json") == 0) cli::json_mode() = true;
  for (auto &r : cli::registrars()) r(app);
  // Progress is decided before any command runs (callbacks run during parse).
  app.parse_complete_callback([&] {
    cli::progress_enabled() = progress_flag || (!cli::json_mode() && isatty(STDERR_FILENO));
    dp_set_log_callback(log_to_stderr, nullptr, DP_LOG_WARNING);
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp &e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp &e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion &e) {
    return app.exit(e);
  } catch (const CLI::ParseError &e) {
    if (cli::json_mode()) {
      fail(cli::kUsage, "usage", DP_ERR_INVALID_ARGUMENT, e.what());
      std::cerr << "Run with --help for more information.\n";
      return cli::kUsage;
    }
    return app.exit(e) == 0 ? 0 : cli::kUsage;
  } catch (const cli::CallError &e) {
    return fail(cli::kError, "library", e.status, e.what());
  } catch (const cli::ExitCode &e) {
    return e.code;
  } catch (const std::exception &e) {
    return fail(cli::kError, "error", DP_ERR_INVALID_ARGUMENT, e.what());
  }
  return cli::exit_code();
}
