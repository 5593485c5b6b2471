#pragma once
/// \file
/// `robosmc campaign`: runs a campaign's missing runs on `jobs` threads (each run loads its own
/// scenario, so no model is shared), writes each finished run's record in one transaction, then
/// the statistics (summary.json). `--only i` re-runs run i alone into a full output folder and
/// compares its metrics with its record.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "app/campaign/campaign_file.hpp"
#include "app/campaign/records.hpp"
#include "app/scenario/registry.hpp"

namespace robosmc::app {

/// Which part of a campaign's runs to do: runs i with i mod count == index (`--shard index/count`,
/// 0 <= index < count).
struct Shard {
  std::uint64_t index = 0, count = 1;
};

/// Parses "i/N" (0 <= i < N); throws ScenarioError naming the rule.
Shard parse_shard(const std::string& text);

struct CampaignOptions {
  std::string file;
  std::string out_dir;      ///< the folder of campaign.sqlite and summary.json
  int jobs = 1;             ///< threads running runs
  bool resume = false;      ///< continue the database in out_dir: run exactly the missing runs
  std::uint64_t draws = 0;  ///< > 0: replaces the file's draws
  std::optional<std::uint64_t> only;  ///< run this one run into out_dir/runs/<i>/
  std::string shard;   ///< "i/N": do only shard i's runs, into out_dir's own database
  bool quiet = false;  ///< no progress, no table
};

/// Runs run `plan` of `campaign` in memory and returns its record (a scenario that does not load
/// gives an `invalid` record, a controller that throws an `error` result: one bad run never
/// stops a campaign).
RunRecord run_one(const Campaign& campaign, const Registry& registry, const RunPlan& plan);

/// The whole command; returns the exit status (2 for bad input, one message on `err`).
int run_campaign(const Registry& registry, const CampaignOptions& options, std::ostream& out,
                 std::ostream& err);

/// `robosmc campaign merge OUT SHARD…`: joins shard databases of one campaign into OUT (a new
/// folder) and writes its statistics.
int merge_campaign(const std::string& out_dir, const std::vector<std::string>& shards, bool quiet,
                   std::ostream& out, std::ostream& err);

}  // namespace robosmc::app
