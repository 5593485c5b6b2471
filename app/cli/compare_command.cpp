// `robosmc compare`: every controller family on every plant (app/papers/compare.hpp).
#include <iostream>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/papers/compare.hpp"

namespace robosmc::app {

void add_compare_command(CLI::App& cli, int& exit_code) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* cmd = cli.add_subcommand(
      "compare",
      "every controller family on every plant (scenarios/compare/): the matrix of |e|_RMS, MAE, "
      "chattering and max torque, compare.json/.csv and an HTML report");
  cmd->add_option("--out", options->out_dir, "output folder (default out/compare)");
  cmd->add_option("--plant", options->plants,
                  "run only this scenario (file stem, e.g. edda); repeatable");
  cmd->add_option("--scenarios", options->scenario_dir,
                  "a folder of scenario files instead of the bundled scenarios/compare");
  cmd->add_flag(
      "--no-report", [options](std::int64_t) { options->report = false; },
      "skip the figures and report.html");
  cmd->add_flag("--tuned", options->tuned,
                "then every tunable controller tuned on each plant under one budget, judged on "
                "held-out noise seeds (DIR/tuned/, docs/tuning.md)");
  cmd->add_option("--budget", options->budget,
                  "with --tuned: closed-loop runs per controller and plant (default 100)");
  cmd->add_option("--jobs", options->jobs, "with --tuned: runs in parallel (threads)")
      ->default_val(1);
  add_log_option(*cmd, options->overrides);
  cmd->callback([options, &exit_code] { exit_code = run_compare(*options, std::cout, std::cerr); });
}

}  // namespace robosmc::app
