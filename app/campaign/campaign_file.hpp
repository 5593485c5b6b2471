#pragma once
/// \file
/// Campaign files: one base scenario run many times, each run with the scenario edited along the
/// campaign's dimensions (docs/campaigns.md has every key). A dimension edits one key of the
/// scenario, found by a dotted path as in `--set`:
///
///   set    key := v          scale  key := key · v (every number of it)     add  key := key + v
///
/// where v comes from a grid (a list of values: every run of the campaign takes each one) or from a
/// distribution (a map: uniform / loguniform / normal / choice, one draw per run, or one per
/// element of the key's list with `per_element: true`).
///
/// Runs. The grid is the product of the grid dimensions (file order, the last varying fastest);
/// each grid point gets `draws` runs; run i is grid point g = i / draws, draw d = i mod draws. Its
/// seed is derived from (master seed, d), and the random values of dimension j from (run seed, j):
/// runs of the same draw on different grid points see the same noise and the same draws (common
/// random numbers, so a grid value's effect is seen paired), and adding a dimension leaves the
/// others' draws unchanged. The run's scenario is the base file with the edits applied, emitted
/// as YAML: that text is what the run loads and what `--only i` writes to its output folder.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/scenario/registry.hpp"
#include "app/scenario/scenario.hpp"

namespace robosmc::app {

/// Stated limits, checked before anything is allocated or run.
inline constexpr std::uint64_t kMaxCampaignRuns = 10'000'000;
inline constexpr std::size_t kMaxGridValues = 10'000;  ///< per grid dimension

enum class EditKind { set, scale, add };

struct Distribution {
  enum class Kind { uniform, loguniform, normal, choice } kind = Kind::uniform;
  double a = 0.0, b = 0.0;          ///< [low, high] or (mean, standard deviation)
  std::vector<YAML::Node> choices;  ///< for choice: the values to pick from, equally likely
};

struct Dimension {
  std::string key;  ///< dotted path into the scenario; `*` = every element of a list
  EditKind edit = EditKind::set;
  std::vector<YAML::Node> grid;              ///< grid values (empty for a random dimension)
  std::vector<std::string> labels;           ///< one per grid value (the value's YAML by default)
  std::optional<Distribution> distribution;  ///< for a random dimension
  bool per_element = false;                  ///< one draw per element of the key's list

  bool is_grid() const noexcept { return !grid.empty(); }
};

struct Campaign {
  std::string name;
  std::string description;
  std::string file;           ///< path as given
  std::string text;           ///< the file's bytes
  std::string sha256;         ///< of `text`
  std::string scenario_file;  ///< the base scenario, relative paths resolved against `file`
  std::string scenario_text;  ///< its bytes, read once
  std::vector<std::string> controllers;  ///< empty = every controller of the scenario
  std::uint64_t seed = 1;                ///< master seed
  std::uint64_t draws = 1;               ///< runs per grid point
  bool seed_per_run = true;  ///< the scenario's `seed` is the run's seed (else the file's)
  double error_bound = 0.0;  ///< [rad] max |e| above it is a failure; 0 = no bound
  std::vector<Dimension> dimensions;
  int bootstrap_resamples = 2000;
  double confidence_level = 0.95;

  std::uint64_t grid_points() const;  ///< product of the grid sizes (1 without a grid)
  std::uint64_t runs() const { return grid_points() * draws; }
};

/// Reads and checks a campaign file: every key, every distribution's bounds, the run count
/// against kMaxCampaignRuns, and every dimension applied to the base scenario and loaded through
/// `registry` (so an unknown key or a value the scenario rejects fails now, before a run).
/// `draws_override` > 0 replaces the file's draws. Throws ScenarioError naming the file, the key
/// and the rule.
Campaign load_campaign(const std::string& path, const Registry& registry,
                       std::uint64_t draws_override = 0);

/// The same from the file's bytes: `path` names it in messages and anchors the scenario's path.
Campaign load_campaign_text(const std::string& text, const std::string& path,
                            const Registry& registry, std::uint64_t draws_override = 0);

/// What run i is.
struct RunPlan {
  std::uint64_t index = 0, grid_point = 0, draw = 0;
  std::uint64_t seed = 0;  ///< < 2^63 (stored as SQLite INTEGER)
  std::string scenario;    ///< the edited scenario's YAML
  std::string parameters;  ///< JSON: per dimension {key, edit, by, label (grid)}
};

/// Plans the runs of one campaign from the base scenario, parsed once (a worker's own planner:
/// yaml-cpp nodes are not safe to share between threads, so each worker makes one).
class RunPlanner {
 public:
  /// Does not throw for a campaign load_campaign returned (it parsed the same text).
  explicit RunPlanner(const Campaign& campaign);
  /// Run i's plan (i < campaign.runs()). Throws ScenarioError when an edit does not apply.
  RunPlan plan(std::uint64_t index) const;

 private:
  const Campaign* campaign_;
  YAML::Node base_;  // the base scenario's tree, copied for each run
};

/// Run i's plan: RunPlanner(campaign).plan(index), for a single run.
RunPlan plan_run(const Campaign& campaign, std::uint64_t index);

/// The seed derived from (seed, stream) by SplitMix64, masked to 63 bits.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) noexcept;

}  // namespace robosmc::app
