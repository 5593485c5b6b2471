#include "app/report/figure_plan.hpp"

#include "app/output/output_folder.hpp"
#include "app/output/timeseries.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <tuple>

namespace robosmc::app::figure_plan {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// gnuplot single-quoted string: '' stands for '
std::string gp_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

// gnuplot double-quoted string, where \n breaks the line
std::string gp_dquote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

std::string gp_number(double v) {
  if (!std::isfinite(v)) return "NaN";
  std::ostringstream os;
  os << std::setprecision(10) << v;
  return os.str();
}

nlohmann::json read_summary(const fs::path& dir) {
  const fs::path summary = dir / "summary.json";
  if (!fs::exists(summary)) return nlohmann::json::object();
  return read_summary_file(summary.string());
}

const std::vector<std::vector<double>>& Tables::of(const Run& r) {
  auto it = cache_.find(r.csv.string());
  if (it != cache_.end()) return it->second;
  Timeseries ts;
  try {
    ts = read_timeseries(r.csv.string());
  } catch (const std::runtime_error& e) {
    throw FigureError(e.what());
  }
  std::vector<std::vector<double>> columns;  // 1-based
  columns.reserve(ts.values.size() + 1);
  columns.emplace_back();
  for (auto& c : ts.values) columns.push_back(std::move(c));
  return cache_.emplace(r.csv.string(), std::move(columns)).first->second;
}

bool is_timeseries_file(const fs::path& p) {
  const std::string name = p.filename().string();
  for (const std::string_view end : {".csv", ".csv.zst"})
    if (name.size() > end.size() && name.compare(name.size() - end.size(), end.size(), end) == 0)
      return true;
  return false;
}

namespace {
std::string controller_of(const fs::path& file) {
  const std::string name = file.filename().string();
  return name.substr(0, name.find(".csv"));
}
}  // namespace

std::vector<Run> read_runs(const fs::path& dir, const nlohmann::json& summary) {
  std::vector<Run> runs;
  if (summary.contains("runs")) {
    for (const auto& r : summary["runs"]) {
      const std::string name = r.value("controller", "");
      runs.push_back({name, dir / r.value("timeseries", name + ".csv"), {},
                      r.value("status", "ok") == "ok", r});
    }
  } else {
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file() && is_timeseries_file(entry.path()) && entry.path().filename().string()[0] != '.')
        runs.push_back({controller_of(entry.path()), entry.path(), {}, true, nullptr});
    std::sort(runs.begin(), runs.end(),
              [](const Run& a, const Run& b) { return a.controller < b.controller; });
  }
  for (Run& run : runs) {
    std::vector<std::string> header;
    try {
      header = read_timeseries_columns(run.csv.string());
    } catch (const std::runtime_error& e) {
      throw FigureError(std::string("cannot read the header of ") + e.what());
    }
    for (std::size_t k = 0; k < header.size(); ++k) run.column[header[k]] = static_cast<int>(k + 1);
    if (!run.column.count("t")) throw FigureError(run.csv.string() + " has no t column");
  }
  return runs;
}

std::vector<Group> read_groups(const nlohmann::json& summary, const std::vector<Run>& runs) {
  std::vector<Group> groups;
  for (const auto& g : summary.value("figures", nlohmann::json::array())) {
    Group group{"fig_" + g.value("name", std::string("group")), g.value("title", ""), {}};
    const auto names = g.value("controllers", std::vector<std::string>{});
    // in the group's order; a controller that was not run (--controller) is left out
    for (const auto& name : names)
      for (const Run& r : runs)
        if (r.controller == name) group.runs.push_back(&r);
    if (names.empty())
      for (const Run& r : runs) group.runs.push_back(&r);
    if (g.contains("zoom") && g["zoom"].size() == 2) {
      group.zoom_begin = g["zoom"][0].get<double>();
      group.zoom_end = g["zoom"][1].get<double>();
    }
    if (!group.runs.empty()) groups.push_back(std::move(group));
  }
  if (groups.empty()) {
    Group all{"fig", "", {}};
    for (const Run& r : runs) all.runs.push_back(&r);
    groups.push_back(std::move(all));
  }
  return groups;
}

