#include <iostream>

#include "app/commands.hpp"

namespace robosmc::app {

void add_list_command(CLI::App& cli, int& exit_code) {
  auto* cmd = cli.add_subcommand("list", "List the controllers, plants and bundled scenarios");
  cmd->callback([&exit_code] {
    std::cout << "controllers:\n  (none yet)\n";
    exit_code = kExitOk;
  });
}

}  // namespace robosmc::app
