// `demoplan version [--json]`
#include <iostream>

#include "cli_util.hpp"

static cli::Register reg([](CLI::App &app) {
  auto *cmd = app.add_subcommand("version", "Print the library version");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Machine-readable output");
  cmd->callback([json] {
    if (*json)
      cli::print_json({{"version", dp_version_string()}, {"number", dp_version_number()}});
    else
      std::cout << "demoplan " << dp_version_string() << "\n";
  });
});
