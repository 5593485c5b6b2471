// `robosmc reproduce ferrara2015`: ‖e‖_RMS (43) of PD, SSOSM and ISSOSM on the COMAU stand-in over
// ten noise seeds, for Table I and Table II gains, held and band-limited noise and the three ṡ(t0)
// choices of ISSOSM, beside Table III; the ordering verdict; per-joint RMS, end-effector path
// error, torque chattering; the mechanism numbers of docs/ferrara2015.md; and Table III's ordering
// over an ensemble of 200 noise seeds (the claims draw by draw).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "app/output/output_folder.hpp"
#include "app/output/run_scenario.hpp"
#include "app/output/table.hpp"
#include "app/papers/catalog.hpp"
#include "app/papers/ferrara2015/ferrara2015.hpp"
#include "app/scenario/bundled_data.hpp"
#include "app/scenario/exit_status.hpp"
#include "app/scenario/scenario.hpp"
#include "robosmc/control/suboptimal.hpp"
#include "robosmc/model/comau_smart3.hpp"
#include "robosmc/stats/ensemble.hpp"

namespace robosmc::app {
namespace {

constexpr int kSeeds = 10;
constexpr double kT0 = 0.1;                                    // s, the scenarios' t0
constexpr double kTf = 2.0;                                    // s, their t_f (the cubic's end)
constexpr double kUmaxTable1[3] = {630.0, 2130.0, 10250.0};  // Table I, as the scenarios
const Vector kLengths = ComauSmart3Params{}.lengths;

struct Sample {  // one run's numbers
  double rms = NAN, ee_rms = NAN, chattering = NAN;
  Eigen::Vector3d joint_rms = Eigen::Vector3d::Constant(NAN);
  Eigen::Vector3d window_rms = Eigen::Vector3d::Constant(NAN);  // [0,t0), [t0,tf], (tf,end]
};

struct Stats {
  std::vector<Sample> runs;
  double mean(double Sample::*f) const {
    double s = 0.0;
    for (const auto& r : runs) s += r.*f;
    return s / double(runs.size());
  }
  double sd(double Sample::*f) const {
    const double m = mean(f);
    double s = 0.0;
    for (const auto& r : runs) s += (r.*f - m) * (r.*f - m);
    return runs.size() > 1 ? std::sqrt(s / double(runs.size() - 1)) : 0.0;
  }
  Eigen::Vector3d mean(Eigen::Vector3d Sample::*f) const {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for (const auto& r : runs) s += r.*f;
    return s / double(runs.size());
  }
};

Sample measure(const RunResult& result) {
  Sample s;
  s.rms = result.metrics.rms_norm;
  s.chattering = result.metrics.chattering.sum();
  const Matrix& d = result.log.data;
  const Eigen::Index n = d.rows();
  auto col = [&](const std::string& name) {
    if (const auto j = result.log.column(name)) return *j;
    throw std::runtime_error("the log has no column " + name);
  };
  const Eigen::Index t_col = col("t");
  Eigen::Index q_col[3], qd_col[3], e_col[3];
  for (int i = 0; i < 3; ++i) {
    const std::string joint = std::to_string(i + 1);
    q_col[i] = col("q_" + joint);
    qd_col[i] = col("qd_" + joint);
    e_col[i] = col("e_" + joint);
  }
  Eigen::Vector3d sq = Eigen::Vector3d::Zero(), win = Eigen::Vector3d::Zero(),
                  count = Eigen::Vector3d::Zero();
  double ee = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    Vector q(3), qd(3);
    for (int i = 0; i < 3; ++i) {
      q[i] = d(k, q_col[i]);
      qd[i] = d(k, qd_col[i]);
      sq[i] += d(k, e_col[i]) * d(k, e_col[i]);
    }
    const Eigen::Vector3d p = comau_smart3_pose(kLengths, q), pd = comau_smart3_pose(kLengths, qd);
    ee += (p - pd).head<2>().squaredNorm();  // path error in the plane, eq. (29)
    const double t = d(k, t_col);
    const int w = t < 0.1 - 1e-9 ? 0 : (t <= 2.0 + 1e-9 ? 1 : 2);
    win[w] += (qd - q).squaredNorm();
    count[w] += 1.0;
  }
  s.joint_rms = (sq / double(n)).cwiseSqrt();
  s.ee_rms = std::sqrt(ee / double(n));
  s.window_rms = (win.array() / count.array()).sqrt();
  return s;
}

std::string scenario_path(const std::string& file) {
  return bundled_path("scenarios/ferrara2015/" + file);
}

const std::vector<std::pair<std::string, double>> kTable3 = {
    {"pd", 0.016}, {"ssosm", 0.0056}, {"issosm", 0.0037}, {"issosm_zero", 0.0037},
    {"issosm_fd", 0.0037}};

/// Runs every controller of `file` over `seeds` seeds with `overrides`; keyed by controller name.
/// With `out_dir`, writes the first seed's runs there as an output folder (summary.json, CSVs,
/// scenario.yaml, with `log_overrides`, --log's, applied), each run's entry carrying ‖e‖_RMS over
/// all seeds and Table III's value.
std::map<std::string, Stats> run_all(const std::string& file, int seeds,
                                     std::vector<std::string> overrides,
                                     const std::vector<std::string>& only = {},
                                     const std::string& out_dir = "",
                                     const std::vector<std::string>& log_overrides = {}) {
  if (!out_dir.empty()) overrides.insert(overrides.end(), log_overrides.begin(), log_overrides.end());
  std::map<std::string, Stats> stats;
  std::optional<OutputFolder> folder;
  for (int seed = 1; seed <= seeds; ++seed) {
    LoadOptions o;
    o.overrides = overrides;
    o.overrides.push_back("seed=" + std::to_string(seed));
    o.controllers = only;
    Scenario sc = load_scenario(scenario_path(file), registry(), o);
    if (seed == 1 && !out_dir.empty()) folder.emplace(out_dir, sc);
    OutputFolder* to = seed == 1 && folder ? &*folder : nullptr;  // the first seed's runs
    for (const ControllerRun& run : run_controllers(sc, to).runs)
      stats[run.controller].runs.push_back(measure(run.result));
  }
  if (!folder) return stats;
  for (auto& run : folder->summary()["runs"]) {
    const Stats& s = stats.at(run["controller"].get<std::string>());
    run["over_seeds"] = {{"seeds", s.runs.size()},
                         {"rms_norm_mean", s.mean(&Sample::rms)},
                         {"rms_norm_sd", s.sd(&Sample::rms)}};
    for (const auto& [name, value] : kTable3)
      if (name == run["controller"])
        run["paper"] = {{"rms_norm", value}, {"source", "Table III (experiment on the real arm)"}};
  }
  folder->finish();
  return stats;
}

// F = s̈ + w along a run (ξ̇2 = F − w, u̇ = w): the sample differences of ṡ + u over h, ṡ the
// true sliding rate (truth signal sdot_i); the largest |F_i| over the differences that start in
// (from, to], per joint
Eigen::Vector3d perturbation_bound_from_data(const RunResult& result, double from, double to) {
  const Matrix& d = result.log.data;
  auto col = [&](const std::string& name) {
    if (const auto j = result.log.column(name)) return *j;
    throw std::runtime_error("the log has no column " + name);
  };
  const Eigen::Index t = col("t");
  Eigen::Vector3d f0 = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const Eigen::Index sdot = col("sdot_" + std::to_string(i + 1)),
                       u = col("u_" + std::to_string(i + 1));
    for (Eigen::Index k = 0; k + 1 < d.rows(); ++k) {
      if (!(d(k, t) > from + 1e-9 && d(k, t) <= to + 1e-9)) continue;
      const double f =
          (d(k + 1, sdot) + d(k + 1, u) - d(k, sdot) - d(k, u)) / (d(k + 1, t) - d(k, t));
      f0[i] = std::max(f0[i], std::abs(f));
    }
  }
  return f0;
}

