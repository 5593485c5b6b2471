// `robosmc bench`: speed figures beside their targets (app/bench/bench.hpp).
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/bench/bench.hpp"
#include "app/bench/campaign_bench.hpp"
#include "app/bench/instruction_bench.hpp"
#include "app/cli/commands.hpp"
#include "app/output/output_folder.hpp"

namespace robosmc::app {

void add_bench_command(CLI::App& cli, int& exit_code) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = cli.add_subcommand(
      "bench",
      "speed figures beside their targets: update() times, simulation overhead against "
      "bare MuJoCo, real-time factor of the analytic plants");
  cmd->add_option("--json", options->json_file, "also write the figures as JSON to FILE");
  cmd->add_flag("--quick", options->quick, "a short run (rough figures)");
  auto campaign = std::make_shared<bool>(false);
  cmd->add_flag("--campaign", *campaign,
                "only the campaign figures: --jobs 2 speed-up, own cost, peak memory against runs");
  auto instructions = std::make_shared<bool>(false);
  cmd->add_flag("--instructions", *instructions,
                "only update()'s instruction counts, every call alone, under callgrind (valgrind): "
                "median and worst path of each controller");
  cmd->callback([options, campaign, instructions, &exit_code] {
    if (!*campaign && !*instructions) {
      exit_code = run_bench(*options, std::cout, std::cerr);
      return;
    }
    nlohmann::json result;
    if (*instructions) {
      std::error_code ec;
      const std::string self = std::filesystem::read_symlink("/proc/self/exe", ec).string();
      exit_code = run_instruction_bench(options->quick, self, std::cout, std::cerr, result);
    } else {
      exit_code = run_campaign_bench(options->quick, std::cout, std::cerr, result);
    }
    if (exit_code == kExitOk && !options->json_file.empty())
      write_file_atomic(options->json_file, result.dump(2) + "\n");
  });
}

}  // namespace robosmc::app
