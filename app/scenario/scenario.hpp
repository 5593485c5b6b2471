#pragma once
/// \file
/// Scenario files: one YAML file describes a plant, a reference trajectory, the sampled-data
/// conditions (sample time, noise, disturbances, delays, seed) and the controllers to compare.
/// See docs/scenarios.md for every key. Loading builds and validates everything up front, so a bad
/// file fails before anything runs or is written.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "app/scenario/registry.hpp"
#include "app/scenario/yaml_node.hpp"
#include "robosmc/control/controller.hpp"
#include "robosmc/sim/simulator.hpp"

namespace robosmc::app {

struct NamedController {
  std::string name;  ///< unique within the scenario; names the CSV file
  std::unique_ptr<Controller> controller;
};

/// A set of controllers drawn together (scenario key `figures:`); see docs/reports.md.
struct FigureGroup {
  std::string name;                      ///< [a-z0-9_]; figure files fig_<name>_*.png
  std::string title;                     ///< shown in the figure titles
  std::vector<std::string> controllers;  ///< in drawing order; empty = every controller
  double zoom_begin = 0.0;  ///< [s] magnified error view over [begin, end] when end > begin;
  double zoom_end = 0.0;    ///< [s] the end is cut to the duration, a window past it dropped
};

/// How an output folder stores a run's time series (app/output/timeseries.hpp).
enum class LogFormat { csv_zst, csv };

/// What a scenario logs to its output folder: keys `log_rate` (a number of Hz, or `full` for
/// every sample) and `log_format` (`csv.zst` or `csv`). The metrics use every sample whatever
/// is logged; so do the reproductions' own analyses.
struct LogSettings {
  static constexpr double kDefaultRate = 2000.0;  ///< [Hz]
  double rate = kDefaultRate;  ///< rows per simulated second at most [Hz]; +inf = every sample
  LogFormat format = LogFormat::csv_zst;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string file;                    ///< path as given
  std::string loaded_as;  ///< the path it was loaded as, which anchors its relative paths (a
                          ///< caller may rename `file` for display, e.g. a campaign's run)
  std::string sha256;                  ///< of the file's bytes
  std::string text;                    ///< the file's bytes (copied into output folders)
  std::vector<std::string> overrides;  ///< the --set assignments applied
  std::string plant;                   ///< plant type
  std::string plant_name;              ///< the model's name
  Eigen::Index dof = 0;
  bool has_end_effector = false;
  Simulator simulator;
  std::vector<NamedController> controllers;
  std::vector<FigureGroup> figures;  ///< empty = one figure set of every controller
  LogSettings log;
};

struct LoadOptions {
  std::vector<std::string> overrides;    ///< --set key=value
  std::vector<std::string> controllers;  ///< --controller NAME (empty = all)
};

/// Reads, validates and builds a scenario whose plants and controllers are types of `registry`
/// (app/papers/registry.hpp's registry() has every type robosmc knows). Throws ScenarioError (one
/// message naming the file, the key, the line where known, and what was expected). The scenario
/// does not refer to `registry` once built. Several threads may load and run scenarios at once,
/// each its own Scenario, with the same bits as one at a time
/// (tests/app/output/parallel_runs_test).
Scenario load_scenario(const std::string& path, const Registry& registry,
                       const LoadOptions& options = {});

/// The same from the file's bytes: `path` names it in messages and anchors relative paths (a
/// campaign's run loads its edited copy of a scenario this way, as if it were the file).
Scenario load_scenario_text(const std::string& text, const std::string& path,
                            const Registry& registry, const LoadOptions& options = {});

/// Hex SHA-256 of a byte string.
std::string sha256_hex(const std::string& bytes);

/// SHA-256 of bytes given piece by piece (a digest of more than fits in memory at once).
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void add(std::string_view bytes);
  /// The hex digest of everything added; ends the hash.
  std::string hex();

 private:
  void* context_;  // EVP_MD_CTX, kept out of this header
};

}  // namespace robosmc::app