std::vector<double> values_of(const Stats& s, double Sample::*f) {
  std::vector<double> values;
  for (const auto& r : s.runs) values.push_back(r.*f);
  return values;
}

// the mean with the digits its seeds support, and their spread (mean_ci_sd)
std::string pm(const Stats& s, double Sample::*f) { return mean_ci_sd(values_of(s, f)); }

// the means of joint i's RMS, of the end-effector RMS [mm] and of the chattering, each with the
// digits its seeds support
std::string joint_means(const Stats& s) {
  std::string out;
  for (int i = 0; i < 3; ++i) {
    std::vector<double> v;
    for (const auto& r : s.runs) v.push_back(r.joint_rms[i]);
    out += (i ? ", " : "") + supported_mean(v);
  }
  return out;
}

void print_table(const std::string& title, const std::map<std::string, Stats>& stats,
                 std::ostream& out, std::ostream* csv) {
  out << "\n" << title << " (" << stats.begin()->second.runs.size()
      << " seeds: ||e||_RMS as mean [95 % CI of the mean] sd, the other columns as means, every "
         "number with the digits its CI supports)\n";
  const Table table({{"controller", 13},
                     {"||e||_RMS rad", 40},
                     {"Table III", 11},
                     {"per-joint RMS rad", 30},
                     {"EE path RMS mm", 20},
                     {"chattering N·m/s"}});
  table.header(out);
  for (const auto& [name, table3] : kTable3) {
    auto it = stats.find(name);
    if (it == stats.end()) continue;
    const Stats& s = it->second;
    const Eigen::Vector3d j = s.mean(&Sample::joint_rms);
    std::vector<double> ee_mm = values_of(s, &Sample::ee_rms);
    for (double& v : ee_mm) v *= 1e3;
    table.row(out, {name, pm(s, &Sample::rms), format_general(table3, 4), joint_means(s),
                    supported_mean(ee_mm), supported_mean(values_of(s, &Sample::chattering))});
    if (csv)
      *csv << title << ',' << name << ',' << s.mean(&Sample::rms) << ',' << s.sd(&Sample::rms)
           << ',' << j[0] << ',' << j[1] << ',' << j[2] << ',' << s.mean(&Sample::ee_rms) << ','
           << s.mean(&Sample::chattering) << ',' << table3 << '\n';
  }
  // the claim: ISSOSM < SSOSM < PD, with the mean difference beyond one sd of each
  const auto& pd = stats.at("pd");
  const auto& ss = stats.at("ssosm");
  auto below = [](const Stats& a, const Stats& b) {
    return a.mean(&Sample::rms) + a.sd(&Sample::rms) < b.mean(&Sample::rms) - b.sd(&Sample::rms);
  };
  out << "  SSOSM < PD: " << (below(ss, pd) ? "holds" : "does not hold");
  for (const char* v : {"issosm", "issosm_zero", "issosm_fd"}) {
    const auto& is = stats.at(v);
    out << "; " << v << " < SSOSM: " << (below(is, ss) ? "holds" : "does not hold");
  }
  out << "\n";
}

}  // namespace

