// `robosmc reproduce galicki2015`: experiments 1–3 of Galicki 2015 (EDDA with the STAND-IN θ),
// the first-order SMC baseline, the sample-step sweep and the discretization table, with verdicts;
// and experiment 3's claims over an ensemble of noise seeds (the claims draw by draw).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/output/output_folder.hpp"
#include "app/output/run_scenario.hpp"
#include "app/output/table.hpp"
#include "app/papers/catalog.hpp"
#include "app/papers/galicki2015/galicki2015.hpp"
#include "app/scenario/bundled_data.hpp"
#include "app/scenario/exit_status.hpp"
#include "app/scenario/scenario.hpp"
#include "robosmc/stats/ensemble.hpp"

namespace robosmc::app {
namespace {

constexpr double kConvergenceBound = 1e-4;  // rad: ‖e‖ below this counts as converged
constexpr double kSteadyWindow = 2.0;       // s: the last 2 s are the steady state

struct Row {
  std::string name;
  bool diverged = false;
  double diverged_at = NAN;
  double convergence_time = NAN;  // first t after which ‖e‖ < bound stays; NaN = never
  double steady_error = NAN;      // max ‖e‖ over the last kSteadyWindow [rad]
  double max_torque = NAN;        // max |τ_i| [N·m]
  double chattering = NAN;        // total variation of τ per second over the run, max joint
  double steady_chattering = NAN; // the same over the steady window [N·m/s]
  double max_jump = NAN;          // max |τ_k − τ_{k−1}| in the steady window [N·m]
};

Row evaluate(const std::string& name, const RunResult& res) {
  Row row;
  row.name = name;
  const Matrix& d = res.log.data;
  auto col = [&](const std::string& c) {
    if (const auto j = res.log.column(c)) return *j;
    throw std::runtime_error("the run of " + name + " logs no column " + c);
  };
  const Eigen::Index t = col("t"), e1 = col("e_1"), e2 = col("e_2"), u1 = col("tau_1"),
                     u2 = col("tau_2");
  if (res.status != RunStatus::ok) {
    row.diverged = true;
    row.diverged_at = d.rows() ? d(d.rows() - 1, t) : 0.0;
    return row;
  }
  const double t_end = d(d.rows() - 1, t);
  row.convergence_time = d(0, t);
  double steady = 0.0, tmax = 0.0, tv_steady = 0.0, jump = 0.0;
  for (Eigen::Index k = 0; k < d.rows(); ++k) {
    const double e = std::hypot(d(k, e1), d(k, e2));
    if (e >= kConvergenceBound) row.convergence_time = k + 1 < d.rows() ? d(k + 1, t) : NAN;
    tmax = std::max({tmax, std::abs(d(k, u1)), std::abs(d(k, u2))});
    const bool in_steady = d(k, t) >= t_end - kSteadyWindow;
    if (in_steady) steady = std::max(steady, e);
    if (k > 0) {
      const double j = std::max(std::abs(d(k, u1) - d(k - 1, u1)), std::abs(d(k, u2) - d(k - 1, u2)));
      if (in_steady) {
        tv_steady += j;
        jump = std::max(jump, j);
      }
    }
  }
  row.steady_error = steady;
  row.max_torque = tmax;
  row.chattering = res.metrics.chattering.maxCoeff();
  row.steady_chattering = tv_steady / kSteadyWindow;
  row.max_jump = jump;
  return row;
}

constexpr double kConvergedVelocity = 1e-3;      // rad/s: the differentiator's y1 has converged
constexpr double kConvergedAcceleration = 1e-1;  // rad/s²: and its y2
constexpr double kHoldRun = 0.05;                // s: the run that holds v = v′ to find T′

// the first logged time from which both joints' |y1 − q̇| and |y2 − q̈| stay within the
// kConverged* bounds (the run's last time + one sample if they never do)
double differentiator_converged_at(const RunResult& res) {
  const Matrix& d = res.log.data;
  auto col = [&](const std::string& c) {
    if (const auto j = res.log.column(c)) return *j;
    throw std::runtime_error("the T' run logs no column " + c);
  };
  const Eigen::Index t = col("t");
  double converged = NAN;
  for (Eigen::Index k = 0; k < d.rows(); ++k) {
    bool within = true;
    for (int i = 1; i <= 2; ++i) {
      const std::string j = std::to_string(i);
      within = within &&
               std::abs(d(k, col("qdot_hat_" + j)) - d(k, col("qdot_" + j))) <= kConvergedVelocity &&
               std::abs(d(k, col("qddot_hat_" + j)) - d(k, col("qddot_" + j))) <=
                   kConvergedAcceleration;
    }
    if (!within) converged = NAN;
    else if (std::isnan(converged)) converged = d(k, t);
  }
  if (std::isnan(converged))
    throw std::runtime_error("the differentiator did not converge within the T' run");
  return converged;
}

// the largest joint's |τ_k − τ_{k−1}| over the first sample at or after t_switch, its largest
// value over the 10 ms after the switch, and its median over the run
struct TorqueSteps {
  double at_switch = NAN, after_switch = 0.0, median = NAN;
};
TorqueSteps torque_steps(const RunResult& res, double t_switch) {
  const Matrix& d = res.log.data;
  const Eigen::Index t = *res.log.column("t"), u1 = *res.log.column("tau_1"),
                     u2 = *res.log.column("tau_2");
  std::vector<double> steps;
  TorqueSteps out;
  for (Eigen::Index k = 1; k < d.rows(); ++k) {
    const double j = std::max(std::abs(d(k, u1) - d(k - 1, u1)), std::abs(d(k, u2) - d(k - 1, u2)));
    steps.push_back(j);
    if (std::isnan(out.at_switch) && d(k, t) >= t_switch - 1e-12) out.at_switch = j;
    if (d(k, t) >= t_switch - 1e-12 && d(k, t) < t_switch + 0.01)
      out.after_switch = std::max(out.after_switch, j);
  }
  if (steps.empty()) return out;
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                   steps.end());
  out.median = steps[steps.size() / 2];
  return out;
}

/// Runs a scenario file; with `out_dir`, also writes its summary.json and CSVs there (as
/// `robosmc run` does), so `robosmc report` can draw the experiment, with `log_overrides` (--log's)
/// applied too.
std::vector<Row> run_file(const std::string& file, const std::vector<std::string>& overrides,
                          const std::vector<std::string>& controllers = {},
                          const std::string& out_dir = "",
                          const std::vector<std::string>& log_overrides = {}) {
  LoadOptions options;
  options.overrides = overrides;
  if (!out_dir.empty())
    options.overrides.insert(options.overrides.end(), log_overrides.begin(), log_overrides.end());
  options.controllers = controllers;
  Scenario sc = load_scenario(file, registry(), options);
  std::optional<OutputFolder> folder;
  if (!out_dir.empty()) folder.emplace(out_dir, sc);
  std::vector<Row> rows;
  for (const ControllerRun& run : run_controllers(sc, folder ? &*folder : nullptr).runs)
    rows.push_back(evaluate(run.controller, run.result));
  if (folder) folder->finish();
  return rows;
}

// scientific with p digits after the point; NaN as "—"
std::string sci(double v, int p = 2) { return std::isnan(v) ? "—" : format_scientific(v, p + 1); }
// fixed with p decimals; NaN (a time never reached) as "never"
std::string fix(double v, int p = 3) { return std::isnan(v) ? "never" : format_fixed(v, p); }

void print_rows(std::ostream& out, const std::vector<Row>& rows) {
  const Table table = Table::markdown(
      {"controller", "converged at [s] (‖e‖ < 1e-4 rad)", "steady ‖e‖ max [rad]", "max |τ| [N·m]",
       "chattering [N·m/s]", "steady chattering [N·m/s]", "steady max |Δτ| per sample [N·m]"});
  table.header(out);
  for (const Row& r : rows) {
    if (r.diverged) {
      table.row(out, {r.name, "DIVERGED at t = " + fix(r.diverged_at, 4) + " s", "—", "—", "—",
                      "—", "—"});
      continue;
    }
    table.row(out, {r.name, fix(r.convergence_time), sci(r.steady_error), fix(r.max_torque, 1),
                    sci(r.chattering), sci(r.steady_chattering), sci(r.max_jump)});
  }
}

const Row* find(const std::vector<Row>& rows, const std::string& name) {
  for (const Row& r : rows)
    if (r.name == name) return &r;
  return nullptr;
}

// the mean with the digits its seeds support, and their spread (mean_ci_sd); "(k never)": seeds
// whose value is NaN (the run never reached it)
std::string mean_sd(const std::vector<double>& v) {
  const auto missing = std::count_if(v.begin(), v.end(), [](double x) { return std::isnan(x); });
  return mean_ci_sd(v) + (missing > 0 ? " (" + std::to_string(missing) + " never)" : "");
}

}  // namespace

