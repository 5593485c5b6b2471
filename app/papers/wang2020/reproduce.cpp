// `robosmc reproduce wang2020`: the SISO comparison of §4.1 and Table 2 of §4.2, with the paper's
// numbers beside ours, verdicts, the memory comparison and the chattering / saturation table;
// the sensitivity of Table 2 to q(0), and Table 2 over an ensemble of q(0) draws (section (f));
// then the ensembles beyond the paper, sections (g) and (h) (beyond_the_paper.cpp).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/output/output_folder.hpp"
#include "app/output/run_scenario.hpp"
#include "app/output/table.hpp"
#include "app/papers/catalog.hpp"
#include "app/papers/wang2020/table2.hpp"
#include "app/papers/wang2020/wang2020.hpp"
#include "app/scenario/bundled_data.hpp"
#include "app/scenario/exit_status.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/yaml_node.hpp"
#include "robosmc/stats/ensemble.hpp"

namespace robosmc::app {
namespace {

using wang2020::kOrder;
using wang2020::kPi;
using wang2020::kRowNames;
using wang2020::kShort;
using wang2020::kTable2;
using wang2020::row_values;

// NaN for a value summary.json holds as null (not finite)
double finite_or_nan(double v) { return std::isfinite(v) ? v : std::nan(""); }

// entry i of a per-joint metric; NaN when not finite or absent
double entry(const Vector& v, std::size_t i) {
  const auto k = static_cast<Eigen::Index>(i);
  return k < v.size() ? finite_or_nan(v[k]) : std::nan("");
}

// one Table 2 row of a run: joints in degrees, task axes in mm
double table_value(const Metrics& m, int row) {
  if (row < 7) return entry(m.mae, static_cast<std::size_t>(row)) * 180.0 / kPi;
  if (!m.mae_task) return std::nan("");
  return finite_or_nan((*m.mae_task)[row - 7]) * 1e3;
}

// does v (in kOrder) increase strictly left to right?
bool ordered(const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i - 1] < v[i])) return false;
  return true;
}

// Table 2 as run entries' "paper" (rad, m), so the metrics figure marks it beside our bars
void annotate_table2(nlohmann::json& summary) {
  for (auto& r : summary["runs"]) {
    const std::string name = r["controller"];
    for (std::size_t c = 0; c < kOrder.size(); ++c) {
      if (name != kOrder[c] && name != kOrder[c] + "_euler" && name != kOrder[c] + "_paper_model")
        continue;
      nlohmann::json joints = nlohmann::json::array(), task = nlohmann::json::array();
      for (int row = 0; row < 7; ++row) joints.push_back(kTable2[row][c] * kPi / 180.0);
      for (int row = 7; row < 10; ++row) task.push_back(kTable2[row][c] * 1e-3);
      r["paper"] = {{"mae", joints},
                    {"mae_task", task},
                    {"source", "Table 2 (experiment on the paper's own 7-DOF arm, not this plant)"}};
    }
  }
}

int run(const std::string& scenario, const std::string& out_dir,
        const std::vector<std::string>& overrides, std::ostream& err, ScenarioRuns& runs,
        std::function<void(nlohmann::json&)> annotate = {}) {
  RunOptions o;
  o.scenario = scenario;
  o.overrides = overrides;
  o.out_dir = out_dir;
  o.quiet = true;
  o.annotate = std::move(annotate);
  std::ostringstream sink;
  return run_scenario(registry(), o, sink, err, &runs);
}

