// `robosmc reproduce wang2020`: the SISO comparison of §4.1 and Table 2 of §4.2, with the paper's
// numbers beside ours, verdicts, the memory comparison and the chattering / saturation table.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "app/run_command.hpp"
#include "app/scenario.hpp"
#include "app/yaml_node.hpp"
#include "robosmc/control/truth_signals.hpp"
#include "robosmc/estimation/diagonal_identification.hpp"

namespace robosmc::app {
namespace {

constexpr double kPi = 3.14159265358979323846;
const std::vector<std::string> kOrder = {"FFOTSMCSPO", "FOTSMCSPO", "TSMCSPO", "FOSMCSPO",
                                         "SMCSPO"};

// Wang 2020, Table 2: MAE, joints in degrees, X/Y/Z in mm, columns in kOrder
const double kTable2[10][5] = {
    {0.02211, 0.02430, 0.02697, 0.04297, 0.04837}, {0.01668, 0.02025, 0.02178, 0.04141, 0.04412},
    {0.02347, 0.02650, 0.02838, 0.05033, 0.05427}, {0.03689, 0.04238, 0.04600, 0.08465, 0.09360},
    {0.06975, 0.07661, 0.08230, 0.11177, 0.12822}, {0.04323, 0.04652, 0.04934, 0.08188, 0.08902},
    {0.03573, 0.03634, 0.04380, 0.05619, 0.06348}, {0.14354, 0.16122, 0.17215, 0.26177, 0.29921},
    {0.31273, 0.36022, 0.39767, 0.77066, 0.86858}, {0.26544, 0.31577, 0.34160, 0.60392, 0.66034}};
const char* kRowNames[10] = {"1", "2", "3", "4", "5", "6", "7", "X-axis", "Y-axis", "Z-axis"};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

const nlohmann::json* find_run(const nlohmann::json& s, const std::string& name) {
  for (const auto& r : s["runs"])
    if (r["controller"] == name) return &r;
  return nullptr;
}

double num(const nlohmann::json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// one Table 2 row of a run: joints in degrees, task axes in mm
double table_value(const nlohmann::json& run, int row) {
  const auto& m = run["metrics"];
  if (row < 7) return num(m["mae"][static_cast<std::size_t>(row)]) * 180.0 / kPi;
  if (!m.contains("mae_task") || m["mae_task"].is_null()) return std::nan("");
  return num(m["mae_task"][static_cast<std::size_t>(row - 7)]) * 1e3;
}

// does v (in kOrder) increase strictly left to right?
bool ordered(const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i - 1] < v[i])) return false;
  return true;
}

// Table 2 as run entries' "paper" (rad, m), so the metrics figure marks it beside our bars
void annotate_table2(const std::string& out_dir, nlohmann::json& summary) {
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
  write_file_atomic(out_dir + "/summary.json", summary.dump(2) + "\n");
}

int run(const std::string& scenario, const std::string& out_dir, std::ostream& err,
        nlohmann::json& summary) {
  RunOptions o;
  o.scenario = scenario;
  o.out_dir = out_dir;
  o.quiet = true;
  std::ostringstream sink;
  return run_scenario(o, sink, err, &summary);
}

void siso_section(const nlohmann::json& s, std::ostream& out) {
  out << "(a) SISO axis, Wang 2020 §4.1 (m = 6.7, c = 2400, d = 10 sin 10t, regulator; h = 1 ms\n"
         "    STAND-IN; SPO eps0 = 1e-3, g1 = 1, g2 = 400 STAND-INS). Paper's claim: FFOTSMCSPO has\n"
         "    the smallest error (Figure 3, no numbers published).\n";
  for (const std::string suffix : {"", "_euler"}) {
    out << (suffix.empty() ? "    exact SPO, quadratic feed (working discretization):\n"
                           : "    explicit-Euler SPO, held measurement (literal discretization):\n");
    out << "      controller    status     MAE [rad]   max|e| [rad]\n";
    std::string best;
    double best_mae = INFINITY;
    for (const auto& c : kOrder) {
      const auto* r = find_run(s, c + suffix);
      if (!r) continue;
      const double mae = num((*r)["metrics"]["mae"][0]);
      const double mx = num((*r)["metrics"]["max_abs"][0]);
      out << "      " << c << std::string(14 - c.size(), ' ') << (*r)["status"].get<std::string>()
          << std::string(11 - (*r)["status"].get<std::string>().size(), ' ') << fmt("%.3e", mae)
          << "   " << fmt("%.3e", mx) << '\n';
      if (mae < best_mae) {
        best_mae = mae;
        best = c;
      }
    }
    out << "      verdict: " << (best == "FFOTSMCSPO" ? "HOLDS" : "DOES NOT HOLD")
        << " (smallest MAE: " << best << ")\n";
  }
}

