// `robosmc run SCENARIO.yaml [--out DIR] [--controller NAME]... [--set key=value]... [--log full|csv]...
//  [--record]`
#include <iostream>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/output/run_scenario.hpp"
#include "app/papers/catalog.hpp"

namespace robosmc::app {

void add_run_command(CLI::App& cli, int& exit_code) {
  auto opts = std::make_shared<RunOptions>();
  auto* cmd = cli.add_subcommand("run", "Run every controller of a scenario on its plant");
  cmd->add_option("scenario", opts->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--out", opts->out_dir, "Output folder (default out/<scenario name>/)");
  cmd->add_option("--controller", opts->controllers, "Run only this controller (repeatable)");
  cmd->add_option("--set", opts->overrides,
                  "Override a scenario value: key.path=value (repeatable), e.g. "
                  "controllers.pd.kp=[50,50]");
  add_log_option(*cmd, opts->overrides);
  cmd->add_flag("--record", opts->record,
                "Also write <controller>.replay per run: every input and command, for robosmc "
                "replay (docs/replay.md)");
  cmd->callback(
      [opts, &exit_code] { exit_code = run_scenario(registry(), *opts, std::cout, std::cerr); });
}

void add_log_option(CLI::App& command, std::vector<std::string>& overrides) {
  command
      .add_option_function<std::vector<std::string>>(
          "--log",
          [&overrides](const std::vector<std::string>& modes) {
            for (const auto& mode : modes)
              overrides.push_back(mode == "full" ? "log_rate=full" : "log_format=csv");
          },
          "full: log every sample (default: at most the scenario's log_rate, 2 kHz unless it says); "
          "csv: write <controller>.csv instead of .csv.zst (repeatable)")
      ->check(CLI::IsMember({"full", "csv"}));
}

}  // namespace robosmc::app