void siso_section(const ScenarioRuns& s, std::ostream& out) {
  out << "(a) SISO axis, Wang 2020 §4.1 (m = 6.7, c = 2400, d = 10 sin 10t, regulator; h = 1 ms\n"
         "    STAND-IN; SPO eps0 = 1e-3, g1 = 1, g2 = 400 STAND-INS). Paper's claim: FFOTSMCSPO has\n"
         "    the smallest error (Figure 3, no numbers published).\n";
  const Table table(
      {{"controller", 14}, {"status", 11}, {"MAE [rad]", 0, Align::left, "   "}, {"max|e| [rad]"}},
      "      ");
  for (const std::string suffix : {"", "_euler"}) {
    out << (suffix.empty() ? "    exact SPO, quadratic feed (working discretization):\n"
                           : "    explicit-Euler SPO, held measurement (literal discretization):\n");
    table.header(out);
    std::string best;
    double best_mae = INFINITY;
    for (const auto& c : kOrder) {
      const RunResult* r = s.find(c + suffix);
      if (!r) continue;
      const double mae = entry(r->metrics.mae, 0);
      table.row(out, {c, std::string(to_string(r->status)), format_scientific(mae, 4),
                      format_scientific(entry(r->metrics.max_abs, 0), 4)});
      if (mae < best_mae) {
        best_mae = mae;
        best = c;
      }
    }
    out << "      verdict: " << (best == "FFOTSMCSPO" ? "HOLDS" : "DOES NOT HOLD")
        << " (smallest MAE: " << best << ")\n";
  }
}

void table2_section(const ScenarioRuns& s, const std::string& suffix, const std::string& title,
                    std::ostream& out) {
  out << title << '\n';
  // the controllers' names over their two columns, then ours | paper per controller
  std::vector<Column> names = {{"row", 9}}, columns = {{"", 9}};
  for (const auto& c : kOrder) {
    names.push_back({c, 22});
    columns.push_back({"ours", 10});
    columns.push_back({"paper", 12});
  }
  names.push_back({"ordering FFOT<FOT<TSMC<FOSMC<SMC"});
  columns.push_back({""});
  Table(names, "      ").header(out);
  const Table table(columns, "      ");
  table.header(out);
  int holds = 0;
  for (int row = 0; row < 10; ++row) {
    std::vector<double> ours;
    std::vector<std::string> cells = {kRowNames[row]};
    for (std::size_t c = 0; c < kOrder.size(); ++c) {
      const RunResult* r = s.find(kOrder[c] + suffix);
      const double v = r ? table_value(r->metrics, row) : std::nan("");
      ours.push_back(v);
      cells.push_back(format_general(v, 4));
      cells.push_back(format_fixed(kTable2[row][c], 5));
    }
    const bool ok = ordered(ours);
    holds += ok;
    cells.push_back(ok ? "holds" : "does not hold");
    table.row(out, cells);
  }
  out << "      ordering claim holds on " << holds << " of 10 rows";
  for (const auto& c : kOrder) {
    const RunResult* r = s.find(c + suffix);
    if (r && r->status != RunStatus::ok) out << "; " << c << " " << to_string(r->status);
  }
  out << "\n      (joints: MAE in degrees; X/Y/Z: end-effector MAE in mm)\n";
}

void memory_section(const ScenarioRuns& s, std::ostream& out) {
  out << "(c) FFOTSMCSPO: the paper's 50-term operators vs full and fast (SOE) memory, MAE "
         "[deg / mm]\n";
  std::vector<Column> columns = {{"memory", 9}};
  for (const char* row : kRowNames) columns.push_back({row, 9});
  const Table table(columns, "      ");
  table.header(out);
  for (const std::string m : {"", "_full", "_fast"}) {
    const RunResult* r = s.find("FFOTSMCSPO" + m);
    if (!r) continue;
    std::vector<std::string> cells = {m.empty() ? "window50" : m.substr(1)};
    for (int row = 0; row < 10; ++row)
      cells.push_back(format_fixed(table_value(r->metrics, row), 4));
    table.row(out, cells);
  }
}

void chatter_section(const ScenarioRuns& s, std::ostream& out) {
  out << "(d) chattering index (total variation of tau per second, N m/s) / share of samples at the\n"
         "    torque limit (%), per joint\n";
  for (const auto& [name, r, samples] : s.runs) {
    // the name, then per joint chattering / saturated share
    std::vector<Column> columns = {{"", 23, Align::left, " "}};
    std::vector<std::string> cells = {name};
    const double n = std::max(1.0, static_cast<double>(samples));
    for (Eigen::Index j = 0; j < r.saturated_samples.size(); ++j) {
      columns.push_back({"", 8, Align::right, "/"});
      columns.push_back({"", 5});
      cells.push_back(format_fixed(entry(r.metrics.chattering, static_cast<std::size_t>(j)), 0));
      cells.push_back(format_fixed(100.0 * r.saturated_samples[j] / n, 1));
    }
    Table(columns, "      ").row(out, cells);
  }
}

