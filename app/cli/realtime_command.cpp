// `robosmc realtime SCENARIO.yaml [--cycles N] [--controller NAME] [--out DIR] [--set
// key=value]...`
#include <iostream>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/papers/registry.hpp"
#include "app/realtime/run_realtime.hpp"

namespace robosmc::app {

void add_realtime_command(CLI::App& cli, int& exit_code) {
  auto opts = std::make_shared<RealtimeOptions>();
  auto* cmd = cli.add_subcommand(
      "realtime",
      "Run one controller of a scenario in a timed real-time loop against its plant; "
      "report update time, jitter and deadline misses");
  cmd->add_option("scenario", opts->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--cycles", opts->cycles,
                  "Cycles at the scenario's sample rate (1 to 10000000; default 100000)");
  cmd->add_option("--controller", opts->controller,
                  "The controller (default the scenario's first)");
  cmd->add_option("--out", opts->out_dir, "Output folder (default out/<scenario name>-realtime/)");
  cmd->add_option("--set", opts->overrides,
                  "Override a scenario value: key.path=value (repeatable), as for robosmc run");
  cmd->callback(
      [opts, &exit_code] { exit_code = run_realtime(registry(), *opts, std::cout, std::cerr); });
}

}  // namespace robosmc::app
