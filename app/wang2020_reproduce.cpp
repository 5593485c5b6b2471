// `robosmc reproduce wang2020`: the SISO comparison of §4.1 and Table 2 of §4.2, with the paper's
// numbers beside ours, verdicts, the memory comparison and the chattering / saturation table.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/run_command.hpp"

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

}  // namespace

int reproduce_wang2020(const std::string& out_dir, std::ostream& out, std::ostream& err) {
  std::string dir = ROBOSMC_SOURCE_DIR "/scenarios/wang2020";
  if (!std::filesystem::exists(dir)) dir = ROBOSMC_DATA_DIR "/scenarios/wang2020";
  nlohmann::json siso, arm;
  if (int st = run(dir + "/siso_axis.yaml", out_dir + "/siso_axis", err, siso)) return st;
  siso_section(siso, out);
  out << '\n';
  if (int st = run(dir + "/panda_7dof.yaml", out_dir + "/panda_7dof", err, arm)) return st;
  out << "(b) Table 2, Wang 2020 §4.2, on the Panda plant (MuJoCo), h = 2 ms, 37.5 s, paper's gains\n"
         "    (STAND-INS: robot, trajectory, beta_7 = 0.9, SPO eps0/g1/g2; see docs/wang2020.md)\n";
  table2_section(arm, "", "    identified diagonal model (diag M(q_home), C_o = 1), exact SPO:", out);
  table2_section(arm, "_paper_model", "    the paper's M_o, C_o, exact SPO:", out);
  table2_section(arm, "_euler", "    identified model, literal explicit-Euler SPO:", out);
  out << '\n';
  memory_section(arm, out);
  out << '\n';
  chatter_section(arm, out);
  out << "outputs in " << out_dir << "/\n";
  return kExitOk;
}

}  // namespace robosmc::app
