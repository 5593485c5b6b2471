#pragma once
/// \file
/// `robosmc campaign`: runs a campaign's missing runs on `jobs` threads (each run loads its own
/// scenario, so no model is shared), writes each finished run's record in one transaction, then
/// the statistics (summary.json). `--only i` re-runs run i alone into a full output folder and
/// compares its metrics with its record. Under `mpirun -np K` (K > 1) the runs go to the K
/// processes instead (app/campaign/mpi_runner.hpp); the records are the same.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "app/campaign/campaign_file.hpp"
#include "app/campaign/progress.hpp"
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
  /// `--record`: the replay file of every failed run in out_dir/replays/ (docs/replay.md); with
  /// `only`, of each controller of that run, in its folder
  bool record = false;
};

/// Runs run `plan` of `campaign` in memory and returns its record (a scenario that does not load
/// gives an `invalid` record, a controller that throws an `error` result: one bad run never
/// stops a campaign). With `replay_dir`, a controller's run that fails (status other than ok)
/// leaves its replay file there, `run<i>_<controller>.replay`, named in the record's message.
RunRecord run_one(const Campaign& campaign, const Registry& registry, const RunPlan& plan,
                  const std::string& replay_dir = {});

/// The whole command; returns the exit status (2 for bad input, one message on `err`). Launched
/// by mpirun in a world of more than one process, it is run_campaign_mpi's.
int run_campaign(const Registry& registry, const CampaignOptions& options, std::ostream& out,
                 std::ostream& err);

// ---- the steps of run_campaign, shared with the MPI backend ------------------------------------

/// The campaign `options` name, checked with them (--shard, --jobs, --only, --out).
struct CheckedCampaign {
  Campaign campaign;
  std::optional<Shard> shard;
};
/// Throws ScenarioError naming the file, the key or the flag, and the rule.
CheckedCampaign check_campaign(const Registry& registry, const CampaignOptions& options);

/// The database in options.out_dir: a new one, or with --resume the existing one of the same
/// campaign. Throws RecordsError (exists already, nothing to resume, another campaign's).
CampaignRecords open_campaign_records(const CampaignOptions& options, const Campaign& campaign);

/// The runs to do, in run order: the shard's, less those with a record (`done`, as
/// CampaignRecords::done()).
std::vector<std::uint64_t> runs_to_do(const Campaign& campaign, const std::vector<bool>& done,
                                      const std::optional<Shard>& shard);

/// The progress display on `err`: none with --quiet, a bar on a terminal, lines otherwise.
Progress campaign_progress(std::uint64_t runs, bool quiet, std::ostream& err);

/// The statistics of `records` into out_dir/summary.json, and the tables on `out` unless quiet.
/// Throws on a database or file error.
void finish_campaign(const CampaignRecords& records, const CampaignOptions& options,
                     std::ostream& out);

/// `robosmc campaign merge OUT SHARD…`: joins shard databases of one campaign into OUT (a new
/// folder) and writes its statistics.
int merge_campaign(const std::string& out_dir, const std::vector<std::string>& shards, bool quiet,
                   std::ostream& out, std::ostream& err);

}  // namespace robosmc::app
