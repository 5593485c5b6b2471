#include "app/campaign/campaign_summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <span>
#include <ostream>
#include <set>

#include "app/output/table.hpp"
#include "robosmc/stats/ensemble.hpp"

namespace robosmc::app {
namespace {

namespace st = robosmc::stats;

// A bootstrap interval of fewer runs says little (the percentile bootstrap of n < 10 covers far
// less than its level): below this the mean is given without one.
constexpr std::size_t kMinRunsForInterval = 10;
// The numbers the statistics hold at once (256 KiB, and as much again sorted): metric columns are
// read and summarised together up to this many.
constexpr std::size_t kBatchValues = 32768;
using json = nlohmann::ordered_json;

// The metrics summarised, as (name in the records, joint, name in summary.json): the run's
// aggregates (docs/campaigns.md) and each joint's MAE.
struct KeyMetric {
  std::string metric;
  int joint;
  std::string name;
};

std::vector<KeyMetric> key_metrics(const CampaignRecords& records) {
  std::vector<KeyMetric> out;
  const auto names = records.metric_names();
  auto has = [&names](const std::string& m) {
    return std::any_of(names.begin(), names.end(), [&m](const auto& n) { return n.first == m; });
  };
  for (const char* m : {"rms_norm", "max_abs", "mae", "chattering", "control_energy", "saturation",
                        "mae_task", "settling_time"})
    if (has(m)) out.push_back({m, 0, m});
  for (const auto& [name, joints] : names)
    if (name == "mae")
      for (int j : joints)
        if (j > 0) out.push_back({"mae", j, "mae_" + std::to_string(j)});
  return out;
}

json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json interval(const st::Interval& i) {
  return json::array({number(i.low), number(i.high)});
}

json summary_json(const st::Summary& s) {
  return {{"count", s.count},           {"finite", s.finite},
          {"mean", number(s.mean)},     {"sd", number(s.sd)},
          {"median", number(s.median)}, {"p05", number(s.p05)},
          {"p95", number(s.p95)},       {"min", number(s.min)},
          {"max", number(s.max)},       {"mean_ci", interval(s.mean_ci)}};
}

json proportion_json(const st::Proportion& p) {
  return {{"successes", p.successes},
          {"trials", p.trials},
          {"share", number(p.share)},
          {"ci", interval(p.ci)}};
}

// A controller's outcome of a run, one byte each (statistics keep one per run and controller).
enum class Outcome : std::uint8_t { ok, bound_exceeded, diverged, nonfinite, error, invalid, other };
constexpr const char* kFailureKinds[] = {"diverged", "nonfinite", "bound_exceeded", "error"};

Outcome outcome_of(const std::string& status) {
  if (status == "ok") return Outcome::ok;
  if (status == "bound_exceeded") return Outcome::bound_exceeded;
  if (status == "diverged") return Outcome::diverged;
  if (status == "nonfinite") return Outcome::nonfinite;
  if (status == "error") return Outcome::error;
  if (status == "invalid") return Outcome::invalid;
  return Outcome::other;
}

const char* kind_of(Outcome o) {
  switch (o) {
    case Outcome::diverged: return "diverged";
    case Outcome::nonfinite: return "nonfinite";
    case Outcome::bound_exceeded: return "bound_exceeded";
    case Outcome::error: return "error";
    default: return "";
  }
}

// ok or bound_exceeded: a run that finished with valid metrics
bool finished(Outcome o) {
  return o == Outcome::ok || o == Outcome::bound_exceeded;
}

std::vector<double> subset(const std::vector<double>& v, const std::vector<std::size_t>& rows) {
  std::vector<double> out;
  out.reserve(rows.size());
  for (std::size_t r : rows) out.push_back(v[r]);
  return out;
}

// A controller's block over the runs `rows` (indices into the run-ordered vectors), its
// "metrics" still empty: the failures of those runs, and with `list_runs` the ids of the
// failed ones (the first 1000).
json failures_block(const std::vector<Outcome>& outcomes, const std::vector<std::size_t>& rows,
                    const std::vector<std::uint64_t>& run_ids, double level, bool list_runs) {
  std::map<std::string, std::size_t> counts;
  std::size_t trials = 0, failed = 0;
  json failed_runs = json::array();
  for (std::size_t r : rows) {
    const Outcome o = outcomes[r];
    if (o == Outcome::invalid) continue;  // the draw's scenario, not the controller
    ++trials;
    if (o != Outcome::ok) {
      ++failed;
      ++counts[kind_of(o)];
      if (list_runs && failed_runs.size() < 1000) failed_runs.push_back(run_ids[r]);
    }
  }
  json block;
  block["runs"] = trials;
  const st::Proportion share = st::wilson(failed, trials, level);
  json failures = {{"failed", failed},
                   {"runs", trials},
                   {"share", number(share.share)},
                   {"ci", interval(share.ci)}};
  for (const char* kind : kFailureKinds) failures[kind] = counts[kind];
  if (list_runs) {
    failures["run_ids"] = failed_runs;
    failures["run_ids_complete"] = failed_runs.size() == failed;
  }
  block["failures"] = failures;
  block["metrics"] = json::object();
  return block;
}

// The summaries of one metric's columns (one per controller, over the same runs), each as
// summary.json holds it. summarize_each: the columns share their bootstrap's draws.
std::vector<json> metric_summaries(const std::vector<std::vector<double>>& columns,
                                   const st::BootstrapOptions& opt) {
  const std::vector<std::span<const double>> spans(columns.begin(), columns.end());
  std::vector<json> out;
  for (st::Summary summary : st::summarize_each(spans, opt)) {
    if (summary.finite < kMinRunsForInterval) summary.mean_ci = {};  // too few to resample
    out.push_back(summary_json(summary));
  }
  return out;
}

// Groups of runs per value of a dimension: labels as they are, numbers in five quantile bins.
std::vector<std::pair<std::string, std::vector<std::size_t>>> groups(const DimensionColumn& d) {
  std::vector<std::pair<std::string, std::vector<std::size_t>>> out;
  if (d.labelled()) {
    for (const std::string& label : d.labels) out.push_back({label, {}});
    for (std::size_t r = 0; r < d.label.size(); ++r) out[d.label[r]].second.push_back(r);
    return out;
  }
  std::vector<double> finite;
  for (double v : d.value)
    if (std::isfinite(v)) finite.push_back(v);
  std::sort(finite.begin(), finite.end());
  if (finite.size() < 10) return out;  // too few draws to bin
  constexpr int bins = 5;
  std::vector<double> edges;
  for (int b = 0; b <= bins; ++b) edges.push_back(st::percentile_sorted(finite, 100.0 * b / bins));
  for (int b = 0; b < bins; ++b) {
    char label[96];
    std::snprintf(label, sizeof label, "[%.4g, %.4g%s", edges[b], edges[b + 1],
                  b + 1 == bins ? "]" : ")");
    out.push_back({label, {}});
  }
  for (std::size_t r = 0; r < d.value.size(); ++r) {
    if (!std::isfinite(d.value[r])) continue;
    int b = 0;
    while (b + 1 < bins && d.value[r] >= edges[b + 1]) ++b;
    out[b].second.push_back(r);
  }
  return out;
}

// compare_paired over the runs both finished, and a run only one of them finished counted as won
// by that one (a failure loses to any finished run; two failures tie). The CI of the mean
// difference stays over the pairs both finished. Invalid runs (the draw's scenario) are left out.
st::PairedComparison compare_with_failures(const std::vector<double>& a,
                                           const std::vector<double>& b,
                                           const std::vector<Outcome>& status_a,
                                           const std::vector<Outcome>& status_b,
                                           const st::BootstrapOptions& opt) {
  st::PairedComparison p = st::compare_paired(a, b, true, opt);
  std::size_t extra_a = 0, extra_b = 0, extra_ties = 0;
  for (std::size_t r = 0; r < a.size(); ++r) {
    if (status_a[r] == Outcome::invalid) continue;
    const bool fa = finished(status_a[r]), fb = finished(status_b[r]);
    if (fa && fb) continue;
    if (fa)
      ++extra_a;
    else if (fb)
      ++extra_b;
    else
      ++extra_ties;
  }
  p.a_better += extra_a;
  p.b_better += extra_b;
  p.ties += extra_ties;
  p.pairs += extra_a + extra_b + extra_ties;
  p.unpaired -= std::min(p.unpaired, extra_a + extra_b + extra_ties);
  // the share with ties as half a win, its Wilson interval from the (half-integer) count
  const double wins = static_cast<double>(p.a_better) + 0.5 * static_cast<double>(p.ties);
  p.a_wins = st::wilson(p.a_better, p.pairs, opt.level);
  if (p.pairs > 0) {
    p.a_wins.share = wins / static_cast<double>(p.pairs);
    p.a_wins.ci = st::wilson_interval(wins, static_cast<double>(p.pairs), opt.level);
  }
  return p;
}

std::string cell(const json& summary) {
  if (summary.is_null() || summary["mean"].is_null()) return "-";
  const auto& ci = summary["mean_ci"];
  if (ci[0].is_null()) {  // too few runs for an interval: 3 digits and the count
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g (%zu runs)", summary["mean"].get<double>(),
                  summary["finite"].get<std::size_t>());
    return buf;
  }
  return st::format_estimate(
      summary["mean"].get<double>(),
      {ci[0].is_null() ? NAN : ci[0].get<double>(), ci[1].is_null() ? NAN : ci[1].get<double>()});
}

st::Proportion proportion_of(const json& p) {
  st::Proportion out;
  out.successes = p.contains("failed") ? p["failed"] : p["successes"];
  out.trials = p.contains("runs") ? p["runs"] : p["trials"];
  out.share = p["share"].is_null() ? NAN : p["share"].get<double>();
  out.ci = {p["ci"][0].is_null() ? NAN : p["ci"][0].get<double>(),
            p["ci"][1].is_null() ? NAN : p["ci"][1].get<double>()};
  return out;
}

}  // namespace