bool logs(const Run& r, const std::string& column) { return r.column.count(column) > 0; }

std::vector<double> series_values(const Series& s, Tables& tables) {
  const auto& table = tables.of(*s.run);
  const auto column = [&](const std::string& name) -> const std::vector<double>& {
    return table[static_cast<std::size_t>(s.run->column.at(name))];
  };
  if (!s.norm) return column(s.columns.at(0));
  std::vector<double> v(column("t").size(), 0.0);
  for (const auto& c : s.columns) {
    const auto& x = column(c);
    for (std::size_t k = 0; k < v.size(); ++k) v[k] += x[k] * x[k];
  }
  for (double& x : v) x = std::sqrt(x);
  return v;
}

std::string colour(std::size_t k) {
  static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                  "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  return colours[k % 8];
}

namespace {

int joints_of(const std::vector<const Run*>& runs, const std::string& prefix) {
  int n = 0;
  for (const Run* r : runs)
    while (r->column.count(prefix + std::to_string(n + 1))) ++n;
  return n;
}

Panel make_panel(std::string ylabel) {
  Panel panel;
  panel.ylabel = std::move(ylabel);
  return panel;
}

// summary.json's name of the group ("" for the default group)
std::string group_name(const Group& g) {
  return g.stem == "fig" ? std::string() : g.stem.substr(4);
}

Plan make_plan(Figure figure, std::vector<std::string> legend) {
  Plan plan;
  plan.figure = std::move(figure);
  plan.legend = std::move(legend);
  return plan;
}

// the range of the finite runs' values over the panel's time window
// on a log axis the lower bound is the 0.5 % quantile of the positive values, so a run that
// starts on the reference (‖e‖ = 1e-16 at t = 0) does not spend ten decades on its first samples
Range data_range(const Panel& panel, Tables& tables, bool finite_runs_only) {
  Range range;
  std::vector<double> positive;
  for (const Series& s : panel.series) {
    if (finite_runs_only && !s.run->ok) continue;
    const auto& t = tables.of(*s.run)[static_cast<std::size_t>(s.run->column.at("t"))];
    const std::vector<double> values = series_values(s, tables);
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (panel.x_end > panel.x_begin && (t[k] < panel.x_begin || t[k] > panel.x_end)) continue;
      const double v = values[k];
      if (!panel.log_y) range.add(v);
      else if (v > 0.0 && std::isfinite(v)) positive.push_back(v);
    }
  }
  if (panel.log_y && !positive.empty()) {
    const auto low = positive.begin() + static_cast<std::ptrdiff_t>(positive.size() / 200);
    std::nth_element(positive.begin(), low, positive.end());
    range.add(*low);
    range.add(*std::max_element(positive.begin(), positive.end()));
  }
  if (range.empty()) return range;
  if (panel.log_y) {
    range.lo /= 2.0, range.hi *= 2.0;
  } else {
    const double pad = range.hi > range.lo ? 0.05 * (range.hi - range.lo)
                                           : std::max(1e-12, 0.1 * std::abs(range.hi));
    range.lo -= pad, range.hi += pad;
  }
  return range;
}

std::string legend_title(const Run& r) { return r.ok ? r.controller : r.controller + " (diverged)"; }

// per joint, one line per run of the group that logs the column; a run keeps its colour
Panel joint_panel(const Group& g, const std::string& column, const std::string& ylabel) {
  Panel panel = make_panel(ylabel);
  for (std::size_t k = 0; k < g.runs.size(); ++k)
    if (logs(*g.runs[k], column)) panel.series.push_back({g.runs[k], {column}, legend_title(*g.runs[k]), k});
  return panel;
}

