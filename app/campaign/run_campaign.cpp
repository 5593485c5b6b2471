#include "app/campaign/run_campaign.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/campaign/campaign_summary.hpp"
#include "app/campaign/mpi_runner.hpp"
#include "app/output/output_folder.hpp"
#include "app/output/replay.hpp"
#include "app/output/run_scenario.hpp"
#include "app/output/staged_folder.hpp"
#include "app/scenario/exit_status.hpp"

namespace robosmc::app {
namespace {

// whether `path` exists; one the file system refuses (a name too long, say) is bad input, not an
// exception of the standard library
bool path_exists(const std::string& path) {
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  if (ec) throw ScenarioError(path + ": " + ec.message());
  return exists;
}

using Clock = std::chrono::steady_clock;

double max_finite_or_nan(const Vector& v) {
  double m = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) return std::numeric_limits<double>::quiet_NaN();
    m = std::max(m, v[i]);
  }
  return m;
}

void add_joints(std::vector<MetricValue>& out, const char* name, const Vector& v,
                double aggregate) {
  out.push_back({name, 0, aggregate});
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back({name, static_cast<int>(i + 1), v[i]});
}

// The record of one controller's run: the metrics flattened (joint 0 = the run's aggregate:
// the largest joint for errors and settling, the sum for chattering, the mean for saturation)
// and the verdict.
ControllerRecord make_record(const std::string& controller, const RunResult& r,
                             Eigen::Index samples, double error_bound) {
  ControllerRecord out{controller, "ok", r.message, {}, 0.0};
  const Metrics& m = r.metrics;
  std::vector<MetricValue>& v = out.metrics;
  v.push_back({"rms_norm", 0, m.rms_norm});
  add_joints(v, "max_abs", m.max_abs, max_finite_or_nan(m.max_abs));
  add_joints(v, "mae", m.mae, max_finite_or_nan(m.mae));
  add_joints(v, "final_abs", m.final_abs, max_finite_or_nan(m.final_abs));
  add_joints(v, "settling_time", m.settling_time, max_finite_or_nan(m.settling_time));
  add_joints(v, "chattering", m.chattering, m.chattering.size() ? m.chattering.sum() : NAN);
  v.push_back({"control_energy", 0, m.control_energy});
  Vector saturation =
      r.saturated_samples.cast<double>() / std::max<double>(1.0, static_cast<double>(samples));
  add_joints(v, "saturation", saturation, saturation.size() ? saturation.mean() : NAN);
  if (m.mae_task) add_joints(v, "mae_task", *m.mae_task, m.mae_task->maxCoeff());
  v.push_back({"samples", 0, static_cast<double>(samples)});
  v.push_back({"invalid_samples", 0, static_cast<double>(m.invalid_samples)});
  v.push_back({"input_not_finite", 0, static_cast<double>(r.input_not_finite)});
  v.push_back({"output_not_finite", 0, static_cast<double>(r.output_not_finite)});
  v.push_back({"faults_injected", 0, static_cast<double>(r.faults_injected)});
  // the controller's guards (control/controller.hpp) that fired: guard_<status>, nonzero only
  for (Status s : {Status::late_sample, Status::input_out_of_range, Status::sample_time_repeated,
                   Status::sample_time_backwards, Status::sample_time_not_finite})
    if (const long n = r.status_counts[static_cast<std::size_t>(s)].count; n > 0)
      v.push_back({"guard_" + std::string(to_string(s)), 0, static_cast<double>(n)});
  if (r.status == RunStatus::diverged)
    out.status = "diverged";
  else if (m.invalid_samples > 0 || !std::isfinite(m.rms_norm))
    out.status = "nonfinite";
  else if (error_bound > 0.0 && !(max_finite_or_nan(m.max_abs) <= error_bound)) {
    out.status = "bound_exceeded";
    out.message = "max |e| = " + std::to_string(max_finite_or_nan(m.max_abs)) + " rad > bound " +
                  std::to_string(error_bound) + " rad";
  }
  return out;
}

RunRecord plan_record(const RunPlan& plan) {
  RunRecord r;
  r.run = plan.index;
  r.grid_point = plan.grid_point;
  r.draw = plan.draw;
  r.seed = plan.seed;
  r.parameters = plan.parameters;
  for (const auto& p : nlohmann::json::parse(plan.parameters)) {
    DimensionValue d{p.at("key"), p.value("label", ""), std::numeric_limits<double>::quiet_NaN()};
    const auto& by = p.at("by");
    if (by.is_number()) {
      d.value = by.get<double>();
    } else if (by.is_array() && !by.empty()) {
      double sum = 0.0;
      for (const auto& b : by) sum += b.get<double>();
      d.value = sum / static_cast<double>(by.size());
    }
    r.dimensions.push_back(d);
  }
  return r;
}