int ensemble_ferrara2015(const EnsembleOptions& options, std::ostream& out, std::ostream& err,
                         nlohmann::json* record) {
  out << "\nTable III over an ensemble (" << options.campaign_file
      << "):\n  Table II gains (the experiments'), held uniform noise; mean [95 % CI] over the "
         "draws (bootstrap of the mean)\n";
  int status = kExitOk;
  const std::optional<Ensemble> ens = run_ensemble(options, "  ", out, err, status);
  if (!ens) return status;
  const Ensemble& e = *ens;
  const double level = e.bootstrap.level;
  std::map<std::string, std::vector<double>> rms;
  std::vector<std::vector<std::string>> rows;
  nlohmann::json table_json = nlohmann::json::array();
  const auto controllers = e.records.controllers();
  for (const auto& [name, table3] : kTable3) {
    if (std::find(controllers.begin(), controllers.end(), name) == controllers.end()) continue;
    rms[name] = e.values(name, "rms_norm", 0);
    const std::vector<double> chattering = e.values(name, "chattering", 0);
    const std::vector<std::string> st = e.records.statuses(name);
    const auto failed = static_cast<std::size_t>(
        std::count_if(st.begin(), st.end(), [](const std::string& x) { return x != "ok"; }));
    const stats::Proportion failures = stats::wilson(failed, st.size(), level);
    rows.push_back({name, e.estimate(rms[name]), format_general(table3, 4), e.estimate(chattering),
                    stats::format_share(failures)});
    const stats::Summary s = stats::summarize(rms[name], e.bootstrap);
    table_json.push_back({{"controller", name},
                          {"rms_norm_mean", std::isfinite(s.mean) ? nlohmann::json(s.mean)
                                                                  : nlohmann::json(nullptr)},
                          {"rms_norm_mean_ci", interval_json(s.mean_ci)},
                          {"table3", table3},
                          {"failed", failed}});
  }
  std::vector<Column> columns = {{"controller", 13},
                                 {"||e||_RMS rad", 0},
                                 {"Table III", 11},
                                 {"chattering N·m/s", 0},
                                 {"failed runs"}};
  for (std::size_t i : {1, 3}) {  // as wide as the widest mean [CI]
    columns[i].width = columns[i].header.size() + 2;
    for (const auto& r : rows) columns[i].width = std::max(columns[i].width, r[i].size() + 2);
  }
  const Table table(columns, "  ");
  table.header(out);
  for (const auto& r : rows) table.row(out, r);
  out << "  claims, as the share of the " << e.draws()
      << " draws in which each holds [Wilson 95 % CI]; paired by draw: the mean\n"
         "  difference of ||e||_RMS [95 % bootstrap CI]\n";
  nlohmann::json claims = nlohmann::json::array(), pairs = nlohmann::json::array();
  auto pair_claim = [&](const std::string& a, const std::string& b, const std::string& text) {
    const stats::Proportion share = verdict_share(ordered_in_draws({rms.at(a), rms.at(b)}), level);
    const stats::PairedComparison p =
        stats::compare_paired(rms.at(a), rms.at(b), true, e.bootstrap);
    const stats::Summary diff = [&] {
      std::vector<double> d;
      for (std::size_t i = 0; i < std::min(rms.at(a).size(), rms.at(b).size()); ++i)
        d.push_back(rms.at(a)[i] - rms.at(b)[i]);
      return stats::summarize(d, e.bootstrap);
    }();
    out << "  " << text << ": " << holds_in(share) << "; rms(" << a << ") - rms(" << b
        << ") = " << stats::format_estimate(diff.mean, p.mean_difference_ci) << " rad\n";
    claims.push_back(claim_json(text + " (||e||_RMS)", share));
    pairs.push_back({{"a", a},
                     {"b", b},
                     {"metric", "rms_norm [rad]"},
                     {"pairs", p.pairs},
                     {"a_better", p.a_better},
                     {"a_wins", std::isfinite(p.a_wins.share) ? nlohmann::json(p.a_wins.share)
                                                              : nlohmann::json(nullptr)},
                     {"a_wins_ci", interval_json(p.a_wins.ci)},
                     {"mean_difference", std::isfinite(diff.mean) ? nlohmann::json(diff.mean)
                                                                  : nlohmann::json(nullptr)},
                     {"mean_difference_ci", interval_json(p.mean_difference_ci)}});
  };
  pair_claim("ssosm", "pd", "SSOSM < PD");
  for (const char* v : {"issosm", "issosm_zero", "issosm_fd"})
    pair_claim(v, "ssosm", std::string(v) + " < SSOSM");
  for (const char* v : {"issosm", "issosm_zero", "issosm_fd"}) {
    const stats::Proportion share =
        verdict_share(ordered_in_draws({rms.at(v), rms.at("ssosm"), rms.at("pd")}), level);
    const std::string text = std::string("Table III's ordering ") + v + " < SSOSM < PD";
    out << "  " << text << ": " << holds_in(share) << '\n';
    claims.push_back(claim_json(text + " (||e||_RMS)", share));
  }
  if (record) {
    *record = e.json();
    (*record)["table3"] = table_json;
    (*record)["claims"] = claims;
    (*record)["comparisons"] = pairs;
  }
  return kExitOk;
}