// ---- (e) sensitivity: the same runs under perturbations far below anything physical -----------

constexpr int kPerturbations = 5;       // K perturbed runs beside the unperturbed one
constexpr double kDelta = 1e-12;        // [rad] run k starts at q(0) + k δ on every joint
constexpr int kMetrics = 11;            // the ten Table 2 rows and rms_norm
using MetricRow = std::array<double, kMetrics>;

MetricRow metric_row(const Metrics& m) {
  MetricRow v{};
  for (int row = 0; row < 10; ++row) v[static_cast<std::size_t>(row)] = table_value(m, row);
  v[10] = finite_or_nan(m.rms_norm);
  return v;
}

// per controller name: run 0 unperturbed (the table's own run), runs 1..K perturbed
using Perturbed = std::map<std::string, std::vector<MetricRow>>;

int perturbed_runs(const std::string& scenario, const ScenarioRuns& arm,
                   const std::vector<std::string>& names, std::ostream& err, Perturbed& ens) {
  for (const auto& name : names) {
    const RunResult* r = arm.find(name);
    if (!r) {
      err << "sensitivity: no run " << name << '\n';
      return kExitFailure;
    }
    ens[name] = {metric_row(r->metrics)};
  }
  const YamlNode root(YAML::LoadFile(scenario), "", scenario);
  const Vector q0 = root.child("initial_state").vector("q", 7);
  for (int k = 1; k <= kPerturbations; ++k) {
    std::string q = "initial_state.q=[";
    for (Eigen::Index j = 0; j < q0.size(); ++j)
      q += (j ? ", " : "") + format_general(q0[j] + kDelta * k, 17);
    LoadOptions o;
    o.overrides = {q + "]"};
    o.controllers = names;
    Scenario sc;
    try {
      sc = load_scenario(scenario, registry(), o);
    } catch (const ScenarioError& e) {
      err << e.what() << '\n';
      return kExitBadInput;
    }
    for (const ControllerRun& run : run_controllers(sc, nullptr, false).runs)  // metrics only
      ens[run.controller].push_back(metric_row(run.result.metrics));
  }
  return kExitOk;
}

void sensitivity_section(const Perturbed& ens, const std::string& suffix, const std::string& title,
                         std::ostream& out, std::ostream& csv) {
  const std::size_t runs = ens.at(kOrder[0] + suffix).size();
  out << title << '\n';
  // the controllers' names over their two columns: min..max and (max - min) / mean
  std::vector<Column> names = {{"row", 9}}, columns = {{"", 9}};
  for (const auto& c : kOrder) {
    names.push_back({c, 26});
    columns.push_back({"", 20, Align::left, " "});
    columns.push_back({"", 3, Align::right, "% "});
  }
  names.push_back({"ordering holds"});
  columns.push_back({""});
  Table(names, "      ").header(out);
  const Table table(columns, "      ");
  std::vector<int> rows_held(runs, 0);
  for (int row = 0; row < kMetrics; ++row) {
    const auto i = static_cast<std::size_t>(row);
    std::vector<std::string> cells = {row < 10 ? kRowNames[row] : "rms_norm"};
    for (const auto& c : kOrder) {
      double lo = INFINITY, hi = -INFINITY, sum = 0.0;
      for (const auto& v : ens.at(c + suffix)) {
        lo = std::min(lo, v[i]);
        hi = std::max(hi, v[i]);
        sum += v[i];
      }
      cells.push_back(format_general(lo, 4) + ".." + format_general(hi, 4));
      cells.push_back(format_fixed(100.0 * (hi - lo) / (sum / static_cast<double>(runs)), 0));
    }
    std::string held_in;
    if (row < 10) {
      int held = 0;
      for (std::size_t k = 0; k < runs; ++k) {
        std::vector<double> v;
        for (const auto& c : kOrder) v.push_back(ens.at(c + suffix)[k][i]);
        const bool ok = ordered(v);
        held += ok;
        rows_held[k] += ok;
      }
      held_in = std::to_string(held) + " of " + std::to_string(runs) + " runs";
    }
    cells.push_back(held_in);
    table.row(out, cells);
  }
  const auto [fewest, most] = std::minmax_element(rows_held.begin(), rows_held.end());
  out << "      ordering claim holds on " << *fewest << ".." << *most << " of 10 rows over the "
      << runs << " runs\n";
  for (const auto& c : kOrder)
    for (std::size_t k = 0; k < runs; ++k) {
      csv << c + suffix << ',' << k;
      for (double v : ens.at(c + suffix)[k]) csv << ',' << format_general(v, 17);
      csv << '\n';
    }
}

