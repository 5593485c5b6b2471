#include "app/figures.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <unistd.h>

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

struct Run {
  std::string controller;
  fs::path csv;
  std::map<std::string, int> column;  // name -> 1-based gnuplot column
  long rows = 0;
};

// a quantity drawn per joint: column prefix, y label (enhanced text), title, file stem
struct Quantity {
  std::string prefix;
  std::string symbol;
  std::string unit;
  std::string title;
  std::string stem;
};

const Quantity kQuantities[] = {
    {"e_", "e", "rad", "tracking error per joint", "fig_error"},
    {"tau_", "τ", "N·m", "joint torque", "fig_torque"},
    {"s_", "s", "controller-defined", "sliding variable", "fig_sliding"},
};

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

std::vector<Run> read_runs(const fs::path& dir) {
  std::vector<Run> runs;
  const fs::path summary = dir / "summary.json";
  std::vector<std::pair<std::string, std::string>> files;  // controller, csv name
  std::map<std::string, long> samples;
  if (fs::exists(summary)) {
    nlohmann::json s;
    try {
      std::ifstream(summary) >> s;
    } catch (const std::exception& e) {
      throw FigureError("cannot read " + summary.string() + ": " + e.what());
    }
    for (const auto& r : s.value("runs", nlohmann::json::array())) {
      const std::string name = r.value("controller", "");
      files.emplace_back(name, r.value("timeseries", name + ".csv"));
      samples[name] = r.value("samples", 0L);
    }
  } else {
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().extension() == ".csv")
        files.emplace_back(entry.path().stem().string(), entry.path().filename().string());
    std::sort(files.begin(), files.end());
  }
  for (const auto& [name, file] : files) {
    Run run{name, dir / file, {}, samples[name]};
    std::ifstream in(run.csv);
    std::string header;
    if (!in || !std::getline(in, header))
      throw FigureError("cannot read the header of " + run.csv.string());
    std::stringstream cols(header);
    std::string c;
    for (int k = 1; std::getline(cols, c, ','); ++k) run.column[c] = k;
    if (!run.column.count("t")) throw FigureError(run.csv.string() + " has no t column");
    if (run.rows <= 0) {
      std::string line;
      while (std::getline(in, line)) ++run.rows;
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

int joints_of(const std::vector<Run>& runs, const std::string& prefix) {
  int n = 0;
  for (const auto& r : runs)
    while (r.column.count(prefix + std::to_string(n + 1))) ++n;
  return n;
}

bool logs(const Run& r, const std::string& prefix) { return r.column.count(prefix + "1") > 0; }

// one figure: the panel bodies of a multiplot, drawn once per terminal
struct Panel {
  std::string ylabel;
  std::vector<std::string> lines;  // gnuplot plot clauses
};

struct Plan {
  Figure figure;
  std::vector<Panel> panels;
  std::vector<std::string> legend;  // titles of the lines, in order (for the key width)
};

std::string line_style(std::size_t k) {
  // eight colours, then the same colours dashed: up to 32 lines stay distinguishable
  static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                  "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  return "lc rgb '" + std::string(colours[k % 8]) + "' dt " + std::to_string(k / 8 % 4 + 1);
}

std::string clause(const Run& r, const std::string& column, long max_points, std::size_t style,
                   const std::string& title) {
  const long every = std::max(1L, (r.rows + max_points - 1) / max_points);
  std::ostringstream os;
  os << gp_quote(r.csv.string()) << " skip 1 every " << every << " using " << r.column.at("t")
     << ':' << r.column.at(column) << " with lines " << line_style(style) << " lw 1.5 title "
     << gp_quote(title) << " noenhanced";
  return os.str();
}

std::vector<Plan> plan(const std::vector<Run>& runs, long max_points) {
  std::vector<Plan> plans;
  for (const auto& q : kQuantities) {
    const int n = joints_of(runs, q.prefix);
    if (n == 0) continue;
    Plan p{{q.title, q.stem + ".png", q.stem + ".svg"}, {}, {}};
    for (const auto& r : runs)
      if (logs(r, q.prefix)) p.legend.push_back(r.controller);
    for (int i = 1; i <= n; ++i) {
      Panel panel{q.symbol + "_{" + std::to_string(i) + "} [" + q.unit + "]", {}};
      std::size_t k = 0;
      for (const auto& r : runs) {
        if (!logs(r, q.prefix)) continue;
        const std::string col = q.prefix + std::to_string(i);
        if (r.column.count(col)) panel.lines.push_back(clause(r, col, max_points, k, r.controller));
        ++k;  // a controller keeps its colour in every panel
      }
      p.panels.push_back(std::move(panel));
    }
    plans.push_back(std::move(p));
  }
  for (const auto& r : runs) {
    if (!logs(r, "psi_hat_") || !logs(r, "psi_")) continue;
    Plan p{{"disturbance estimate against truth: " + r.controller,
            "fig_estimate_" + r.controller + ".png", "fig_estimate_" + r.controller + ".svg"},
           {},
           {"ψ_1 estimate"}};
    for (int i = 1; r.column.count("psi_hat_" + std::to_string(i)); ++i) {
      const std::string j = std::to_string(i);
      Panel panel{"ψ_{" + j + "} [rad/s²]", {}};
      if (r.column.count("psi_" + j))
        panel.lines.push_back(clause(r, "psi_" + j, max_points, 7, "ψ_" + j + " true"));
      panel.lines.push_back(clause(r, "psi_hat_" + j, max_points, 1, "ψ_" + j + " estimate"));
      p.panels.push_back(std::move(panel));
    }
    plans.push_back(std::move(p));
  }
  return plans;
}

constexpr int kWidth = 1100;       // [px]
constexpr int kPanelHeight = 230;  // [px]
constexpr int kTitleHeight = 50;   // [px]

std::string multiplot(const Plan& p, const std::string& scenario) {
  const double height = kTitleHeight + kPanelHeight * static_cast<double>(p.panels.size());
  std::size_t longest = 0;
  for (const auto& t : p.legend) longest = std::max(longest, t.size());
  // room on the right for the key: about 9 px per character, the sample line and the box
  const double right = 1.0 - (static_cast<double>(longest) * 9.0 + 110.0) / kWidth;
  std::ostringstream os;
  os << "set multiplot layout " << p.panels.size() << ",1 title "
     << gp_quote(scenario + " — " + p.figure.title) << " noenhanced font ',13'\n";
  for (std::size_t i = 0; i < p.panels.size(); ++i) {
    const Panel& panel = p.panels[i];
    os << "set lmargin at screen 0.1\nset rmargin at screen " << right << '\n';
    os << "set grid\nset ylabel " << gp_quote(panel.ylabel) << '\n';
    os << (i + 1 == p.panels.size() ? "set xlabel 't [s]'\n" : "unset xlabel\n");
    if (i == 0)
      os << "set key at screen " << right + 0.01 << ", screen "
         << 1.0 - kTitleHeight / height << " left top Left reverse box opaque\n";
    else
      os << "unset key\n";
    if (panel.lines.empty()) {
      os << "set label 1 'not logged' at graph 0.5, graph 0.5 center\nplot NaN notitle\n"
         << "unset label 1\n";
      continue;
    }
    os << "plot ";
    for (std::size_t k = 0; k < panel.lines.size(); ++k) os << (k ? ", \\\n     " : "") << panel.lines[k];
    os << '\n';
  }
  os << "unset multiplot\n";
  return os.str();
}

std::string scenario_name(const fs::path& dir) {
  const fs::path summary = dir / "summary.json";
  if (fs::exists(summary)) {
    try {
      nlohmann::json s;
      std::ifstream(summary) >> s;
      if (s.contains("scenario")) return s["scenario"].get<std::string>();
    } catch (const std::exception&) {
    }
  }
  return dir.filename().string();
}

}  // namespace

std::vector<std::string> output_folders(const std::string& root) {
  std::vector<std::string> found;
  if (!fs::is_directory(root)) return found;
  if (fs::exists(fs::path(root) / "summary.json")) found.push_back(fs::path(root).string());
  std::vector<std::string> below;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_directory() && fs::exists(entry.path() / "summary.json"))
      below.push_back(entry.path().string());
  std::sort(below.begin(), below.end());
  found.insert(found.end(), below.begin(), below.end());
  return found;
}