int ensemble_galicki2015(const EnsembleOptions& options, std::ostream& out, std::ostream& err,
                         nlohmann::json* record) {
  out << "## Experiment 3 over an ensemble\n\n"
      << "Campaign " << options.campaign_file
      << ": experiment 3 over draws of the noise seed; mean [95 % CI] over the draws (bootstrap of "
         "the mean) of the runs that did not fail.\n\n";
  int status = kExitOk;
  const std::optional<Ensemble> ens = run_ensemble(options, "", out, err, status);
  if (!ens) return status;
  const Ensemble& e = *ens;
  const double level = e.bootstrap.level;
  // the steady window is the last kSteadyWindow of each run; |e_i| stays in the scenario's
  // settling band from the settling time on, so "every joint in the band over the steady window"
  // is settling_time (the largest joint's) <= duration - kSteadyWindow
  const std::vector<double> duration = e.scenario_number("duration");
  const std::vector<double> band = e.scenario_number("metrics.settling_band");
  const double b = band.empty() ? NAN : band[0];
  std::vector<double> steady_from;
  for (double d : duration) steady_from.push_back(d - kSteadyWindow);
  out << "\n";
  const Table table =
      Table::markdown({"controller", "diverged runs", "‖e‖_RMS [rad]", "final |e| max joint [rad]",
                       "settled in the " + format_general(b, 3) + " rad band at [s] (max joint)",
                       "chattering [N·m/s]"});
  table.header(out);
  nlohmann::json table_json = nlohmann::json::array();
  for (const std::string& c : e.records.controllers()) {
    const stats::Proportion diverged = e.status_share(c, "diverged");
    table.row(out,
              {c, stats::format_share(diverged), e.estimate(e.values(c, "rms_norm", 0)),
               e.estimate(e.values(c, "final_abs", 0)), e.estimate(e.values(c, "settling_time", 0)),
               e.estimate(e.values(c, "chattering", 0))});
    const stats::Summary fin = stats::summarize(e.values(c, "final_abs", 0), e.bootstrap);
    table_json.push_back({{"controller", c},
                          {"diverged", diverged.successes},
                          {"runs", diverged.trials},
                          {"final_abs_mean", std::isfinite(fin.mean) ? nlohmann::json(fin.mean)
                                                                     : nlohmann::json(nullptr)},
                          {"final_abs_mean_ci", interval_json(fin.mean_ci)}});
  }
  out << "\nClaims, as the share of the " << e.draws()
      << " draws in which each holds [Wilson 95 % CI]; a failed run counts as not holding:\n\n";
  nlohmann::json claims = nlohmann::json::array(), pairs = nlohmann::json::array();
  const auto controllers = e.records.controllers();
  auto has = [&](const std::string& c) {
    return std::find(controllers.begin(), controllers.end(), c) != controllers.end();
  };
  for (const char* c : {"tsm_implicit_diff", "tsm_implicit_exact"}) {
    if (!has(c)) continue;
    const stats::Proportion share =
        verdict_share(at_most_in_draws(e.values(c, "settling_time", 0), steady_from), level);
    const std::string text = std::string("Good performance under 1e-8 noise (") + c +
                             ": every joint within " + format_general(b, 3) +
                             " rad over the last " + format_general(kSteadyWindow, 3) + " s)";
    out << "- " << text << ": " << holds_in(share) << ".\n";
    claims.push_back(claim_json(text, share));
  }
  for (const char* c : {"tsm_literal_exact", "tsm_literal_diff"}) {
    if (!has(c)) continue;
    const stats::Proportion share = e.status_share(c, "diverged");
    const std::string text =
        std::string("The literal u_r of (16) diverges at h = 1e-4 s (") + c + ")";
    out << "- " << text << ": " << holds_in(share) << ".\n";
    claims.push_back(claim_json(text, share));
  }
  // "A beats B", paired by draw
  const std::vector<std::tuple<std::string, std::string, std::string, std::string, std::string>>
      versus = {
          {"tsm_implicit_diff", "first_order_smc", "final_abs", "final |e| (max joint)", "rad"},
          {"tsm_implicit_diff", "first_order_smc", "chattering", "chattering", "N·m/s"},
          {"tsm_implicit_exact", "tsm_implicit_diff", "final_abs", "final |e| (max joint)", "rad"}};
  for (const auto& [a, b_name, metric, what, unit] : versus) {
    if (!has(a) || !has(b_name)) continue;
    const std::vector<double> va = e.values(a, metric, 0), vb = e.values(b_name, metric, 0);
    const stats::Proportion share = verdict_share(ordered_in_draws({va, vb}), level);
    const stats::PairedComparison p = stats::compare_paired(va, vb, true, e.bootstrap);
    std::vector<double> d;
    for (std::size_t i = 0; i < std::min(va.size(), vb.size()); ++i) d.push_back(va[i] - vb[i]);
    const stats::Summary diff = stats::summarize(d, e.bootstrap);
    const std::string text = a + " has a lower " + what + " than " + b_name;
    out << "- " << text << ": " << holds_in(share) << "; paired mean difference "
        << stats::format_estimate(diff.mean, p.mean_difference_ci) << " " << unit << ".\n";
    claims.push_back(claim_json(text, share));
    pairs.push_back({{"a", a},
                     {"b", b_name},
                     {"metric", metric},
                     {"pairs", p.pairs},
                     {"a_better", p.a_better},
                     {"mean_difference", std::isfinite(diff.mean) ? nlohmann::json(diff.mean)
                                                                  : nlohmann::json(nullptr)},
                     {"mean_difference_ci", interval_json(p.mean_difference_ci)}});
  }
  if (record) {
    *record = e.json();
    (*record)["experiment3"] = table_json;
    (*record)["claims"] = claims;
    (*record)["comparisons"] = pairs;
  }
  return kExitOk;
}