int reproduce_ferrara2015(const ReproduceOptions& options, std::ostream& out, std::ostream& err) {
  const std::string& out_dir = options.out_dir;
  double seconds_per_draw = NAN;
  try {
    std::filesystem::create_directories(out_dir);
    std::ostringstream csv;
    csv << "case,controller,rms_mean,rms_sd,rms_joint1,rms_joint2,rms_joint3,ee_rms_m,"
           "chattering,table3\n";
    out << "Ferrara & Incremona 2015 on the COMAU SMART3-S2 STAND-IN model (NOTES.md §3): t_s = 1 "
           "ms, t0 = 0.1 s, t_f = 2 s, cubic (0,0,0) -> (pi/6, pi/4, -pi/4) in 2 s (stand-in), "
           "3 s runs (stand-in), PD kp = 100, kd = 20 on the same inner loop (stand-in).\n"
           "Table III is the paper's EXPERIMENT; ours are simulations. Ordering verdict: mean + sd "
           "of the lower below mean - sd of the higher.\n";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"comau_table1_held_noise.yaml", "Table I gains, held uniform noise (the paper's model)"},
        {"comau_table1_band_limited_noise.yaml", "Table I gains, band-limited noise (10 rad/s)"},
        {"comau_table2_held_noise.yaml", "Table II gains, held uniform noise"},
        {"comau_table2_band_limited_noise.yaml", "Table II gains, band-limited noise (10 rad/s)"},
    };
    for (const auto& [file, title] : cases) {
      // comau_table1_held_noise.yaml -> <out_dir>/table1_held_noise/
      const std::string folder = out_dir + "/" + file.substr(6, file.size() - 6 - 5);
      const auto start = std::chrono::steady_clock::now();
      const auto stats = run_all(file, kSeeds, {}, {}, folder, options.overrides);
      if (file == "comau_table2_held_noise.yaml")  // the ensemble's scenario: one draw's time
        seconds_per_draw =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
            kSeeds;
      print_table(title, stats, out, &csv);
    }
    write_file_atomic(out_dir + "/ferrara2015_rms.csv", csv.str());

    // mechanism 1: no noise at all — the cost of the designed transient
    out << "\nMechanism: noise-free (Table I), RMS of ||e|| by window [0, t0) | [t0, t_f] | "
           "(t_f, 3 s]\n";
    const auto quiet =
        run_all("comau_table1_held_noise.yaml", 1, {"acceleration_perturbations=[]"});
    const Table windows({{"", 13, Align::left, " total "},
                         {"", 0, Align::left, "  windows "},
                         {"", 0, Align::left, " | "},
                         {"", 0, Align::left, " | "},
                         {""}},
                        "  ");
    for (const auto& [name, s] : quiet) {
      const Eigen::Vector3d w = s.mean(&Sample::window_rms);
      windows.row(out, {name, format_general(s.mean(&Sample::rms), 4), format_general(w[0], 4),
                        format_general(w[1], 4), format_general(w[2], 4)});
    }
    // mechanism 2: ṡ(t0) as each ISSOSM variant obtained it, and (13) with max|φ̈|
    out << "\nMechanism: s(t0), sdot(t0) and the (13) margin U_max - bound(F0 = 0 + max|phi''|) per "
           "joint, seed 1\n";
    for (const char* noise : {"none", "held", "band"}) {
      LoadOptions o;
      if (std::string(noise) == "none") o.overrides = {"acceleration_perturbations=[]"};
      const std::string file = std::string(noise) == "band" ? "comau_table1_band_limited_noise.yaml"
                                                            : "comau_table1_held_noise.yaml";
      Scenario sc = load_scenario(scenario_path(file), registry(), o);
      for (auto& c : sc.controllers) {
        auto* sub = dynamic_cast<SuboptimalController*>(c.controller.get());
        if (!sub || sub->variant() != SuboptimalVariant::integral) continue;
        sc.simulator.run(*sub);
        // Eigen pads the vectors' entries as the stream's flags say: left, 3 digits
        out << "  noise " << std::left << std::setw(5) << noise << std::setw(13) << c.name
            << std::setprecision(3)
            << " s(t0) = (" << sub->sliding_at_start().transpose() << ")  sdot(t0) = ("
            << sub->sliding_rate_at_start().transpose() << ")  margin = ("
            << sub->condition13_margin().transpose() << ")\n";
      }
    }
    // mechanism 3: the noise's derivative, which (13) bounds since w = u̇
    out << "\nMechanism: |d eta/dt| of the held noise is up to 2 * bound / t_s = (4e4, 1.6e5, 2e5) "
           "rad/s^3 vs U_max = (630, 2130, 10250); band-limited: <= (400, 1600, 2000)\n";

    // mechanism 4: F0 measured, the bound (13) needs: F = s̈ + w along SSOSM's run
    out << "\nMechanism: F0 from data, max |F| = max |d(sdot + u)/dt| per joint along the SSOSM run "
           "(Table I gains, seed 1; xi2' = F - w, u' = w) while the arm moves (t0, t_f] and at rest "
           "after it (t_f, 3 s], and the (13) margin U_max - max(F0/(alpha* G1), 4 F0/(3 G1 - "
           "alpha* G2)) each gives (G1 = G2 = 1)\n";
    for (const char* noise : {"none", "held", "band"}) {
      LoadOptions o;
      if (std::string(noise) == "none") o.overrides = {"acceleration_perturbations=[]"};
      o.overrides.push_back("seed=1");
      o.controllers = {"ssosm"};
      const std::string file = std::string(noise) == "band" ? "comau_table1_band_limited_noise.yaml"
                                                            : "comau_table1_held_noise.yaml";
      Scenario sc = load_scenario(scenario_path(file), registry(), o);
      const ScenarioRuns runs = run_controllers(sc, nullptr);
      for (const auto& [window, from, to] :
           {std::tuple{"moving (t0, t_f]", kT0, kTf}, std::tuple{"at rest (t_f, 3 s]", kTf, 3.0}}) {
        const Eigen::Vector3d f0 = perturbation_bound_from_data(runs.runs.at(0).result, from, to);
        Eigen::Vector3d margin;
        for (int i = 0; i < 3; ++i)
          margin[i] = kUmaxTable1[i] - suboptimal_u_max_bound(0.9, f0[i], 1.0, 1.0);
        out << "  noise " << std::setw(4) << std::left << noise << std::right << " " << std::setw(18)
            << std::left << window << std::right << " F0 = (" << format_general(f0[0], 3) << ", "
            << format_general(f0[1], 3) << ", " << format_general(f0[2], 3)
            << ") rad/s^3  margin = (" << format_general(margin[0], 3) << ", "
            << format_general(margin[1], 3) << ", " << format_general(margin[2], 3) << ")  (13) "
            << (margin.minCoeff() > 0.0 ? "holds" : "is violated") << '\n';
      }
    }

    // the free choices: t0, the cubic's duration (= t_f), the noise's corner
    out << "\nSensitivity of ISSOSM vs SSOSM to the free choices (Table I gains, band-limited noise, "
        << kSeeds << " seeds per point; ||e||_RMS means with the digits their CI supports; "
           "'x/10': seeds where that ISSOSM beats SSOSM)\n";
    const Table grid({{"t0 s", 6},
                      {"cubic s", 8},
                      {"corner rad/s", 13},
                      {"ssosm", 10},
                      {"issosm", 10},
                      {"issosm_zero", 12},
                      {"issosm_fd", 10},
                      {"issosm < ssosm", 15},
                      {"zero < ssosm", 13},
                      {"fd < ssosm"}},
                     "  ");
    grid.header(out);
    std::ostringstream grid_csv;
    grid_csv << "t0,cubic,corner,controller,seed,rms_norm\n";
    int decided_points = 0, points = 0;
    for (double t0 : {0.05, 0.1, 0.2})
      for (double cubic : {1.5, 2.0, 2.5})
        for (double corner : {5.0, 10.0, 20.0}) {
          std::vector<std::string> set = {"trajectory.duration=" + format_general(cubic, 6),
                                          "duration=" + format_general(cubic + 1.0, 6),
                                          "acceleration_perturbations.0.bandwidth=" +
                                              format_general(corner, 6)};
          for (const char* c : {"ssosm", "issosm", "issosm_zero", "issosm_fd"}) {
            set.push_back(std::string("controllers.") + c + ".t0=" + format_general(t0, 6));
            if (std::string(c) != "ssosm")
              set.push_back(std::string("controllers.") + c + ".tf=" + format_general(cubic, 6));
          }
          const auto st = run_all("comau_table1_band_limited_noise.yaml", kSeeds, set,
                                  {"ssosm", "issosm", "issosm_zero", "issosm_fd"});
          const std::vector<double> ss = values_of(st.at("ssosm"), &Sample::rms);
          auto beats = [&](const char* c) {
            const std::vector<double> v = values_of(st.at(c), &Sample::rms);
            int k = 0;
            for (std::size_t i = 0; i < v.size(); ++i) k += v[i] < ss[i];
            return k;
          };
          const int b = beats("issosm"), z = beats("issosm_zero"), f = beats("issosm_fd");
          ++points;
          decided_points += (b == 0 && z == 0 && f == 0);
          grid.row(out, {format_general(t0, 3), format_general(cubic, 3), format_general(corner, 3),
                         supported_mean(ss), supported_mean(values_of(st.at("issosm"), &Sample::rms)),
                         supported_mean(values_of(st.at("issosm_zero"), &Sample::rms)),
                         supported_mean(values_of(st.at("issosm_fd"), &Sample::rms)),
                         std::to_string(b) + "/" + std::to_string(kSeeds),
                         std::to_string(z) + "/" + std::to_string(kSeeds),
                         std::to_string(f) + "/" + std::to_string(kSeeds)});
          for (const auto& [name, stats] : st)
            for (std::size_t i = 0; i < stats.runs.size(); ++i)
              grid_csv << t0 << ',' << cubic << ',' << corner << ',' << name << ',' << i + 1 << ','
                       << stats.runs[i].rms << '\n';
        }
    out << "  ISSOSM (every sdot(t0) choice) loses to SSOSM on every seed at " << decided_points
        << " of " << points << " points\n";
    write_file_atomic(out_dir + "/ferrara2015_sensitivity.csv", grid_csv.str());

    // PD gains: the same closed-loop bandwidth and around it
    out << "\nPD gains (kp = w^2, kd = 2 w), held and band-limited noise, " << kSeeds
        << " seeds, ||e||_RMS as mean [95 % CI of the mean] sd:\n";
    const Table gains({{"", 4, Align::left, " kp = "},
                       {"", 6, Align::left, " kd = "},
                       {"", 4, Align::left, "  held "},
                       {"", 0, Align::left, "  band "},
                       {""}},
                      "  w = ");
    for (double w : {5.0, 10.0, 20.0, 40.0}) {
      const std::string kp = "controllers.pd.kp=" + format_general(w * w, 6),
                        kd = "controllers.pd.kd=" + format_general(2 * w, 6);
      const auto held = run_all("comau_table1_held_noise.yaml", kSeeds, {kp, kd}, {"pd"});
      const auto band = run_all("comau_table1_band_limited_noise.yaml", kSeeds, {kp, kd}, {"pd"});
      gains.row(out, {format_general(w, 3), format_general(w * w, 3), format_general(2 * w, 3),
                      pm(held.at("pd"), &Sample::rms), pm(band.at("pd"), &Sample::rms)});
    }
    out << "\ntables: " << out_dir << "/ferrara2015_rms.csv, " << out_dir
        << "/ferrara2015_sensitivity.csv; the first seed of each case in "
        << out_dir << "/table{1,2}_{held,band_limited}_noise/\n";
  } catch (const std::exception& e) {
    err << "robosmc reproduce ferrara2015: " << e.what() << "\n";
    return 2;
  }
  if (int status = reproduce_ensemble(
          "ferrara2015", "scenarios/campaigns/ferrara2015_table3_ensemble.yaml", options,
          seconds_per_draw, "table2_held_noise", ensemble_ferrara2015, out, err))
    return status;
  out << "ensemble: " << out_dir << "/ensemble/; its verdicts also in " << out_dir
      << "/table2_held_noise/summary.json\n";
  return kExitOk;
}

}  // namespace robosmc::app
