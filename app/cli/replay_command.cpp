// `robosmc replay FILE [--controller NAME] [--set key=value]... [--out DIR]` (docs/replay.md)
#include <iostream>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/output/replay.hpp"
#include "app/papers/registry.hpp"

namespace robosmc::app {

void add_replay_command(CLI::App& cli, int& exit_code) {
  auto opts = std::make_shared<ReplayOptions>();
  auto* cmd = cli.add_subcommand(
      "replay",
      "Feed a recorded run's inputs (robosmc run --record: <controller>.replay) to the controller "
      "rebuilt from its scenario and check that its commands are reproduced bit for bit; exit 0 "
      "when they are, 1 when they differ");
  cmd->add_option("file", opts->file, "Replay file")->required();
  cmd->add_option("--controller", opts->controller,
                  "Feed this controller of the recorded scenario instead of the recorded one");
  cmd->add_option("--set", opts->overrides,
                  "Change a scenario value before the controller is rebuilt (as robosmc run "
                  "--set; repeatable), e.g. controllers.pd.kp=[50,50]");
  cmd->add_option("--out", opts->out_dir,
                  "Write replay_<controller>.csv (recorded and replayed tau per sample) here");
  cmd->callback(
      [opts, &exit_code] { exit_code = run_replay(registry(), *opts, std::cout, std::cerr); });
}

}  // namespace robosmc::app