json campaign_statistics(const CampaignRecords& records) {
  st::BootstrapOptions opt;
  opt.resamples = std::stoi(records.meta("bootstrap_resamples"));
  opt.level = std::stod(records.meta("confidence_level"));
  opt.seed = 1;
  const std::vector<std::string> controllers = records.controllers();
  const std::vector<KeyMetric> metrics = key_metrics(records);
  const std::vector<std::uint64_t> run_ids = records.run_indices();
  std::vector<std::size_t> all(run_ids.size());
  for (std::size_t r = 0; r < all.size(); ++r) all[r] = r;

  json doc;
  doc["campaign"] = {{"name", records.meta("name")},
                     {"file", records.meta("file")},
                     {"sha256", records.meta("sha256")},
                     {"scenario", records.meta("scenario_file")},
                     {"runs_planned", std::stoull(records.meta("runs"))},
                     {"records", run_ids.size()},
                     {"records_sha256", records.digest()},
                     {"error_bound", std::stod(records.meta("error_bound"))}};
  doc["statistics"] = {{"confidence_level", opt.level},
                       {"bootstrap_resamples", opt.resamples},
                       {"mean_ci", "percentile bootstrap of the mean over the finite runs"},
                       {"share_ci", "Wilson score interval"},
                       {"aggregates",
                        "joint 0 of a per-joint metric: max over joints (errors, "
                        "settling), sum (chattering), mean (saturation)"}};
  // one byte per run and controller: its outcome
  std::vector<std::vector<Outcome>> outcomes;
  for (const std::string& c : controllers) {
    std::vector<Outcome> o;
    o.reserve(run_ids.size());
    for (const std::string& status : records.statuses(c)) o.push_back(outcome_of(status));
    outcomes.push_back(std::move(o));
  }
  json invalid = json::array();
  if (!outcomes.empty())
    for (std::size_t r = 0; r < outcomes[0].size(); ++r)
      if (outcomes[0][r] == Outcome::invalid && invalid.size() < 1000) invalid.push_back(run_ids[r]);
  doc["invalid_runs"] = invalid;

  // the blocks, their metrics filled below
  json by_controller = json::object();
  for (std::size_t c = 0; c < controllers.size(); ++c) {
    by_controller[controllers[c]] = failures_block(outcomes[c], all, run_ids, opt.level, true);
    // counts over every run, failed ones too: what was injected and what the controller held
    json totals = json::object();
    for (const char* count :
         {"faults_injected", "invalid_samples", "input_not_finite", "output_not_finite", "samples",
          "guard_late_sample", "guard_input_out_of_range", "guard_sample_time_repeated",
          "guard_sample_time_backwards", "guard_sample_time_not_finite"}) {
      double sum = 0.0;
      for (double v : records.metric(controllers[c], count, 0))
        if (std::isfinite(v)) sum += v;
      totals[count] = static_cast<std::uint64_t>(sum);
    }
    by_controller[controllers[c]]["totals"] = totals;
  }
  struct Bins {
    std::size_t dims_index;  // in `dims`
    std::vector<std::vector<std::size_t>> rows;
  };
  std::vector<Bins> bins;
  json dims = json::array();
  const std::vector<std::string> keys = records.dimension_keys();
  for (std::size_t j = 0; j < keys.size(); ++j) {
    const auto g = groups(records.dimension_column(static_cast<int>(j)));
    if (g.size() < 2) continue;
    json d = {{"key", keys[j]}, {"values", json::array()}};
    Bins b{dims.size(), {}};
    for (const auto& [label, rows] : g) {
      json v = {{"label", label}, {"runs", rows.size()}, {"controllers", json::object()}};
      for (std::size_t c = 0; c < controllers.size(); ++c)
        v["controllers"][controllers[c]] =
            failures_block(outcomes[c], rows, run_ids, opt.level, false);
      d["values"].push_back(v);
      b.rows.push_back(rows);
    }
    dims.push_back(d);
    bins.push_back(std::move(b));
  }

  // the metrics a chunk at a time, every controller's column of each: as many as fit in
  // kBatchValues numbers, so a small campaign's columns share one bootstrap's draws and a large
  // one's memory stays bounded (a column is one number per run, never a run's time series)
  constexpr const char* kCompared[] = {"rms_norm", "max_abs", "control_energy", "chattering"};
  constexpr std::size_t kComparedCount = std::size(kCompared);
  const std::size_t n = controllers.size(), pair_count = n < 2 ? 0 : n * (n - 1) / 2;
  std::vector<std::optional<st::PairedComparison>> compared(pair_count * kComparedCount);
  const std::size_t chunk =
      std::max<std::size_t>(1, kBatchValues / std::max<std::size_t>(1, n * run_ids.size()));
  for (std::size_t first = 0; first < metrics.size(); first += chunk) {
    const std::size_t last = std::min(metrics.size(), first + chunk);
    std::vector<std::vector<double>> columns;  // [(k − first)·n + c]
    for (std::size_t k = first; k < last; ++k)
      for (std::size_t c = 0; c < n; ++c) {
        // a run that failed (diverged, non-finite, an error) stopped early or has no valid
        // metrics: its numbers are not the controller's, so they leave the distributions
        std::vector<double> v = records.metric(controllers[c], metrics[k].metric, metrics[k].joint);
        for (std::size_t r = 0; r < v.size(); ++r)
          if (!finished(outcomes[c][r])) v[r] = std::numeric_limits<double>::quiet_NaN();
        columns.push_back(std::move(v));
      }
    auto put = [&](const std::vector<json>& summaries, json& blocks) {
      for (std::size_t k = first; k < last; ++k)
        for (std::size_t c = 0; c < n; ++c)
          blocks[controllers[c]]["metrics"][metrics[k].name] = summaries[(k - first) * n + c];
    };
    put(metric_summaries(columns, opt), by_controller);
    for (const Bins& b : bins)
      for (std::size_t v = 0; v < b.rows.size(); ++v) {
        std::vector<std::vector<double>> part;
        for (const auto& column : columns) part.push_back(subset(column, b.rows[v]));
        put(metric_summaries(part, opt), dims[b.dims_index]["values"][v]["controllers"]);
      }
    for (std::size_t k = first; k < last; ++k) {
      const auto m = std::find(std::begin(kCompared), std::end(kCompared), metrics[k].name);
      if (m == std::end(kCompared)) continue;
      const std::size_t at = static_cast<std::size_t>(m - std::begin(kCompared));
      std::size_t pair = 0;
      for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b, ++pair)
          compared[pair * kComparedCount + at] =
              compare_with_failures(columns[(k - first) * n + a], columns[(k - first) * n + b],
                                    outcomes[a], outcomes[b], opt);
    }
  }
  doc["controllers"] = by_controller;
  doc["by_dimension"] = dims;

  json pairs = json::array();
  std::size_t pair = 0;
  for (std::size_t a = 0; a < controllers.size(); ++a)
    for (std::size_t b = a + 1; b < controllers.size(); ++b, ++pair)
      for (std::size_t m = 0; m < kComparedCount; ++m) {
        const auto& p = compared[pair * kComparedCount + m];
        if (!p) continue;
        pairs.push_back({{"a", controllers[a]},
                         {"b", controllers[b]},
                         {"metric", kCompared[m]},
                         {"pairs", p->pairs},
                         {"a_better", p->a_better},
                         {"ties", p->ties},
                         {"b_better", p->b_better},
                         {"unpaired", p->unpaired},
                         {"a_wins", proportion_json(p->a_wins)},
                         {"mean_difference_ci", interval(p->mean_difference_ci)}});
      }
  doc["comparisons"] = pairs;
  return doc;
}