void table2_section(const nlohmann::json& s, const std::string& suffix, const std::string& title,
                    std::ostream& out) {
  out << title << '\n';
  out << "      row      ";
  for (const auto& c : kOrder) out << c << std::string(22 - c.size(), ' ');
  out << "ordering FFOT<FOT<TSMC<FOSMC<SMC\n";
  out << "               ";
  for (std::size_t i = 0; i < kOrder.size(); ++i) out << "ours      paper       ";
  out << '\n';
  int holds = 0;
  for (int row = 0; row < 10; ++row) {
    std::vector<double> ours;
    out << "      " << kRowNames[row] << std::string(9 - std::string(kRowNames[row]).size(), ' ');
    for (std::size_t c = 0; c < kOrder.size(); ++c) {
      const auto* r = find_run(s, kOrder[c] + suffix);
      const double v = r ? table_value(*r, row) : std::nan("");
      ours.push_back(v);
      out << fmt("%-10.4g", v) << fmt("%-12.5f", kTable2[row][c]);
    }
    const bool ok = ordered(ours);
    holds += ok;
    out << (ok ? "holds" : "does not hold") << '\n';
  }
  out << "      ordering claim holds on " << holds << " of 10 rows";
  for (const auto& c : kOrder) {
    const auto* r = find_run(s, c + suffix);
    if (r && (*r)["status"] != "ok") out << "; " << c << " " << (*r)["status"].get<std::string>();
  }
  out << "\n      (joints: MAE in degrees; X/Y/Z: end-effector MAE in mm)\n";
}

void memory_section(const nlohmann::json& s, std::ostream& out) {
  out << "(c) FFOTSMCSPO: the paper's 50-term operators vs full and fast (SOE) memory, MAE [deg / mm]\n"
         "      memory   ";
  for (int row = 0; row < 10; ++row)
    out << kRowNames[row] << std::string(9 - std::string(kRowNames[row]).size(), ' ');
  out << '\n';
  for (const std::string m : {"", "_full", "_fast"}) {
    const auto* r = find_run(s, "FFOTSMCSPO" + m);
    if (!r) continue;
    const std::string label = m.empty() ? "window50" : m.substr(1);
    out << "      " << label << std::string(9 - label.size(), ' ');
    for (int row = 0; row < 10; ++row) out << fmt("%-9.4f", table_value(*r, row));
    out << '\n';
  }
}

void chatter_section(const nlohmann::json& s, std::ostream& out) {
  out << "(d) chattering index (total variation of tau per second, N m/s) / share of samples at the\n"
         "    torque limit (%), per joint\n";
  for (const auto& r : s["runs"]) {
    const std::string name = r["controller"].get<std::string>();
    out << "      " << name << std::string(std::max<std::size_t>(1, 24 - name.size()), ' ');
    const double n = std::max(1.0, num(r["samples"]));
    for (std::size_t j = 0; j < r["saturated_samples"].size(); ++j)
      out << fmt("%8.0f", num(r["metrics"]["chattering"][j])) << "/"
          << fmt("%-5.1f", 100.0 * num(r["saturated_samples"][j]) / n);
    out << '\n';
  }
}


// ---- (0) identification of the diagonal model ------------------------------------------------

// the paper's own M_o, C_o (§2.1) and the earlier read-off stand-in (diag M(q_home), MJCF damping)
const double kPaperMo[7] = {0.213, 1.159, 0.171, 0.328, 0.0643, 0.057, 0.064};
const double kPaperCo[7] = {2.47, 10.359, 0.849, 2.21, 0.555, 0.56, 0.56};
constexpr double kReadOffCo = 1.0;  // the MJCF joint damping [N m s/rad]
constexpr double kSkip = 2.0;       // s of start-up transient left out of the fit

