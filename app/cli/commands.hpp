#pragma once
/// \file
/// The robosmc verbs. Each lives in its own file app/cli/<verb>_command.cpp and adds itself to the
/// command line in main.cpp: it reads the flags, calls the room that does the work and turns the
/// outcome into an exit status (app/scenario/exit_status.hpp).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "app/scenario/exit_status.hpp"

namespace robosmc::app {

void add_list_command(CLI::App& cli, int& exit_code);
void add_run_command(CLI::App& cli, int& exit_code);
void add_reproduce_command(CLI::App& cli, int& exit_code);
void add_fracdiff_command(CLI::App& cli, int& exit_code);
void add_differentiate_command(CLI::App& cli, int& exit_code);
void add_plot_command(CLI::App& cli, int& exit_code);
void add_report_command(CLI::App& cli, int& exit_code);
void add_compare_command(CLI::App& cli, int& exit_code);
void add_bench_command(CLI::App& cli, int& exit_code);
void add_campaign_command(CLI::App& cli, int& exit_code);
void add_tune_command(CLI::App& cli, int& exit_code);
void add_realtime_command(CLI::App& cli, int& exit_code);
void add_replay_command(CLI::App& cli, int& exit_code);

/// `--log full` (every sample) and `--log csv` (uncompressed), repeatable, on a command that writes
/// output folders: each appends its scenario override (log_rate=full, log_format=csv) to
/// `overrides`, which must outlive the command line's parsing.
void add_log_option(CLI::App& command, std::vector<std::string>& overrides);

}  // namespace robosmc::app