void print_campaign_table(const json& s, std::ostream& out) {
  const json& c = s["campaign"];
  const int level =
      static_cast<int>(std::lround(100.0 * s["statistics"]["confidence_level"].get<double>()));
  out << "campaign " << c["name"].get<std::string>() << ": " << c["records"].get<std::size_t>()
      << " of " << c["runs_planned"].get<std::uint64_t>() << " runs recorded; mean [" << level
      << " % CI] over the runs that finished\n";
  // wide enough for "1.0288e-04 [1.0261e-04, 1.0317e-04]"; a longer cell still gets a space
  const Table table({{"controller", 22},
                     {"failed", 20, Align::right, " "},
                     {"rms|e| rad", 36, Align::right, " "},
                     {"max|e| rad", 36, Align::right, " "},
                     {"energy", 36, Align::right, " "},
                     {"sat share", 26, Align::right}});
  table.header(out);
  for (const auto& [name, block] : s["controllers"].items()) {
    const json& m = block["metrics"];
    auto get = [&m](const char* k) { return m.contains(k) ? cell(m[k]) : std::string("-"); };
    table.row(out, {name, st::format_share(proportion_of(block["failures"])), get("rms_norm"),
                    get("max_abs"), get("control_energy"), get("saturation")});
  }
  if (!s["comparisons"].empty()) {
    out << "paired by draw, rms|e|: the share of draws in which the first is lower (a failed run "
           "loses; summary.json has max|e|, energy and chattering too)\n";
    for (const json& p : s["comparisons"])
      if (p["metric"] == "rms_norm")
        out << "  " << p["a"].get<std::string>() << " vs " << p["b"].get<std::string>() << ": "
            << st::format_share(proportion_of(p["a_wins"])) << " of "
            << p["pairs"].get<std::size_t>() << "\n";
  }
  // per dimension value: failed runs and rms|e| per controller
  for (const json& d : s["by_dimension"]) {
    std::vector<Column> columns{{d["key"].get<std::string>(), 16}};
    for (const auto& [name, block] : s["controllers"].items())
      columns.push_back({name.substr(0, 15), 16, Align::right});
    const Table values_table(columns);
    out << "by " << d["key"].get<std::string>() << ": failed runs of all, then rms|e| rad (mean)\n";
    values_table.header(out);
    for (const char* what : {"failed", "rms"}) {
      for (const json& v : d["values"]) {
        std::vector<std::string> row{v["label"].get<std::string>().substr(0, 15)};
        for (const auto& [name, block] : v["controllers"].items()) {
          const json& f = block["failures"];
          if (std::string(what) == "failed") {
            row.push_back(std::to_string(f["failed"].get<std::size_t>()) + "/" +
                          std::to_string(f["runs"].get<std::size_t>()));
          } else {
            const json& m = block["metrics"]["rms_norm"];
            char buf[32];
            if (m["mean"].is_null())
              std::snprintf(buf, sizeof buf, "-");
            else
              std::snprintf(buf, sizeof buf, "%.3g", m["mean"].get<double>());
            row.push_back(buf);
          }
        }
        values_table.row(out, row);
      }
    }
  }
}

}  // namespace robosmc::app
