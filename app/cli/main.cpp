// robosmc command-line tool: see DESIGN.md's command-line contract and `robosmc --help`.
#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>

#include "app/campaign/mpi_runner.hpp"
#include "app/cli/commands.hpp"
#include "robosmc/version.hpp"

int main(int argc, char** argv) {
  CLI::App cli{"robosmc — sliding-mode control of robot manipulators"};
  cli.set_version_flag("--version", robosmc::kVersion);
  cli.require_subcommand(1);
  int exit_code = robosmc::app::kExitOk;
  robosmc::app::add_list_command(cli, exit_code);
  robosmc::app::add_run_command(cli, exit_code);
  robosmc::app::add_reproduce_command(cli, exit_code);
  robosmc::app::add_fracdiff_command(cli, exit_code);
  robosmc::app::add_differentiate_command(cli, exit_code);
  robosmc::app::add_plot_command(cli, exit_code);
  robosmc::app::add_report_command(cli, exit_code);
  robosmc::app::add_compare_command(cli, exit_code);
  robosmc::app::add_bench_command(cli, exit_code);
  robosmc::app::add_campaign_command(cli, exit_code);
  robosmc::app::add_tune_command(cli, exit_code);
  robosmc::app::add_realtime_command(cli, exit_code);
  robosmc::app::add_replay_command(cli, exit_code);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // under mpirun every process parses the same line: rank 0 alone says what is wrong
    std::ostringstream silent;
    const int status =
        robosmc::app::mpi_launch().rank == 0 ? cli.exit(e) : cli.exit(e, silent, silent);
    return status == 0 ? 0 : robosmc::app::kExitBadInput;
  } catch (const std::exception& e) {  // e.g. no bundled data: one message, not an abort
    std::cerr << "robosmc: " << e.what() << '\n';
    return robosmc::app::kExitFailure;
  }
  return exit_code;
}