// Runs `runs` on `jobs` workers; the calling thread writes each finished record. The queue is
// bounded, so at most 2·jobs records wait in memory.
void execute(const Campaign& c, const Registry& registry, const std::vector<std::uint64_t>& runs,
             int jobs, CampaignRecords& records, const std::string& execution, Progress& progress,
             const std::string& replay_dir) {
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::condition_variable ready, room;
  std::deque<RunRecord> finished;
  std::exception_ptr failure;
  std::atomic<bool> stop{false};
  const std::size_t capacity = 2 * static_cast<std::size_t>(jobs);
  auto worker = [&] {
    const RunPlanner planner(c);
    for (std::size_t k; !stop && (k = next++) < runs.size();) {
      RunRecord record;
      try {
        record = run_one(c, registry, planner.plan(runs[k]), replay_dir);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
        ready.notify_all();
        return;
      }
      std::unique_lock lock(mutex);
      room.wait(lock, [&] { return finished.size() < capacity || stop; });
      finished.push_back(std::move(record));
      ready.notify_one();
    }
  };
  std::vector<std::thread> workers;
  for (int j = 0; j < jobs; ++j) workers.emplace_back(worker);
  try {
    for (std::size_t written = 0; written < runs.size();) {
      std::unique_lock lock(mutex);
      ready.wait(lock, [&] { return !finished.empty() || failure; });
      if (failure) break;
      RunRecord record = std::move(finished.front());
      finished.pop_front();
      room.notify_one();
      lock.unlock();
      records.write(record, execution);
      ++written;
      progress.advance();
    }
  } catch (...) {
    std::lock_guard lock(mutex);
    if (!failure) failure = std::current_exception();
  }
  stop = true;
  room.notify_all();
  for (auto& w : workers) w.join();
  if (failure) std::rethrow_exception(failure);
}

// `--only i`: the run alone, into its full output folder, compared with its record.
int run_only(const Campaign& c, const Registry& registry, const CampaignOptions& o,
             std::ostream& out, std::ostream& err) {
  const std::uint64_t i = *o.only;
  const RunPlan plan = plan_run(c, i);
  Scenario sc;
  try {
    sc = load_scenario_text(plan.scenario, c.scenario_file, registry, {{}, c.controllers});
  } catch (const ScenarioError& e) {
    err << "robosmc: run " << i << " is invalid: " << e.what() << '\n';
    return kExitFailure;
  }
  sc.file = c.file + " run " + std::to_string(i);
  // DIR/runs/i/ staged and replaced whole; DIR a campaign's, or one robosmc may write
  const std::string dir = o.out_dir + "/runs/" + std::to_string(i);
  const std::string db = o.out_dir + "/campaign.sqlite";
  std::optional<StagedFolder> staged;
  try {
    if (!path_exists(db)) check_output_target(o.out_dir);
    staged.emplace(dir);
  } catch (const ScenarioError& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitBadInput;
  }
  OutputFolder folder(staged->path(), sc);
  ScenarioRuns runs = run_controllers(sc, &folder, false, o.record);
  folder.summary()["campaign"] = {{"file", c.file},
                                  {"sha256", c.sha256},
                                  {"run", i},
                                  {"seed", plan.seed},
                                  {"parameters", nlohmann::json::parse(plan.parameters)}};
  folder.finish();
  staged->commit();
  if (!o.quiet) {
    print_summary_table(runs, out);
    out << "run " << i << " (seed " << plan.seed << ") in " << dir << "/\n";
  }
  if (!path_exists(db)) return kExitOk;
  const CampaignRecords records(db, CampaignRecords::Mode::read);
  if (records.meta("sha256") != c.sha256) return kExitOk;
  const std::optional<RunRecord> recorded = records.record(i);
  if (!recorded) {
    if (!o.quiet) out << "run " << i << " has no record in " << db << " yet\n";
    return kExitOk;
  }
  int differences = 0;
  for (std::size_t k = 0; k < runs.runs.size(); ++k) {
    const ControllerRun& run = runs.runs[k];
    ControllerRecord now = make_record(run.controller, run.result, run.samples, c.error_bound);
    const ControllerRecord* then = nullptr;
    for (const ControllerRecord& cr : recorded->controllers)
      if (cr.controller == run.controller) then = &cr;
    if (!then || then->status != now.status) {
      err << "robosmc: run " << i << ", " << run.controller << ": status " << now.status
          << ", recorded " << (then ? then->status : "nothing") << '\n';
      ++differences;
      continue;
    }
    for (const MetricValue& m : now.metrics)
      for (const MetricValue& r : then->metrics)
        if (r.metric == m.metric && r.joint == m.joint &&
            std::memcmp(&r.value, &m.value, sizeof(double)) != 0 &&
            !(std::isnan(r.value) && std::isnan(m.value))) {
          err << "robosmc: run " << i << ", " << run.controller << ": " << m.metric << "["
              << m.joint << "] = " << m.value << ", recorded " << r.value << '\n';
          ++differences;
        }
  }
  if (differences) return kExitFailure;
  if (!o.quiet) out << "run " << i << ": the same metrics as its record, bit for bit\n";
  return kExitOk;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  auto whole = [](const std::string& s, std::uint64_t& v) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 12)
      return false;
    v = std::stoull(s);
    return true;
  };
  Shard s;
  if (slash == std::string::npos || !whole(text.substr(0, slash), s.index) ||
      !whole(text.substr(slash + 1), s.count))
    throw ScenarioError("--shard " + text + ": expected i/N, e.g. 0/4");
  if (s.count == 0 || s.index >= s.count)
    throw ScenarioError("--shard " + text + ": expected 0 <= i < N (shards are numbered from 0)");
  return s;
}