int sensitivity(const std::string& scenario, const ScenarioRuns& arm, const std::string& out_dir,
                std::ostream& out, std::ostream& err) {
  std::vector<std::string> names;
  for (const std::string suffix : {"", "_paper_model"})
    for (const auto& c : kOrder) names.push_back(c + suffix);
  Perturbed ens;
  if (int st = perturbed_runs(scenario, arm, names, err, ens)) return st;
  out << "(e) sensitivity of Table 2: the same runs with q(0) offset by k * "
      << format_general(kDelta, 6)
      << " rad on every joint, k = 1.." << kPerturbations << ";\n"
         "    min..max of each MAE [deg / mm] (rms_norm [rad]) over the unperturbed and the "
      << kPerturbations << " perturbed runs, and (max - min) / mean\n";
  std::ostringstream csv;
  csv << "controller,k,mae_deg_1,mae_deg_2,mae_deg_3,mae_deg_4,mae_deg_5,mae_deg_6,mae_deg_7,"
         "mae_mm_x,mae_mm_y,mae_mm_z,rms_norm_rad\n";
  sensitivity_section(ens, "", "    identified diagonal model, exact SPO:", out, csv);
  sensitivity_section(ens, "_paper_model", "    the paper's M_o, C_o, exact SPO:", out, csv);
  write_file_atomic(out_dir + "/panda_7dof_sensitivity.csv", csv.str());
  return kExitOk;
}

// ---- (f) Table 2 over an ensemble: the claims draw by draw -------------------------------------

}  // namespace

