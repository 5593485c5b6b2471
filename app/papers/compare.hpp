#pragma once
/// \file
/// `robosmc compare [--out DIR] [--plant NAME]... [--no-report]`: every controller family on
/// every plant, side by side.
///
/// Runs each scenario of scenarios/compare/ (one per plant: siso_axis, edda, comau_smart3 and
/// the 7-DOF Panda) through run_scenario into DIR/<scenario name>/, then prints the matrix
/// plant × controller of ‖e‖_RMS, the MAE (max over joints), the chattering index (max over
/// joints), max |τ| (from the tau_j columns of the run's log, i.e. the logged torque) and the
/// share of saturated samples, marking diverged runs. Writes DIR/compare.json and DIR/compare.csv and,
/// when gnuplot is available, DIR/report.html with the figures (write_report); otherwise a note.
/// On a plant every controller sees the same reference, sample time, noise sequence and
/// disturbance; each scenario file states its gain rule and which controllers use only a
/// diagonal part of the plant's model (ffotsmc_spo's M_o, C_o).

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace robosmc::app {

struct CompareOptions {
  std::string out_dir = "out/compare";
  std::string scenario_dir;          ///< empty = the bundled scenarios/compare
  std::vector<std::string> plants;   ///< scenario names to run (empty = all)
  bool report = true;                ///< write report.html (needs gnuplot)
  std::vector<std::string> overrides;  ///< applied to every scenario (--log's)
  /// --tuned: then every controller that declares tunable gains is tuned on each plant under one
  /// budget and judged on held-out draws (run_compare_tuned)
  bool tuned = false;
  std::uint64_t budget = 100;  ///< --budget: closed-loop runs per controller and plant
  int jobs = 1;                ///< --jobs: threads of the tuning and the held-out campaigns
};

/// One cell row of the matrix.
struct CompareEntry {
  std::string scenario;    ///< e.g. compare_edda
  std::string plant;       ///< plant type
  std::string controller;  ///< the controller's name in the scenario
  std::string status;      ///< ok | diverged | …
  double rms_norm = 0.0;       ///< ‖e‖_RMS [rad]
  double mae_max = 0.0;        ///< max over joints of the mean absolute error [rad]
  double chattering_max = 0.0; ///< max over joints of the chattering index [N·m/s]
  double max_abs_tau = 0.0;    ///< max over joints and samples of |τ| [N·m]
  double saturated_share = 0.0;  ///< saturated samples / samples, max over joints [-]
};

/// The bundled scenario files (sorted), or those of `dir` when not empty.
std::vector<std::string> compare_scenarios(const std::string& dir = "");

/// Runs the comparison into a staging folder moved to `out_dir` when everything is written
/// (app/output/staged_folder.hpp: on bad input or failure nothing is left, no scenario's folder
/// either); returns the exit status (2 for bad input, 1 if the report fails).
/// `entries` receives the matrix when non-null.
int run_compare(const CompareOptions& options, std::ostream& out, std::ostream& err,
                std::vector<CompareEntry>* entries = nullptr);

/// `robosmc compare --tuned`, after the matrix at the scenarios' gains (`entries`, of the
/// scenario files `files`) is written: on each plant, every controller whose type declares
/// tunable gains is tuned by robosmc tune with options.budget runs on one objective (‖e‖_RMS on
/// one scale for the plant, the lowest ‖e‖_RMS of the matrix there, plus the saturated share;
/// 4 training noise seeds), then all of them at the scenario's and at the tuned gains run on 10
/// held-out seeds (a fair-gains study, app/papers/fair_gains.hpp) into DIR/tuned/<plant>/; prints
/// per plant the held-out ‖e‖_RMS and the share of draws in which each controller is the lowest,
/// at both sets of gains, and writes DIR/compare_tuned.json.
int run_compare_tuned(const CompareOptions& options, const std::vector<CompareEntry>& entries,
                      const std::vector<std::string>& files, std::ostream& out, std::ostream& err);

}  // namespace robosmc::app