RunRecord run_one(const Campaign& c, const Registry& registry, const RunPlan& plan,
                  const std::string& replay_dir) {
  RunRecord record = plan_record(plan);
  Scenario sc;
  const auto load_start = Clock::now();
  try {
    sc = load_scenario_text(plan.scenario, c.scenario_file, registry, {{}, c.controllers});
  } catch (const ScenarioError& e) {
    record.status = "invalid";
    record.message = e.what();
    return record;
  }
  record.load_seconds = std::chrono::duration<double>(Clock::now() - load_start).count();
  for (auto& [name, controller] : sc.controllers) {
    const auto start = Clock::now();
    try {
      std::optional<ReplayRecorder> recorder;
      if (!replay_dir.empty()) recorder.emplace(replay_header(sc, name));
      const RunResult r = sc.simulator.run(*controller, recorder ? &*recorder : nullptr);
      ControllerRecord cr = make_record(name, r, r.log.data.rows(), c.error_bound);
      cr.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      if (recorder && cr.status != "ok") {  // a failed run: its replay file, for debugging
        const std::string file = "run" + std::to_string(plan.index) + "_" + name + ".replay";
        std::filesystem::create_directories(replay_dir);
        write_file_atomic(replay_dir + "/" + file, recorder->file_bytes());
        cr.message += std::string(cr.message.empty() ? "" : "; ") + "replay: replays/" + file;
      }
      record.controllers.push_back(std::move(cr));
    } catch (const std::exception& e) {
      record.controllers.push_back({name, "error", e.what(), {}, 0.0});
    }
  }
  return record;
}

CheckedCampaign check_campaign(const Registry& registry, const CampaignOptions& o) {
  CheckedCampaign out;
  if (!o.shard.empty()) out.shard = parse_shard(o.shard);
  out.campaign = load_campaign(o.file, registry, o.draws);
  if (o.jobs < 1) throw ScenarioError("--jobs " + std::to_string(o.jobs) + ": expected at least 1");
  if (o.only && *o.only >= out.campaign.runs())
    throw ScenarioError("--only " + std::to_string(*o.only) + ": the campaign has runs 0 to " +
                        std::to_string(out.campaign.runs() - 1));
  if (o.out_dir.empty()) throw ScenarioError("--out: expected a folder");
  return out;
}

namespace {
// absent, or a folder holding nothing but robosmc's marker
bool empty_but_the_marker(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return true;
  if (!fs::is_directory(dir, ec)) return false;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != kOutputMarker) return false;
  return !ec;
}
}  // namespace