// Wraps the excitation controller; logs the measured q̇ it was given (what an experimenter
// records) and, as a simulation-only truth signal, the true q̈ (to check the difference against).
class ExcitationProbe final : public Controller, public TruthSignalSource {
 public:
  explicit ExcitationProbe(Controller& inner) : inner_(inner) {
    const Eigen::Index n = inner.dof();
    std::vector<std::string> measured, truth;
    for (Eigen::Index i = 1; i <= n; ++i) {
      measured.push_back("qdot_" + std::to_string(i));
      truth.push_back("qddot_true_" + std::to_string(i));
    }
    set_dof(n, measured);
    set_truth_signal_names(truth);
    qdot_ = Vector::Zero(n);
  }
  std::string_view type() const noexcept override { return "excitation_probe"; }
  void signals(Eigen::Ref<Vector> out) const noexcept override { out = qdot_; }
  void truth_signals(const JointState&, const Vector& qddot, const Vector&,
                     Eigen::Ref<Vector> out) const noexcept override {
    out = qddot;
  }

 protected:
  void do_reset(const JointState& x0, double t0) noexcept override {
    inner_.reset(x0, t0);
    qdot_.setZero();
  }
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override {
    qdot_ = in.measured.qdot;
    return inner_.update(in, tau);
  }

 private:
  Controller& inner_;
  Vector qdot_;
};

Eigen::Index column(const RunLog& log, const std::string& name) {
  for (std::size_t j = 0; j < log.columns.size(); ++j)
    if (log.columns[j] == name) return static_cast<Eigen::Index>(j);
  throw std::runtime_error("no column " + name);
}

struct Identification {
  DiagonalModel difference;  // q̈ by central difference of the measured q̇: what we use
  DiagonalModel truth;       // q̈ = the plant's true acceleration: the check
  Vector read_off_m;         // diag M(q_home)
  Vector qddot_error_rms;    // rms(central difference − true q̈) per joint [rad/s²]
  Vector qddot_rms;          // rms(true q̈) per joint [rad/s²]
  Eigen::Index samples = 0;
  std::string status;
};

int identify(const std::string& scenario, const std::string& out_dir, std::ostream& err,
             Identification& id) {
  Scenario sc;
  try {
    sc = load_scenario(scenario);
  } catch (const ScenarioError& e) {
    err << e.what() << '\n';
    return kExitBadInput;
  }
  Controller& pd = *sc.controllers.at(0).controller;
  ExcitationProbe probe(pd);
  const RunResult r = sc.simulator.run(probe);
  id.status = std::string(to_string(r.status));
  if (r.status != RunStatus::ok) {
    err << "identification run " << id.status << ": " << r.message << '\n';
    return kExitFailure;
  }
  std::filesystem::create_directories(out_dir);
  write_file_atomic(out_dir + "/excitation.csv", to_csv(r.log));
  const Eigen::Index n = sc.dof;
  const double h = sc.simulator.params().sample_time;
  const auto k0 = static_cast<Eigen::Index>(std::lround(kSkip / h));
  const Eigen::Index N = r.log.data.rows() - 1 - k0;  // k0 … rows − 2 (central difference)
  Matrix qdot(N, n), qdd_diff(N, n), qdd_true(N, n), tau(N, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const std::string s = std::to_string(j + 1);
    const Eigen::Index v = column(r.log, "qdot_" + s), a = column(r.log, "qddot_true_" + s),
                       t = column(r.log, "tau_" + s);
    for (Eigen::Index i = 0; i < N; ++i) {
      const Eigen::Index k = k0 + i;
      qdot(i, j) = r.log.data(k, v);
      qdd_diff(i, j) = (r.log.data(k + 1, v) - r.log.data(k - 1, v)) / (2.0 * h);
      qdd_true(i, j) = r.log.data(k, a);
      tau(i, j) = r.log.data(k, t);
    }
  }
  id.samples = N;
  id.qddot_error_rms =
      ((qdd_diff - qdd_true).array().square().colwise().mean()).sqrt().transpose();
  id.qddot_rms = (qdd_true.array().square().colwise().mean()).sqrt().transpose();
  for (auto* pair : {&id.difference, &id.truth}) {
    const Matrix& qdd = pair == &id.difference ? qdd_diff : qdd_true;
    if (auto e = identify_diagonal_model(qdot, qdd, tau, *pair)) {
      err << "identification: " << e->message << '\n';
      return kExitFailure;
    }
  }
  Vector q_home(n);  // the run starts at home
  for (Eigen::Index j = 0; j < n; ++j)
    q_home[j] = r.log.data(0, column(r.log, "q_" + std::to_string(j + 1)));
  Matrix M(n, n);
  sc.simulator.plant().model().mass_matrix(q_home, M);
  id.read_off_m = M.diagonal();
  return kExitOk;
}

