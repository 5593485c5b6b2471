#pragma once
/// \file
/// Runs a scenario into an output folder: what `robosmc run` does, and what the reproductions and
/// `robosmc compare` call for each of their scenarios.

#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/scenario/registry.hpp"

namespace robosmc::app {

struct RunOptions {
  std::string scenario;
  std::string out_dir;  ///< empty = out/<scenario name>/
  std::vector<std::string> controllers;
  std::vector<std::string> overrides;
  bool quiet = false;  ///< no table on stdout
};

/// Runs a scenario, prints the metrics table to `out`, writes summary.json and the CSVs.
/// Returns the exit status (2 for bad input, with one message on `err`). `summary` receives the
/// summary document when non-null (for `reproduce`).
int run_scenario(const Registry& registry, const RunOptions& options, std::ostream& out,
                 std::ostream& err, nlohmann::json* summary = nullptr);

/// Prints the table of one summary.json document.
void print_summary_table(const nlohmann::json& summary, std::ostream& out);

}  // namespace robosmc::app