int ensemble_wang2020(const EnsembleOptions& options, std::ostream& out, std::ostream& err,
                      nlohmann::json* record) {
  out << "(f) Table 2 over an ensemble (" << options.campaign_file
      << "): identified diagonal\n"
         "    model, exact SPO; each cell the mean [95 % CI] of the MAE [deg / mm] over the draws "
         "(bootstrap of the mean)\n";
  int status = kExitOk;
  const std::optional<Ensemble> ens = run_ensemble(options, "    ", out, err, status);
  if (!ens) return status;
  const Ensemble& e = *ens;
  const std::size_t draws = e.draws();

  // the cells first: each column as wide as its widest cell (a mean [CI] prints as many digits
  // as its interval supports, so the widths are not known before)
  std::vector<std::vector<std::string>> table;
  nlohmann::json rows_json = nlohmann::json::array();
  std::vector<std::vector<std::vector<double>>> values;
  for (int row = 0; row < 10; ++row) {
    values.push_back(row_values(e, row));
    std::vector<std::string> cells = {kRowNames[row]};
    nlohmann::json row_json = {{"row", kRowNames[row]},
                               {"unit", row < 7 ? "deg" : "mm"},
                               {"controllers", nlohmann::json::object()}};
    for (std::size_t c = 0; c < kOrder.size(); ++c) {
      cells.push_back(e.estimate(values.back()[c]));
      cells.push_back(format_fixed(kTable2[row][c], 5));
      const stats::Summary s = stats::summarize(values.back()[c], e.bootstrap);
      row_json["controllers"][kOrder[c]] = {
          {"mean", std::isfinite(s.mean) ? nlohmann::json(s.mean) : nlohmann::json(nullptr)},
          {"mean_ci", interval_json(s.mean_ci)},
          {"finite", s.finite},
          {"paper", kTable2[row][c]}};
    }
    table.push_back(cells);
    rows_json.push_back(row_json);
  }
  std::vector<std::size_t> width(1 + 2 * kOrder.size(), 0);
  for (const auto& cells : table)
    for (std::size_t i = 0; i < cells.size(); ++i) width[i] = std::max(width[i], cells[i].size());
  std::vector<Column> names = {{"row", 9}}, columns = {{"", 9}};
  for (std::size_t c = 0; c < kOrder.size(); ++c) {
    const std::size_t ours = std::max<std::size_t>(width[1 + 2 * c], 4) + 2, paper = 9;
    names.push_back({kOrder[c], ours + paper});
    columns.push_back({"ours", ours});
    columns.push_back({"paper", paper});
  }
  Table(names, "    ").header(out);
  const Table means(columns, "    ");
  means.header(out);
  for (const auto& cells : table) means.row(out, cells);

  out << "    claims per row, as the share of the " << draws
      << " draws in which each holds [Wilson 95 % CI]; the pairs\n"
         "    (A<B) paired by draw: the share of draws in which A has the lower MAE (a tie counts "
         "half)\n";
  std::vector<Column> claim_columns = {
      {"row", 9}, {"ordering FFOT<FOT<TSMC<FOSMC<SMC", 0}, {"FFOTSMCSPO lowest", 0}};
  for (std::size_t c = 0; c + 1 < kOrder.size(); ++c)
    claim_columns.push_back({std::string(kShort[c]) + "<" + kShort[c + 1], 0});
  std::vector<std::vector<std::string>> claim_rows;
  nlohmann::json claims_json = nlohmann::json::array(), pairs_json = nlohmann::json::array();
  std::vector<DrawVerdicts> ordered_rows;
  std::string chain;
  for (std::size_t c = 0; c < kOrder.size(); ++c) chain += (c ? " < " : "") + kOrder[c];
  for (int row = 0; row < 10; ++row) {
    const auto& v = values[static_cast<std::size_t>(row)];
    ordered_rows.push_back(ordered_in_draws(v));
    const stats::Proportion ordered = verdict_share(ordered_rows.back(), e.bootstrap.level);
    const stats::Proportion lowest = verdict_share(lowest_in_draws(v), e.bootstrap.level);
    auto cell = [](const stats::Proportion& p) {
      return "holds in " + stats::format_share(p) + " (" + std::to_string(p.successes) + "/" +
             std::to_string(p.trials) + ")";
    };
    std::vector<std::string> cells = {kRowNames[row], cell(ordered), cell(lowest)};
    const std::string row_name = std::string("Table 2 row ") + kRowNames[row];
    claims_json.push_back(claim_json(row_name + ": " + chain + " (MAE)", ordered));
    claims_json.push_back(claim_json(row_name + ": FFOTSMCSPO has the lowest MAE", lowest));
    for (std::size_t c = 0; c + 1 < kOrder.size(); ++c) {
      const stats::PairedComparison p = stats::compare_paired(v[c], v[c + 1], true, e.bootstrap);
      cells.push_back(stats::format_share(p.a_wins));
      pairs_json.push_back({{"row", kRowNames[row]},
                            {"a", kOrder[c]},
                            {"b", kOrder[c + 1]},
                            {"metric", row < 7 ? "mae [deg]" : "mae_task [mm]"},
                            {"pairs", p.pairs},
                            {"a_better", p.a_better},
                            {"ties", p.ties},
                            {"a_wins", finite_or_nan(p.a_wins.share)},
                            {"a_wins_ci", interval_json(p.a_wins.ci)},
                            {"mean_difference_ci", interval_json(p.mean_difference_ci)}});
    }
    claim_rows.push_back(cells);
  }
  for (std::size_t i = 1; i < claim_columns.size(); ++i) {  // as wide as the widest cell
    claim_columns[i].width = claim_columns[i].header.size() + 2;
    for (const auto& r : claim_rows)
      claim_columns[i].width = std::max(claim_columns[i].width, r[i].size() + 2);
  }
  const Table claims(claim_columns, "    ");
  claims.header(out);
  for (const auto& r : claim_rows) claims.row(out, r);
  const stats::Proportion every_row = verdict_share(all_in_draws(ordered_rows), e.bootstrap.level);
  int fewest = 10, most = 0;
  for (std::size_t d = 0; d < draws; ++d) {
    int held = 0;
    for (const auto& r : ordered_rows) held += d < r.size() && r[d];
    fewest = std::min(fewest, held);
    most = std::max(most, held);
  }
  out << "    ordering claim on all 10 rows: " << holds_in(every_row)
      << "; rows on which it holds, per draw: " << fewest << ".." << most << '\n';
  claims_json.push_back(claim_json("Table 2: " + chain + " on all 10 rows (MAE)", every_row));
  if (record) {
    *record = e.json();
    (*record)["table2"] = rows_json;
    (*record)["claims"] = claims_json;
    (*record)["comparisons"] = pairs_json;
  }
  return kExitOk;
}