std::vector<std::string> legend_of(const Group& g, const std::string& column) {
  std::vector<std::string> legend;
  for (const Run* r : g.runs)
    if (logs(*r, column)) legend.push_back(legend_title(*r));
  return legend;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// fits the y axes to the runs that stayed finite when some did not, and to the zoom window;
// says so in the note
void fit_axes(Plan& p, const Group& g, Tables& tables) {
  std::erase_if(p.panels, [&](const Panel& panel) {
    if (!panel.drop_if_zero) return false;
    for (const Series& s : panel.series) {
      const auto& values = tables.of(*s.run)[static_cast<std::size_t>(s.run->column.at(s.columns[0]))];
      if (std::any_of(values.begin(), values.end(), [](double v) { return v != 0.0; })) return false;
    }
    return true;
  });
  std::vector<std::string> diverged;
  bool any_ok = false;
  for (const Run* r : g.runs) {
    if (r->ok) any_ok = true;
    else diverged.push_back(r->controller);
  }
  const bool clip = any_ok && !diverged.empty();
  for (Panel& panel : p.panels)
    if (panel.bars.empty() && (clip || panel.x_end > panel.x_begin || panel.log_y))
      panel.y = data_range(panel, tables, clip);
  if (clip)
    p.note = "y axes fitted to the runs that stayed finite; off scale: " + joined(diverged);
}

const char* kJointUnit = "rad";

std::vector<Plan> group_plans(const Group& g, Tables* tables) {
  std::vector<Plan> plans;
  const std::string suffix = g.title.empty() ? "" : " — " + g.title;
  auto new_plan = [&](const std::string& what, const std::string& name,
                      std::vector<std::string> legend) {
    Plan p = make_plan(
        {what + suffix, g.stem + "_" + name + ".png", g.stem + "_" + name + ".svg", group_name(g)},
        std::move(legend));
    p.heading = what;
    p.subtitle = g.title;
    return p;
  };
  const int n = joints_of(g.runs, "e_");
  const bool task = std::any_of(g.runs.begin(), g.runs.end(),
                                [](const Run* r) { return logs(*r, "ee_err_x"); });

  if (n > 0) {  // error per joint
    Plan p = new_plan("tracking error per joint", "error", legend_of(g, "e_1"));
    for (int i = 1; i <= n; ++i)
      p.panels.push_back(joint_panel(g, "e_" + std::to_string(i),
                                     "e_{" + std::to_string(i) + "} [" + kJointUnit + "]"));
    plans.push_back(std::move(p));
  }
  if (n > 0 && g.zoom_end > g.zoom_begin) {  // the magnified view
    std::ostringstream what;
    what << "tracking error, magnified: t in [" << g.zoom_begin << ", " << g.zoom_end << "] s";
    Plan p = new_plan(what.str(), "error_zoom", legend_of(g, "e_1"));
    for (int i = 1; i <= n; ++i)
      p.panels.push_back(joint_panel(g, "e_" + std::to_string(i),
                                     "e_{" + std::to_string(i) + "} [" + kJointUnit + "]"));
    if (task)
      for (const char* axis : {"x", "y", "z"}) {
        p.panels.push_back(joint_panel(g, std::string("ee_err_") + axis,
                                       std::string("e_{") + axis + "} [m]"));
        p.panels.back().drop_if_zero = true;
      }
    for (Panel& panel : p.panels) panel.x_begin = g.zoom_begin, panel.x_end = g.zoom_end;
    plans.push_back(std::move(p));
  }
  if (n > 0) {  // the error norm on a log axis: decades apart stay visible
    Plan p = new_plan("tracking error norm, log scale", "error_norm", legend_of(g, "e_1"));
    Panel panel = make_panel(std::string("‖e‖ [") + kJointUnit + "]");
    panel.log_y = true;
    for (std::size_t k = 0; k < g.runs.size(); ++k) {
      std::vector<std::string> cols;
      for (int i = 1; i <= n; ++i)
        if (logs(*g.runs[k], "e_" + std::to_string(i))) cols.push_back("e_" + std::to_string(i));
      if (cols.empty()) continue;
      panel.series.push_back({g.runs[k], cols, legend_title(*g.runs[k]), k, true});
    }
    p.panels.push_back(std::move(panel));
    p.panel_height = 360;
    plans.push_back(std::move(p));
  }
  if (task) {  // end-effector position error
    Plan p = new_plan("end-effector position error", "ee_error", legend_of(g, "ee_err_x"));
    for (const char* axis : {"x", "y", "z"}) {
      p.panels.push_back(
          joint_panel(g, std::string("ee_err_") + axis, std::string("e_{") + axis + "} [m]"));
      p.panels.back().drop_if_zero = true;
    }
    plans.push_back(std::move(p));
  }
  for (const auto& [prefix, symbol, unit, what, name] :
       {std::tuple{"tau_", "τ", "N·m", "joint torque", "torque"},
        std::tuple{"s_", "s", "controller-defined", "sliding variable", "sliding"}}) {
    const int m = joints_of(g.runs, prefix);
    if (m == 0) continue;
    Plan p = new_plan(what, name, legend_of(g, std::string(prefix) + "1"));
    for (int i = 1; i <= m; ++i)
      p.panels.push_back(joint_panel(g, prefix + std::to_string(i),
                                     std::string(symbol) + "_{" + std::to_string(i) + "} [" +
                                         unit + "]"));
    plans.push_back(std::move(p));
  }
  if (tables)
    for (Plan& p : plans) fit_axes(p, g, *tables);
  return plans;
}

double metric(const Run& r, const std::string& key, int joint = -1) {
  const nlohmann::json m = r.entry.is_object() ? r.entry.value("metrics", nlohmann::json::object())
                                               : nlohmann::json::object();
  if (!m.contains(key)) return NAN;
  const nlohmann::json& a = m[key];
  if (joint < 0) return a.is_number() ? a.get<double>() : NAN;
  const auto i = static_cast<std::size_t>(joint);
  return a.is_array() && i < a.size() && a[i].is_number() ? a[i].get<double>() : NAN;
}

double paper_value(const Run& r, const std::string& key, std::size_t i) {
  if (!r.entry.is_object() || !r.entry.contains("paper") || !r.entry["paper"].contains(key))
    return NAN;
  const nlohmann::json& a = r.entry["paper"][key];
  return a.is_array() && i < a.size() && a[i].is_number() ? a[i].get<double>() : NAN;
}

// clustered bars of a per-joint (or per-axis) metric, one bar per run in each cluster, and
// black crosses at the paper's values where run entries carry "paper": {key: [...]}
Panel cluster_panel(const Group& g, const std::string& key,
                    const std::vector<std::string>& categories, const std::string& ylabel,
                    const std::string& block, std::string& datablocks) {
  const std::size_t runs = g.runs.size();
  bool paper = false;
  std::ostringstream data;
  data << block << " << EOD\n";
  for (std::size_t i = 0; i < categories.size(); ++i) {
    data << gp_dquote(categories[i]);
    for (const Run* r : g.runs) data << ' ' << gp_number(metric(*r, key, static_cast<int>(i)));
    for (const Run* r : g.runs) {
      const double v = paper_value(*r, key, i);
      paper = paper || std::isfinite(v);
      data << ' ' << gp_number(v);
    }
    data << '\n';
  }
  data << "EOD\n";
  datablocks += data.str();

  constexpr int kGap = 1;  // bar widths between clusters
  std::ostringstream plot;
  plot << "set datafile separator whitespace\nset style data histogram\n"
       << "set style histogram clustered gap " << kGap << "\n"
       << "set style fill solid 0.8 border -1\nset boxwidth 0.9\nset xtics norotate noenhanced\n"
       << "plot ";
  for (std::size_t k = 0; k < runs; ++k)
    plot << (k ? ", " : "") << block << " using " << k + 2 << (k ? "" : ":xtic(1)") << " lc rgb '"
         << colour(k) << "' title " << gp_quote(g.runs[k]->controller) << " noenhanced";
  // a bar k of cluster i is centred at i + (k - (runs - 1) / 2) / (runs + gap)
  if (paper)
    for (std::size_t k = 0; k < runs; ++k)
      plot << ", " << block << " using ($0 + " << gp_number((static_cast<double>(k) - (static_cast<double>(runs) - 1.0) / 2.0) / static_cast<double>(runs + kGap))
           << "):" << runs + 2 + k << " with points pt 2 ps 1.6 lw 2 lc rgb 'black' "
           << (k ? std::string("notitle") : std::string("title 'paper'"));
  plot << '\n';
  Panel panel = make_panel(ylabel);
  panel.log_y = true;
  panel.bars = plot.str();
  panel.xlabel = "";
  return panel;
}

// bars: ‖e‖_RMS per controller (mean ± sd over seeds where the reproduction ran several, and
// the paper's value where it gives one), and the MAE of each joint per controller
std::optional<Plan> metric_plan(const Group& g, int index) {
  if (g.runs.empty() || !g.runs.front()->entry.is_object()) return std::nullopt;
  const std::string suffix = g.title.empty() ? "" : " — " + g.title;
  Plan p = make_plan(
      {"error metrics" + suffix, g.stem + "_metrics.png", g.stem + "_metrics.svg", group_name(g)},
      {});
  p.heading = "error metrics";
  p.subtitle = g.title;
  const std::string rms_block = "$rms" + std::to_string(index);
  const std::string mae_block = "$mae" + std::to_string(index);
  bool seeds = false, paper = false;
  long seed_count = 0;
  std::ostringstream rms;
  rms << rms_block << " << EOD\n";
  for (const Run* r : g.runs) {
    double mean = metric(*r, "rms_norm"), sd = 0.0, reference = NAN;
    if (r->entry.contains("over_seeds")) {
      const auto& o = r->entry["over_seeds"];
      mean = o.value("rms_norm_mean", double(NAN));
      sd = o.value("rms_norm_sd", 0.0);
      seed_count = o.value("seeds", 0L);
      seeds = true;
    }
    if (r->entry.contains("paper") && r->entry["paper"].contains("rms_norm")) {
      reference = r->entry["paper"].value("rms_norm", double(NAN));
      paper = true;
    }
    rms << gp_dquote(r->controller) << ' ' << gp_number(mean) << ' ' << gp_number(sd)
        << ' ' << gp_number(reference) << '\n';
  }
  rms << "EOD\n";
  p.datablocks = rms.str();

  std::ostringstream rms_plot;
  rms_plot << "set datafile separator whitespace\nset style data histogram\nset style histogram errorbars gap 2 lw 1.5\n"
           << "set style fill solid 0.8 border -1\nset boxwidth 0.9\n"
           << (g.runs.size() > 5 ? "set xtics rotate by -20 noenhanced\n"
                                 : "set xtics norotate noenhanced\n")
           << (seeds || paper ? "" : "unset key\n")
           << "plot " << rms_block << " using 2:3:xtic(1) lc rgb '#1f77b4' "
           << (seeds || paper ? "title " + gp_quote(seeds ? "reproduction, mean ± sd over " +
                                                              std::to_string(seed_count) + " seeds"
                                                        : "reproduction") +
                                    " noenhanced"
                              : std::string("notitle"));
  if (paper) rms_plot << ", '' using 4:(0) lc rgb '#aaaaaa' title 'paper'";
  rms_plot << '\n';
  Panel rms_panel = make_panel(std::string("‖e‖_{RMS} [") + kJointUnit + "]");
  rms_panel.log_y = true;
  rms_panel.bars = rms_plot.str();
  rms_panel.xlabel = "";
  p.panels.push_back(std::move(rms_panel));
  p.legend.push_back(seeds ? "reproduction, mean ± sd over " + std::to_string(seed_count) + " seeds"
                           : "reproduction");

  const int n = joints_of(g.runs, "e_");
  std::vector<std::string> joints, axes = {"x", "y", "z"};
  for (int i = 1; i <= n; ++i) joints.push_back("joint " + std::to_string(i));
  if (n > 0)
    p.panels.push_back(cluster_panel(g, "mae", joints, std::string("MAE [") + kJointUnit + "]",
                                     "$mae" + std::to_string(index), p.datablocks));
  if (std::any_of(g.runs.begin(), g.runs.end(), [](const Run* r) {
        return r->entry.is_object() &&
               r->entry.value("metrics", nlohmann::json::object()).contains("mae_task");
      }))
    p.panels.push_back(cluster_panel(g, "mae_task", axes, "end-effector MAE [m]",
                                     "$task" + std::to_string(index), p.datablocks));
  for (const Run* r : g.runs) p.legend.push_back(r->controller);
  p.panel_height = 300;
  return p;
}

}  // namespace

