// demoplan: command-line front end over the C API. Exit codes: 0 success, 1 a library
// call failed or another error (message on stderr), 2 bad command line, 3 the command ran
// but its result is not usable (plan: no path, the output says why; bench: a re-checked
// path collides).
#include <iostream>

#include "cli_util.hpp"

int main(int argc, char **argv) {
  CLI::App app{"demoplan: motion planning from human assembly demonstrations"};
  app.require_subcommand(1);
  for (auto &r : cli::registrars()) r(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const cli::CallError &e) {
    std::cerr << "demoplan: " << e.what() << " (" << dp_status_string(e.status) << ")\n";
    return 1;
  } catch (const cli::ExitCode &e) {
    return e.code;
  } catch (const std::exception &e) {
    std::cerr << "demoplan: " << e.what() << "\n";
    return 1;
  }
  return cli::exit_code();
}