std::vector<Figure> planned_figures(const std::string& dir) {
  std::vector<Figure> figures;
  for (const auto& p : plan(read_runs(dir), 2)) figures.push_back(p.figure);
  return figures;
}

bool gnuplot_available(const std::string& program) {
  return std::system((shell_quote(program) + " --version >/dev/null 2>&1").c_str()) == 0;
}

std::vector<Figure> write_figures(const std::string& dir_name, const FigureOptions& options) {
  if (options.max_points < 2) throw FigureError("max_points must be >= 2");
  const fs::path dir = fs::absolute(dir_name);
  const std::vector<Run> runs = read_runs(dir);
  const std::vector<Plan> plans = plan(runs, options.max_points);
  if (plans.empty()) return {};
  const std::string scenario = scenario_name(dir);
  const std::string tag = ".tmp" + std::to_string(getpid());

  std::ostringstream script;
  script << "set encoding utf8\nset datafile separator comma\n";
  std::vector<std::pair<fs::path, fs::path>> renames;  // temporary -> final
  for (const auto& p : plans) {
    const int height = kTitleHeight + kPanelHeight * static_cast<int>(p.panels.size());
    const std::string body = multiplot(p, scenario);
    for (const auto& [file, terminal] :
         {std::pair{p.figure.png, "pngcairo enhanced font 'sans,11' size "},
          std::pair{p.figure.svg, "svg enhanced font 'sans,11' size "}}) {
      const fs::path tmp = dir / ("." + file + tag);
      script << "set terminal " << terminal << kWidth << ',' << height << "\nset output "
             << gp_quote(tmp.string()) << '\n'
             << body << "unset output\n";
      renames.emplace_back(tmp, dir / file);
    }
  }
  const fs::path script_file = fs::temp_directory_path() / ("robosmc_figures" + tag + ".gp");
  const fs::path log_file = fs::temp_directory_path() / ("robosmc_figures" + tag + ".log");
  std::ofstream(script_file) << script.str();
  const int status = std::system((shell_quote(options.gnuplot) + " " +
                                  shell_quote(script_file.string()) + " >" +
                                  shell_quote(log_file.string()) + " 2>&1")
                                     .c_str());
  std::stringstream log;
  log << std::ifstream(log_file).rdbuf();
  fs::remove(script_file);
  fs::remove(log_file);
  if (status != 0) {
    for (const auto& r : renames) fs::remove(r.first);
    throw FigureError("gnuplot (" + options.gnuplot + ") failed on " + dir.string() + ": " +
                      (log.str().empty() ? "exit status " + std::to_string(status) : log.str()));
  }
  std::vector<Figure> figures;
  for (const auto& [tmp, target] : renames) fs::rename(tmp, target);
  for (const auto& p : plans) figures.push_back(p.figure);
  return figures;
}

}  // namespace robosmc::app