void identification_section(const Identification& id, std::ostream& out) {
  out << "(0) identified diagonal model on the Panda plant: PD + gravity compensation tracking one\n"
         "    sine per joint about home (scenarios/wang2020/panda_identification.yaml), q̈ by a central\n"
         "    difference of the measured q̇, tau_j = M_o,j q̈_j + C_o,j q̇_j + b_j by least squares\n"
         "    (QR), "
      << id.samples << " samples after the first 2 s; check: the same fit on the true q̈\n";
  out << "      joint  M_o      C_o      b        R²      rms res  | true q̈: M_o    C_o     R²     "
         "| diag M(home)  paper M_o  paper C_o\n";
  for (Eigen::Index j = 0; j < id.difference.m_o.size(); ++j) {
    const auto& d = id.difference;
    const auto& t = id.truth;
    out << "      " << j + 1 << "      " << fmt("%-9.4f", d.m_o[j]) << fmt("%-9.4f", d.c_o[j])
        << fmt("%-9.3f", d.b[j]) << fmt("%-8.4f", d.r_squared[j])
        << fmt("%-9.3g", d.residual_rms[j]) << "|          " << fmt("%-8.4f", t.m_o[j])
        << fmt("%-8.4f", t.c_o[j]) << fmt("%-7.4f", t.r_squared[j]) << "| "
        << fmt("%-14.4f", id.read_off_m[j]) << fmt("%-11.4g", kPaperMo[j])
        << fmt("%.4g", kPaperCo[j]) << '\n';
  }
  out << "      central difference vs true q̈: rms error / rms q̈ per joint:";
  for (Eigen::Index j = 0; j < id.qddot_rms.size(); ++j)
    out << ' ' << fmt("%.2g", id.qddot_error_rms[j] / id.qddot_rms[j]);
  out << "\n      (read-off stand-in it replaces: M_o = diag M(home), C_o = " << kReadOffCo
      << " N m s/rad, the MJCF joint damping)\n";
}

// ---- (e) sensitivity: the same runs under perturbations far below anything physical -----------

constexpr int kPerturbations = 5;       // K perturbed runs beside the unperturbed one
constexpr double kDelta = 1e-12;        // [rad] run k starts at q(0) + k δ on every joint
constexpr int kMetrics = 11;            // the ten Table 2 rows and rms_norm
using MetricRow = std::array<double, kMetrics>;

MetricRow metric_row(const nlohmann::json& run) {
  MetricRow v{};
  for (int row = 0; row < 10; ++row) v[static_cast<std::size_t>(row)] = table_value(run, row);
  v[10] = num(run["metrics"]["rms_norm"]);
  return v;
}

// per controller name: run 0 unperturbed (the table's own run), runs 1..K perturbed
using Ensemble = std::map<std::string, std::vector<MetricRow>>;

int perturbed_runs(const std::string& scenario, const nlohmann::json& arm,
                   const std::vector<std::string>& names, std::ostream& err, Ensemble& ens) {
  for (const auto& name : names) {
    const auto* r = find_run(arm, name);
    if (!r) {
      err << "sensitivity: no run " << name << '\n';
      return kExitFailure;
    }
    ens[name] = {metric_row(*r)};
  }
  const YamlNode root(YAML::LoadFile(scenario), "", scenario);
  const Vector q0 = root.child("initial_state").vector("q", 7);
  for (int k = 1; k <= kPerturbations; ++k) {
    std::string q = "initial_state.q=[";
    for (Eigen::Index j = 0; j < q0.size(); ++j)
      q += (j ? ", " : "") + fmt("%.17g", q0[j] + kDelta * k);
    LoadOptions o;
    o.overrides = {q + "]"};
    o.controllers = names;
    Scenario sc;
    try {
      sc = load_scenario(scenario, o);
    } catch (const ScenarioError& e) {
      err << e.what() << '\n';
      return kExitBadInput;
    }
    for (auto& c : sc.controllers) {
      const RunResult result = sc.simulator.run(*c.controller);
      ens[c.name].push_back(metric_row({{"metrics", metrics_json(result.metrics)}}));
    }
  }
  return kExitOk;
}

