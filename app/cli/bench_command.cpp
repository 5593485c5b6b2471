// `robosmc bench`: speed figures beside their targets (app/bench/bench.hpp).
#include <iostream>
#include <memory>

#include "app/bench/bench.hpp"
#include "app/cli/commands.hpp"

namespace robosmc::app {

void add_bench_command(CLI::App& cli, int& exit_code) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = cli.add_subcommand(
      "bench",
      "speed figures beside their targets: update() times, simulation overhead against "
      "bare MuJoCo, real-time factor of the analytic plants");
  cmd->add_option("--json", options->json_file, "also write the figures as JSON to FILE");
  cmd->add_flag("--quick", options->quick, "a short run (rough figures)");
  cmd->callback([options, &exit_code] { exit_code = run_bench(*options, std::cout, std::cerr); });
}

}  // namespace robosmc::app