CampaignRecords open_campaign_records(const CampaignOptions& o, const Campaign& c) {
  const std::string db = o.out_dir + "/campaign.sqlite";
  if (!o.resume && path_exists(db))
    throw RecordsError(db + ": exists already (resume it with --resume, or choose another --out)");
  if (o.resume && !path_exists(db))
    throw RecordsError(db + ": nothing to resume (no campaign database here)");
  if (!o.resume && !empty_but_the_marker(o.out_dir))
    throw ScenarioError("output folder " + o.out_dir +
                        ": is not empty; a campaign starts in a new or an empty folder "
                        "(--resume continues one)");
  std::filesystem::create_directories(o.out_dir);
  if (!path_exists(o.out_dir + "/" + kOutputMarker))  // robosmc wrote it
    std::ofstream(o.out_dir + "/" + kOutputMarker) << "robosmc campaign folder\n";
  const auto mode = o.resume ? CampaignRecords::Mode::resume : CampaignRecords::Mode::create;
  return CampaignRecords(db, mode, &c);
}

std::vector<std::uint64_t> runs_to_do(const Campaign& c, const std::vector<bool>& done,
                                      const std::optional<Shard>& shard) {
  std::vector<std::uint64_t> out;
  for (std::uint64_t i = 0; i < c.runs(); ++i)
    if ((!shard || i % shard->count == shard->index) && !done[i]) out.push_back(i);
  return out;
}

Progress campaign_progress(std::uint64_t runs, bool quiet, std::ostream& err) {
  return Progress(runs,
                  quiet                    ? Progress::Style::none
                  : isatty(fileno(stderr)) ? Progress::Style::bar
                                           : Progress::Style::lines,
                  err);
}

void finish_campaign(const CampaignRecords& records, const CampaignOptions& o, std::ostream& out) {
  const nlohmann::ordered_json summary = campaign_statistics(records);
  write_file_atomic(o.out_dir + "/summary.json", summary.dump(2) + "\n");
  if (!o.quiet) {
    print_campaign_table(summary, out);
    out << "records in " << o.out_dir << "/campaign.sqlite, statistics in " << o.out_dir
        << "/summary.json\n";
  }
}

int run_campaign(const Registry& registry, const CampaignOptions& o, std::ostream& out,
                 std::ostream& err) {
  if (mpi_launch().size > 1) return run_campaign_mpi(registry, o, out, err);
  CheckedCampaign checked;
  try {
    checked = check_campaign(registry, o);
  } catch (const ScenarioError& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitBadInput;
  }
  const Campaign& c = checked.campaign;
  if (o.only) return run_only(c, registry, o, out, err);

  std::optional<CampaignRecords> records;
  try {
    records.emplace(open_campaign_records(o, c));
  } catch (const std::exception& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitBadInput;
  }
  const std::vector<std::uint64_t> runs = runs_to_do(c, records->done(), checked.shard);
  Progress progress = campaign_progress(runs.size(), o.quiet, err);
  try {
    const std::string execution = records->begin_execution(o.jobs);
    execute(c, registry, runs, o.jobs, *records, execution, progress,
            o.record ? o.out_dir + "/replays" : std::string());
    progress.finish();
    finish_campaign(*records, o, out);
  } catch (const std::exception& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitFailure;
  }
  return kExitOk;
}

int merge_campaign(const std::string& out_dir, const std::vector<std::string>& shards, bool quiet,
                   std::ostream& out, std::ostream& err) {
  try {
    if (shards.empty()) throw RecordsError("campaign merge: expected shard folders to merge");
    const std::string db = out_dir + "/campaign.sqlite";
    if (path_exists(db)) throw RecordsError(db + ": exists already (merge into a new folder)");
    std::vector<CampaignRecords> inputs;
    for (const std::string& s : shards)
      inputs.emplace_back(s + "/campaign.sqlite", CampaignRecords::Mode::read);
    for (const CampaignRecords& in : inputs)
      if (in.meta("sha256") != inputs.front().meta("sha256") ||
          in.meta("runs") != inputs.front().meta("runs"))
        throw RecordsError("campaign merge: the shards are of different campaigns (or --draws)");
    std::filesystem::create_directories(out_dir);
    CampaignRecords merged = CampaignRecords::copy_campaign(db, inputs.front());
    std::uint64_t added = 0;
    for (const CampaignRecords& in : inputs) added += merged.merge_from(in);
    const nlohmann::ordered_json summary = campaign_statistics(merged);
    write_file_atomic(out_dir + "/summary.json", summary.dump(2) + "\n");
    if (!quiet) {
      print_campaign_table(summary, out);
      out << added << " records from " << shards.size() << " shards in " << db << "\n";
    }
  } catch (const std::exception& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace robosmc::app