void sensitivity_section(const Ensemble& ens, const std::string& suffix, const std::string& title,
                         std::ostream& out, std::ostream& csv) {
  const std::size_t runs = ens.at(kOrder[0] + suffix).size();
  out << title << '\n';
  out << "      row      ";
  for (const auto& c : kOrder) out << c << std::string(26 - c.size(), ' ');
  out << "ordering holds\n";
  std::vector<int> rows_held(runs, 0);
  for (int row = 0; row < kMetrics; ++row) {
    const auto i = static_cast<std::size_t>(row);
    const std::string label = row < 10 ? kRowNames[row] : "rms_norm";
    out << "      " << label << std::string(9 - label.size(), ' ');
    for (const auto& c : kOrder) {
      double lo = INFINITY, hi = -INFINITY, sum = 0.0;
      for (const auto& v : ens.at(c + suffix)) {
        lo = std::min(lo, v[i]);
        hi = std::max(hi, v[i]);
        sum += v[i];
      }
      const std::string range = fmt("%.4g", lo) + ".." + fmt("%.4g", hi);
      out << range << std::string(range.size() < 21 ? 21 - range.size() : 1, ' ')
          << fmt("%3.0f%%", 100.0 * (hi - lo) / (sum / static_cast<double>(runs))) << ' ';
    }
    if (row < 10) {
      int held = 0;
      for (std::size_t k = 0; k < runs; ++k) {
        std::vector<double> v;
        for (const auto& c : kOrder) v.push_back(ens.at(c + suffix)[k][i]);
        const bool ok = ordered(v);
        held += ok;
        rows_held[k] += ok;
      }
      out << held << " of " << runs << " runs";
    }
    out << '\n';
  }
  const auto [fewest, most] = std::minmax_element(rows_held.begin(), rows_held.end());
  out << "      ordering claim holds on " << *fewest << ".." << *most << " of 10 rows over the "
      << runs << " runs\n";
  for (const auto& c : kOrder)
    for (std::size_t k = 0; k < runs; ++k) {
      csv << c + suffix << ',' << k;
      for (double v : ens.at(c + suffix)[k]) csv << ',' << fmt("%.17g", v);
      csv << '\n';
    }
}

int sensitivity(const std::string& scenario, const nlohmann::json& arm, const std::string& out_dir,
                std::ostream& out, std::ostream& err) {
  std::vector<std::string> names;
  for (const std::string suffix : {"", "_paper_model"})
    for (const auto& c : kOrder) names.push_back(c + suffix);
  Ensemble ens;
  if (int st = perturbed_runs(scenario, arm, names, err, ens)) return st;
  out << "(e) sensitivity of Table 2: the same runs with q(0) offset by k * " << fmt("%g", kDelta)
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

}  // namespace

int reproduce_wang2020(const std::string& out_dir, std::ostream& out, std::ostream& err) {
  std::string dir = ROBOSMC_SOURCE_DIR "/scenarios/wang2020";
  if (!std::filesystem::exists(dir)) dir = ROBOSMC_DATA_DIR "/scenarios/wang2020";
  nlohmann::json siso, arm;
  Identification id;
  if (int st = identify(dir + "/panda_identification.yaml", out_dir + "/panda_identification", err,
                        id))
    return st;
  identification_section(id, out);
  out << '\n';
  if (int st = run(dir + "/siso_axis.yaml", out_dir + "/siso_axis", err, siso)) return st;
  siso_section(siso, out);
  out << '\n';
  if (int st = run(dir + "/panda_7dof.yaml", out_dir + "/panda_7dof", err, arm)) return st;
  annotate_table2(out_dir + "/panda_7dof", arm);
  out << "(b) Table 2, Wang 2020 §4.2, on the Panda plant (MuJoCo), h = 2 ms, 37.5 s, paper's gains\n"
         "    (STAND-INS: robot, trajectory, beta_7 = 0.9, SPO eps0/g1/g2; see docs/wang2020.md)\n";
  table2_section(arm, "", "    identified diagonal model (section (0)), exact SPO:", out);
  table2_section(arm, "_paper_model", "    the paper's M_o, C_o, exact SPO:", out);
  table2_section(arm, "_euler", "    identified model, literal explicit-Euler SPO:", out);
  out << '\n';
  memory_section(arm, out);
  out << '\n';
  chatter_section(arm, out);
  out << '\n';
  if (int st = sensitivity(dir + "/panda_7dof.yaml", arm, out_dir, out, err)) return st;
  out << "outputs in " << out_dir << "/\n";
  return kExitOk;
}

}  // namespace robosmc::app