int reproduce_galicki2015(const ReproduceOptions& options, std::ostream& out, std::ostream& err) {
  const std::string& out_dir = options.out_dir;
  const std::string dir = bundled_path("scenarios/galicki2015/");
  double seconds_per_draw = NAN;
  try {
    out << "# Galicki 2015 — finite-time continuous TSM on EDDA\n\n"
        << "EDDA with the STAND-IN θ = (1.1030, 2.9362, 0.3658, 1.1712) (NOTES.md §2; the paper "
           "prints no θ). The paper's gains; h = 1e-4 s (the paper gives no step); the plant by dopri5 "
           "at 1e-10; "
           "8 s runs, steady state = the last 2 s. The paper publishes figures only, no numbers.\n\n";
    std::vector<std::vector<Row>> exp(3);
    for (int i = 0; i < 2; ++i) {
      const std::string name = "experiment" + std::to_string(i + 1);
      exp[i] = run_file(dir + name + ".yaml", {}, {},
                        (std::filesystem::path(out_dir) / name).string(), options.overrides);
      out << "## Experiment " << i + 1
          << (i == 0 ? ": D = −2(q − q(0)) − 2q̇\n\n" : ": experiment 1 + 5 sign(q̇)\n\n");
      print_rows(out, exp[i]);
      out << "\n";
    }
    // experiment 3 over seeds
    const int seeds = 5;
    std::vector<std::vector<Row>> noisy;
    const auto start = std::chrono::steady_clock::now();
    for (int s = 1; s <= seeds; ++s)  // the first seed's run is also written out
      noisy.push_back(run_file(dir + "experiment3.yaml", {"seed=" + std::to_string(s)}, {},
                               s == 1 ? (std::filesystem::path(out_dir) / "experiment3").string()
                                      : std::string(),
                               options.overrides));
    seconds_per_draw =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / seeds;
    out << "## Experiment 3: experiment 1 + 1e−8·N(0,1) on q, " << seeds
        << " seeds (mean [95 % CI of the mean] sd)\n\n";
    const Table noisy_table = Table::markdown({"controller", "diverged runs", "converged at [s]",
                                               "steady ‖e‖ max [rad]", "steady chattering [N·m/s]"});
    noisy_table.header(out);
    for (std::size_t c = 0; c < noisy[0].size(); ++c) {
      std::vector<double> tc, ss, ch;
      int div = 0;
      for (const auto& run : noisy) {
        div += run[c].diverged;
        tc.push_back(run[c].convergence_time);
        ss.push_back(run[c].steady_error);
        ch.push_back(run[c].steady_chattering);
      }
      noisy_table.row(out, {noisy[0][c].name, std::to_string(div) + "/" + std::to_string(seeds),
                            div == seeds ? "—" : mean_sd(tc), div == seeds ? "—" : mean_sd(ss),
                            div == seeds ? "—" : mean_sd(ch)});
    }
    exp[2] = noisy[0];
    out << "\n";

    // (26)'s T′ > 0 path: the differentiator started from y2(0) = 0, not the model's guess
    out << "## T′ > 0: the differentiator from y2(0) = 0 (experiment 1, tsm_implicit_diff)\n\n"
        << "The paper starts the differentiator from the nominal model's q̈(0) so that T′ ≈ 0 and "
           "gives no rule for T′ otherwise; here T′ is the time the differentiator has converged "
           "(|y1 − q̇| ≤ " << format_general(kConvergedVelocity, 3) << " rad/s and |y2 − q̈| ≤ "
        << format_general(kConvergedAcceleration, 3)
        << " rad/s² on both joints from then on), measured on a run that holds v = v′ = 0 as (26) "
           "does before T′. Every sample logged. |Δτ| at T′: the largest joint's change over the "
           "sample where (17) takes over (T′ = 0: the first sample), beside the largest over the 10 ms "
           "from then and the median over the run.\n\n";
    {
      const std::string key = "controllers.tsm_implicit_diff.";
      const std::vector<std::string> poor = {key + "initial_acceleration=[0, 0]"};
      auto run_one = [&](std::vector<std::string> set) {
        LoadOptions o;
        o.overrides = std::move(set);
        o.overrides.push_back("log_rate=full");
        o.controllers = {"tsm_implicit_diff"};
        Scenario sc = load_scenario(dir + "experiment1.yaml", registry(), o);
        return run_controllers(sc, nullptr).runs.at(0).result;
      };
      std::vector<std::string> hold = poor;
      hold.push_back(key + "switch_time=" + format_general(kHoldRun, 6));
      hold.push_back("duration=" + format_general(kHoldRun, 6));
      const double t_prime = differentiator_converged_at(run_one(hold));
      const Table table = Table::markdown({"y2(0)", "T′ [s]", "converged at [s]",
                                           "steady ‖e‖ max [rad]", "max |τ| [N·m]",
                                           "|Δτ| at T′ [N·m]", "max |Δτ| in the 10 ms from T′ [N·m]",
                                           "median |Δτ| per sample [N·m]"});
      table.header(out);
      struct Case {
        const char* guess;
        std::vector<std::string> set;
        double t_prime;
      };
      std::vector<std::string> poor_late = poor;
      poor_late.push_back(key + "switch_time=" + format_general(t_prime, 17));
      for (const Case& k : {Case{"model's q̈(0) (the paper)", {}, 0.0}, Case{"0", poor, 0.0},
                            Case{"0", poor_late, t_prime}}) {
        const RunResult r = run_one(k.set);
        const Row row = evaluate("tsm_implicit_diff", r);
        const TorqueSteps steps = torque_steps(r, k.t_prime);
        table.row(out, {k.guess, format_general(k.t_prime, 3),
                        row.diverged ? "DIVERGED" : fix(row.convergence_time),
                        sci(row.steady_error), fix(row.max_torque, 1), sci(steps.at_switch),
                        sci(steps.after_switch), sci(steps.median)});
      }
      out << "\n";
    }

    // discretizations of the differentiator at h = 1e-4
    out << "## Differentiator discretization and gains (experiment 1, implicit u_r, h = 1e-4 s)\n\n";
    std::vector<Row> drows;
    for (auto [disc, gains] : std::initializer_list<std::pair<const char*, const char*>>{
             {"implicit", "printed"}, {"implicit", "standard"}, {"explicit", "printed"},
             {"explicit", "standard"}}) {
      auto rows = run_file(dir + "experiment1.yaml",
                           {std::string("controllers.tsm_implicit_diff.differentiator_discretization=") +
                                disc,
                            std::string("controllers.tsm_implicit_diff.differentiator_gains=") + gains},
                           {"tsm_implicit_diff"});
      rows[0].name = std::string("differentiator ") + disc + ", gains " + gains;
      drows.push_back(rows[0]);
    }
    print_rows(out, drows);
    out << "\n";

    // the sample-step sweep
    out << "## Sample-step sweep (experiment 1, 8 s): status / steady ‖e‖ max [rad] / steady "
           "chattering [N·m/s]\n\n";
    const Table sweep = Table::markdown({"h [s]", "literal, exact", "implicit, exact",
                                         "literal, differentiator", "implicit, differentiator"});
    sweep.header(out);
    const std::vector<std::string> variants = {"tsm_literal_exact", "tsm_implicit_exact",
                                               "tsm_literal_diff", "tsm_implicit_diff"};
    std::vector<double> largest(variants.size(), NAN);
    for (double h : {1e-3, 5e-4, 2e-4, 1e-4, 5e-5, 2e-5, 1e-5}) {
      const std::string hs = format_general(h, 6);
      auto rows = run_file(dir + "experiment1.yaml", {"sample_time=" + hs}, variants);
      std::vector<std::string> cells = {hs};
      for (std::size_t v = 0; v < variants.size(); ++v) {
        const Row& r = rows[v];
        const bool ok = !r.diverged && r.steady_error < 1e-3;
        if (ok && std::isnan(largest[v])) largest[v] = h;
        cells.push_back(r.diverged ? "diverged at " + fix(r.diverged_at, 4) + " s"
                                   : (ok ? "ok " : "NOT converged ") + sci(r.steady_error, 1) +
                                         " / " + sci(r.steady_chattering, 1));
      }
      sweep.row(out, cells);
    }
    out << "\nLargest step that converges (steady ‖e‖ < 1e-3 rad, swept from 1e-3 down): ";
    for (std::size_t v = 0; v < variants.size(); ++v)
      out << variants[v] << " " << (std::isnan(largest[v]) ? "none >= 1e-5 s" : sci(largest[v], 0) + " s")
          << (v + 1 < variants.size() ? "; " : "\n\n");

    // verdicts
    const Row* i1 = find(exp[0], "tsm_implicit_diff");
    const Row* l1 = find(exp[0], "tsm_literal_diff");
    const Row* b1 = find(exp[0], "first_order_smc");
    const Row* i2 = find(exp[1], "tsm_implicit_diff");
    const Row* b2 = find(exp[1], "first_order_smc");
    out << "## Verdicts on the paper's claims (h = 1e-4 s, STAND-IN θ)\n\n";
    const bool ft = i1 && !i1->diverged && i1->steady_error < kConvergenceBound;
    out << "- Finite-time convergence (Theorem 2): " << (ft ? "HOLDS" : "DOES NOT HOLD")
        << " for the implicit u_r: ‖e‖ < 1e-4 rad from t = " << fix(i1->convergence_time)
        << " s, steady ‖e‖ " << sci(i1->steady_error) << " rad; the LITERAL u_r of (16) "
        << (l1->diverged ? "DIVERGES at t = " + fix(l1->diverged_at, 4) + " s" : "converges")
        << " at this step.\n";
    const bool cf = i1->max_jump < 1e-2 * b1->max_jump;
    out << "- Continuous, chattering-free torque: " << (cf ? "HOLDS" : "DOES NOT HOLD")
        << " for the implicit u_r (steady max |Δτ| per sample " << sci(i1->max_jump)
        << " N·m, steady chattering " << sci(i1->steady_chattering) << " N·m/s vs the relay "
        << "baseline's " << sci(b1->max_jump) << " N·m and " << sci(b1->steady_chattering)
        << " N·m/s); the literal u_r has no steady state at this step.\n";
    const double ratio = i2->steady_error / i1->steady_error;
    out << "- No degradation at the friction discontinuities (experiment 2): "
        << (ratio <= 2.0 ? "HOLDS" : "DOES NOT HOLD") << " by the criterion steady ‖e‖ within 2× "
        << "experiment 1's: " << sci(i2->steady_error) << " vs " << sci(i1->steady_error)
        << " rad (×" << fix(ratio, 1) << "); baseline " << sci(b2->steady_error) << " rad.\n";
    std::vector<double> noisy_ss;
    for (const auto& run : noisy)
      if (const Row* r = find(run, "tsm_implicit_diff"); r && !r->diverged)
        noisy_ss.push_back(r->steady_error);
    double worst = 0.0;
    for (double x : noisy_ss) worst = std::max(worst, x);
    out << "- Good performance under 1e−8 noise (experiment 3, differentiator, implicit u_r): "
        << (noisy_ss.size() == std::size_t(seeds) && worst < 1e-3 ? "HOLDS loosely"
                                                                  : "DOES NOT HOLD")
        << ": steady ‖e‖ up to " << sci(worst) << " rad over " << seeds << " seeds, vs "
        << sci(i1->steady_error) << " rad without noise: 1e−8 rad of noise "
        << "costs ×" << fix(worst / i1->steady_error, 0) << " in accuracy (L(t) ~ 1e6 amplifies "
        << "the noise through y2).\n\n";
  } catch (const std::exception& e) {
    err << "reproduce galicki2015: " << e.what() << "\n";
    return 2;
  }
  if (int status = reproduce_ensemble(
          "galicki2015", "scenarios/campaigns/galicki2015_experiment3_ensemble.yaml", options,
          seconds_per_draw, "experiment3", ensemble_galicki2015, out, err))
    return status;
  out << "\nThe ensemble in " << out_dir << "/ensemble/; its verdicts also in " << out_dir
      << "/experiment3/summary.json\n";

  // θ's influence: the same claims with the plant's θ drawn within ±20 % of the stand-in
  out << "\n## The claims with θ drawn within ±20 % of the STAND-IN (each element, uniform)\n";
  EnsembleOptions theta;
  theta.campaign_file = bundled_path("scenarios/campaigns/galicki2015_edda_model_error.yaml");
  theta.out_dir = (std::filesystem::path(out_dir) / "ensemble_theta").string();
  theta.jobs = options.jobs;
  theta.draws = options.draws;
  theta.seconds_per_draw = seconds_per_draw;
  try {
    if (int status = ensemble_galicki2015(theta, out, err)) return status;
  } catch (const std::exception& ex) {
    err << "robosmc reproduce galicki2015: " << ex.what() << '\n';
    return kExitFailure;
  }
  out << "\nThat ensemble in " << theta.out_dir << "/\n";
  return kExitOk;
}

}  // namespace robosmc::app
