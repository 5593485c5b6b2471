// `robosmc tune SCENARIO.yaml --controller NAME --budget N [--objective FILE] --out DIR
//  [--jobs N] [--seed S] [--resume] [--quiet]`
#include <iostream>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/papers/catalog.hpp"
#include "app/tune/tuner.hpp"

namespace robosmc::app {

void add_tune_command(CLI::App& cli, int& exit_code) {
  auto o = std::make_shared<TuneOptions>();
  auto* cmd = cli.add_subcommand(
      "tune", "Tune a controller's gains on training draws, judge them on held-out draws");
  cmd->add_option("scenario", o->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--controller", o->controller, "The controller to tune (its name)")->required();
  cmd->add_option("--budget", o->budget, "Closed-loop runs for the search (the same for every "
                                         "controller compared)")
      ->required();
  cmd->add_option("--objective", o->objective,
                  "Objective file: weights, training and held-out draws (docs/tuning.md)");
  cmd->add_option("--out", o->out_dir, "Folder of tune.json and tune.sqlite")->required();
  cmd->add_option("--jobs", o->jobs, "Runs of an evaluation in parallel (threads)")
      ->default_val(1);
  cmd->add_option("--seed", o->seed, "The optimizer's seed")->default_val(1);
  cmd->add_flag("--resume", o->resume, "Continue the search in --out (its evaluations replayed)");
  cmd->add_flag("--quiet", o->quiet, "No progress");
  cmd->callback([=, &exit_code] { exit_code = run_tune(registry(), *o, std::cout, std::cerr); });
}

}  // namespace robosmc::app
