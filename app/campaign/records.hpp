#pragma once
/// \file
/// A campaign's records: `DIR/campaign.sqlite`, an embedded SQLite database in WAL mode with one
/// transaction per finished run, so a killed campaign leaves only whole records and `--resume`
/// runs exactly the missing ones. Tables (docs/campaigns.md):
///
///   campaign(key, value)          the campaign file and its sha256, the base scenario, the runs
///   runs(run, grid_point, draw, seed, status, message, parameters)   status: ok | invalid
///   dimensions(run, dimension, key, label, value)   what each dimension did (label: grid or
///                                                   choice value; value: the number drawn or the
///                                                   mean of the per-element draws)
///   results(run, controller, status, message)  status: ok | diverged | nonfinite | bound_exceeded
///   metrics(run, controller, metric, joint, value)  joint 0 = the run's aggregate (NULL = NaN)
///   executions(execution, started, host, jobs, git_commit)  and
///   timings(execution, run, controller, seconds)   wall-clock times, apart from the records, so
///                                                   two executions' records compare equal (the
///                                                   scenario's building as controller "(load)")
///
/// Nothing of a run but its record is kept in memory; reads go one metric at a time.

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/campaign/campaign_file.hpp"

struct sqlite3;

namespace robosmc::app {

struct MetricValue {
  std::string metric;
  int joint = 0;  ///< 1-based joint (or task axis x, y, z = 1, 2, 3); 0 = the run's aggregate
  double value = 0.0;
};

struct ControllerRecord {
  std::string controller;
  std::string status;  ///< ok | diverged | nonfinite | bound_exceeded
  std::string message;
  std::vector<MetricValue> metrics;
  double seconds = 0.0;  ///< wall clock of the run (goes to `timings`)
};

struct DimensionValue {
  std::string key;
  std::string label;   ///< empty for a drawn number
  double value = 0.0;  ///< NaN for a set value that is not a number
};

/// One dimension's value in every run with a record, in run order, compactly (the strings once):
/// the distinct labels in the order first seen, each run's label as an index into them
/// (kNoLabel for a drawn number), and each run's number (NaN for a set value that is not one).
struct DimensionColumn {
  static constexpr std::uint32_t kNoLabel = 0xffffffffU;
  std::vector<std::string> labels;
  std::vector<std::uint32_t> label;
  std::vector<double> value;

  bool labelled() const;  ///< every run has a label
};

struct RunRecord {
  std::uint64_t run = 0, grid_point = 0, draw = 0, seed = 0;
  std::string status = "ok";  ///< ok | invalid (the edited scenario did not load)
  std::string message;
  std::string parameters;  ///< JSON, as RunPlan::parameters
  std::vector<DimensionValue> dimensions;
  std::vector<ControllerRecord> controllers;
  double load_seconds = 0.0;  ///< wall clock of building the run's scenario (goes to `timings`
                              ///< as controller "(load)")
};

/// A database error (cannot open, a disk error, a file of another campaign): the message names
/// the file.
class RecordsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CampaignRecords {
 public:
  enum class Mode {
    create,  ///< a new database; fails if the file exists
    resume,  ///< an existing one of the same campaign (sha256 and run count checked)
    read,    ///< an existing one, read only
  };
  /// Opens `path`. `campaign` is needed for create and resume. Throws RecordsError.
  CampaignRecords(const std::string& path, Mode mode, const Campaign* campaign = nullptr);
  ~CampaignRecords();
  CampaignRecords(CampaignRecords&&) noexcept;
  CampaignRecords& operator=(CampaignRecords&&) noexcept;

  /// Registers this execution of the campaign (for `timings`), returns its id.
  std::string begin_execution(int jobs);
  /// Writes one run's record (and its timings under `execution`, none when it is empty) in one
  /// transaction.
  void write(const RunRecord& record, const std::string& execution);

  /// A value of the campaign table ("name", "sha256", "text", "runs", …); empty if none.
  std::string meta(const std::string& key) const;
  std::uint64_t planned_runs() const;
  /// done[i] = run i has a record (size planned_runs()).
  std::vector<bool> done() const;
  std::uint64_t records() const;
  /// The controllers in the records, in the campaign's order.
  std::vector<std::string> controllers() const;
  /// Per run with a record, in run order: the run indices.
  std::vector<std::uint64_t> run_indices() const;
  /// `metric`/`joint` of `controller` per run with a record, in run order (NaN where the run
  /// has no value: an invalid run or a non-finite metric).
  std::vector<double> metric(const std::string& controller, const std::string& metric,
                             int joint) const;
  /// The metric names of `controller` with the joints each has.
  std::vector<std::pair<std::string, std::vector<int>>> metric_names() const;
  /// `controller`'s status per run with a record, in run order ("invalid" for an invalid run).
  std::vector<std::string> statuses(const std::string& controller) const;
  /// The keys of the dimensions, in the campaign's order.
  std::vector<std::string> dimension_keys() const;
  /// Dimension `dimension`'s label and value per run with a record, in run order.
  DimensionColumn dimension_column(int dimension) const;
  /// The record of run i (for --only's comparison and the merge), or nullopt.
  std::optional<RunRecord> record(std::uint64_t run) const;
  /// A SHA-256 over every record in run order (not the timings): equal digests, equal records.
  std::string digest() const;

  /// Copies every record (and timing) of `shard` into this database, which must be of the same
  /// campaign; a run recorded in both must be equal. Returns the records added.
  std::uint64_t merge_from(const CampaignRecords& shard);
  /// A new database at `path` of the campaign `like` is of, without records (the merge's target).
  static CampaignRecords copy_campaign(const std::string& path, const CampaignRecords& like);

 private:
  CampaignRecords() = default;
  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace robosmc::app