int reproduce_wang2020(const ReproduceOptions& options, std::ostream& out, std::ostream& err) {
  const std::string& out_dir = options.out_dir;
  const std::string dir = bundled_path("scenarios/wang2020");
  ScenarioRuns siso, arm;
  if (int st = reproduce_wang2020_identification(dir + "/panda_identification.yaml",
                                                 dir + "/panda_identification_multisine.yaml",
                                                 out_dir + "/panda_identification",
                                                 options.overrides, out, err))
    return st;
  out << '\n';
  if (int st = run(dir + "/siso_axis.yaml", out_dir + "/siso_axis", options.overrides, err, siso)) return st;
  siso_section(siso, out);
  out << '\n';
  const auto start = std::chrono::steady_clock::now();
  if (int st = run(dir + "/panda_7dof.yaml", out_dir + "/panda_7dof", options.overrides, err, arm,
                   annotate_table2))
    return st;
  const double arm_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out << "(b) Table 2, Wang 2020 §4.2, on the Panda plant (MuJoCo), h = 2 ms, 37.5 s, paper's "
         "gains\n"
         "    (STAND-INS: robot, trajectory, beta_7 = 0.9, SPO eps0/g1/g2; see docs/wang2020.md);\n"
         "    the one run of each controller (section (f) states the claims over an ensemble)\n";
  table2_section(arm, "", "    identified diagonal model (section (0)), exact SPO:", out);
  table2_section(arm, "_paper_model", "    the paper's M_o, C_o, exact SPO:", out);
  table2_section(arm, "_euler", "    identified model, literal explicit-Euler SPO:", out);
  table2_section(arm, "_ff",
                 "    NOT IN THE PAPER: the same gains with the model's feed-forward, tau = M(q) eta "
                 "ubar + h(q, qdot) (the plant's own model), exact SPO:",
                 out);
  table2_section(arm, "_bl",
                 "    NOT IN THE PAPER: the paper's law (14) with a bandwidth-limited SPO, its layer "
                 "poles at Nyquist/4 = 393 rad/s (eta = 11.44, g1 = 1.178, g2 = 462.6):",
                 out);
  out << '\n';
  memory_section(arm, out);
  out << '\n';
  chatter_section(arm, out);
  out << '\n';
  if (int st = sensitivity(dir + "/panda_7dof.yaml", arm, out_dir, out, err)) return st;
  out << '\n';

  // one draw = the campaign's five controllers; the run above had every controller of the file
  const double seconds_per_draw =
      arm.runs.empty() ? std::numeric_limits<double>::quiet_NaN()
                       : arm_seconds / static_cast<double>(arm.runs.size()) *
                             static_cast<double>(kOrder.size());
  if (int status = reproduce_ensemble("wang2020",
                                      "scenarios/campaigns/wang2020_table2_ensemble.yaml", options,
                                      seconds_per_draw, "panda_7dof", ensemble_wang2020, out, err))
    return status;
  out << '\n';
  if (int status = reproduce_further_ensemble(
          "wang2020", "scenarios/campaigns/wang2020_coupling.yaml", options, seconds_per_draw,
          "panda_7dof", "ensemble_coupling", coupling_wang2020, out, err))
    return status;
  out << '\n';
  if (int status = reproduce_further_ensemble(
          "wang2020", "scenarios/campaigns/wang2020_feedforward_ensemble.yaml", options,
          2.0 * seconds_per_draw, "panda_7dof", "ensemble_feedforward", feedforward_wang2020, out,
          err))
    return status;
  out << "outputs in " << out_dir
      << "/ (the ensembles' verdicts also in panda_7dof/summary.json: \"ensemble\" for (f), "
         "\"further_ensembles\" for (g) and (h))\n";
  return kExitOk;
}

}  // namespace robosmc::app