std::vector<Plan> plan(const std::vector<Run>& runs, const std::vector<Group>& groups,
                       Tables* tables) {
  std::vector<Plan> plans;
  int index = 0;
  for (const Group& g : groups) {
    for (Plan& p : group_plans(g, tables)) plans.push_back(std::move(p));
    if (auto m = metric_plan(g, index++)) plans.push_back(std::move(*m));
  }
  // estimates a controller logs as <base>_hat_i beside the truth <base>_i the simulator logs
  struct Estimated {
    const char* base;
    const char* symbol;  // enhanced text
    const char* unit;
    const char* what;
  };
  static const Estimated kEstimated[] = {
      {"psi", "ψ", "rad/s²", "perturbation (observer)"},
      {"qdot", "q̇", "rad/s", "velocity (differentiator)"},
      {"qddot", "q̈", "rad/s²", "acceleration (differentiator)"},
      {"sdot", "ṡ", "rad/s²", "sliding-variable rate (differentiator)"}};
  for (const auto& r : runs) {
    std::vector<Panel> panels;
    std::string what;
    for (const auto& q : kEstimated) {
      const std::string base = q.base;
      if (!logs(r, base + "_hat_1") || !logs(r, base + "_1")) continue;
      what += (what.empty() ? "" : ", ") + std::string(q.what);
      for (int i = 1; logs(r, base + "_hat_" + std::to_string(i)); ++i) {
        const std::string j = std::to_string(i);
        Panel panel = make_panel(std::string(q.symbol) + "_{" + j + "} [" + q.unit + "]");
        // the truth drawn over the estimate, so a noisy estimate does not hide it
        panel.series.push_back({&r, {base + "_hat_" + j}, "estimate", 1});
        panel.series.push_back({&r, {base + "_" + j}, "true", 7});
        panels.push_back(std::move(panel));
      }
    }
    if (panels.empty()) continue;
    Plan p = make_plan(
        {"estimates against the truth: " + r.controller + " (" + what + ")",
         "fig_estimate_" + r.controller + ".png", "fig_estimate_" + r.controller + ".svg", ""},
        {"estimate"});
    p.heading = "estimates against the truth: " + r.controller;
    // the first group that draws the controller (else the first group) holds its estimate
    const auto home = std::find_if(groups.begin(), groups.end(), [&r](const Group& g) {
      return std::find(g.runs.begin(), g.runs.end(), &r) != g.runs.end();
    });
    if (!groups.empty()) p.figure.group = group_name(home == groups.end() ? groups.front() : *home);
    p.subtitle = what;
    p.panels = std::move(panels);
    plans.push_back(std::move(p));
  }
  return plans;
}

}  // namespace robosmc::app::figure_plan
