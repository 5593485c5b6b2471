#pragma once
/// \file
/// The robosmc subcommands. Each one lives in its own file `app/<name>_command.cpp` and adds itself
/// to the CLI in main.cpp through one of these functions.

#include <CLI/CLI.hpp>

namespace robosmc::app {

/// Exit statuses of every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;    ///< a run failed (e.g. a controller diverged in a check)
inline constexpr int kExitBadInput = 2;   ///< bad scenario file, value or argument

void add_list_command(CLI::App& cli, int& exit_code);
void add_run_command(CLI::App& cli, int& exit_code);
void add_reproduce_command(CLI::App& cli, int& exit_code);

}  // namespace robosmc::app
