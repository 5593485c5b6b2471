#include "app/report/figures.hpp"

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

#include "app/report/figure_plan.hpp"

namespace robosmc::app {

using namespace figure_plan;

namespace {

std::string line_style(std::size_t k) {
  // eight colours, then the same colours dashed: up to 32 lines stay distinguishable
  static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                  "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  return "lc rgb '" + std::string(colours[k % 8]) + "' dt " + std::to_string(k / 8 % 4 + 1);
}

// `share`: the part of the run the panel shows (a zoom window draws its points at full density)
std::string clause(const Series& s, long max_points, double share) {
  const Run& r = *s.run;
  const long shown = static_cast<long>(std::ceil(static_cast<double>(r.rows) * share));
  const long every = std::max(1L, (shown + max_points - 1) / max_points);
  std::ostringstream os;
  os << gp_quote(r.csv.string()) << " skip 1 every " << every << " using " << r.column.at("t")
     << ':';
  if (s.columns.size() == 1) {
    os << r.column.at(s.columns[0]);
  } else {
    os << "(sqrt(";
    for (std::size_t k = 0; k < s.columns.size(); ++k)
      os << (k ? "+" : "") << "column(" << r.column.at(s.columns[k]) << ")**2";
    os << "))";
  }
  os << " with lines " << line_style(s.style) << " lw 1.5 title " << gp_quote(s.title)
     << " noenhanced";
  return os.str();
}

constexpr int kWidth = 1100;       // [px]
constexpr int kTitleLine = 22;     // [px] per title line
constexpr int kBottom = 60;        // [px] below the last panel: its tick labels and t [s]

int title_lines(const Plan& p) { return 1 + !p.subtitle.empty() + !p.note.empty(); }

int height_of(const Plan& p) {
  return 20 + kTitleLine * title_lines(p) + kBottom +
         p.panel_height * static_cast<int>(p.panels.size());
}

std::string multiplot(const Plan& p, const std::string& scenario, double duration,
                      long max_points) {
  const double height = height_of(p);
  std::size_t longest = 0;
  for (const auto& t : p.legend) longest = std::max(longest, t.size());
  // room on the right for the key: about 9 px per character, the sample line and the box
  const double right = 1.0 - (static_cast<double>(longest) * 9.5 + 125.0) / kWidth;
  const double top = 1.0 - (20.0 + kTitleLine * title_lines(p)) / height;
  std::string title = gp_dquote(scenario + " — " + p.heading);
  for (const std::string* line : {&p.subtitle, &p.note})
    if (!line->empty()) title += " . \"\\n\" . " + gp_dquote(*line);
  std::ostringstream os;
  os << "set multiplot layout " << p.panels.size() << ",1 margins screen 0.1, screen " << right
     << ", screen " << kBottom / height << ", screen " << top << " spacing screen 0, screen "
     << 45.0 / height << " title " << title << " noenhanced font ',13'\n";
  for (std::size_t i = 0; i < p.panels.size(); ++i) {
    const Panel& panel = p.panels[i];
    // every panel starts from the same settings
    os << "unset logscale y\nset autoscale x\nset autoscale y\nset style data lines\n"
       << "set datafile separator comma\n"
       << "set xtics autofreq norotate enhanced\nset grid\nset ylabel " << gp_quote(panel.ylabel) << '\n';
    os << (panel.xlabel.empty() || (i + 1 != p.panels.size() && panel.bars.empty())
               ? std::string("unset xlabel\n")
               : "set xlabel " + gp_quote(panel.xlabel) + "\n");
    if (panel.log_y) os << "set logscale y\nset format y '10^{%T}'\n";
    else os << "set format y '% g'\n";
    if (panel.x_end > panel.x_begin)
      os << "set xrange [" << gp_number(panel.x_begin) << ':' << gp_number(panel.x_end) << "]\n";
    if (!panel.y.empty())
      os << "set yrange [" << gp_number(panel.y.lo) << ':' << gp_number(panel.y.hi) << "]\n";
    if (!panel.bars.empty()) {
      os << "set key at screen " << right + 0.01 << ", graph 1 left top Left reverse box opaque\n"
         << panel.bars;
      continue;
    }
    if (i == 0)
      os << "set key at screen " << right + 0.01 << ", screen " << top
         << " left top Left reverse box opaque\n";
    else
      os << "unset key\n";
    if (panel.series.empty()) {
      os << "set label 1 'not logged' at graph 0.5, graph 0.5 center\nplot NaN notitle\n"
         << "unset label 1\n";
      continue;
    }
    os << "plot ";
    for (std::size_t k = 0; k < panel.series.size(); ++k)
      os << (k ? ", \\\n     " : "")
         << clause(panel.series[k], max_points,
                   panel.x_end > panel.x_begin && duration > 0.0
                       ? std::min(1.0, (panel.x_end - panel.x_begin) / duration)
                       : 1.0);
    os << '\n';
  }
  os << "unset multiplot\n";
  return os.str();
}

}  // namespace

std::vector<std::string> output_folders(const std::string& root) {
  std::vector<std::string> found;
  if (!fs::is_directory(root)) return found;
  auto is_output = [](const fs::path& dir) {
    return fs::exists(dir / "summary.json") && !fs::exists(dir / "campaign.sqlite");
  };
  if (is_output(root)) found.push_back(fs::path(root).string());
  std::vector<std::string> below;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_directory() && is_output(entry.path())) below.push_back(entry.path().string());
  std::sort(below.begin(), below.end());
  found.insert(found.end(), below.begin(), below.end());
  return found;
}

std::vector<Figure> planned_figures(const std::string& dir) {
  const nlohmann::json summary = read_summary(dir);
  const std::vector<Run> runs = read_runs(dir, summary);
  std::vector<Figure> figures;
  for (const auto& p : plan(runs, read_groups(summary, runs), nullptr))
    figures.push_back(p.figure);
  return figures;
}

bool gnuplot_available(const std::string& program) {
  return std::system((shell_quote(program) + " --version >/dev/null 2>&1").c_str()) == 0;
}

namespace {

struct Script {
  std::string text;
  std::vector<std::pair<fs::path, fs::path>> renames;  // temporary -> final
  std::vector<Figure> figures;
};

// the gnuplot script drawing every figure of `dir` into "." + file + tag
Script build_script(const fs::path& dir, const FigureOptions& options, const std::string& tag) {
  if (options.max_points < 2) throw FigureError("max_points must be >= 2");
  const nlohmann::json summary = read_summary(dir);
  const std::vector<Run> runs = read_runs(dir, summary);
  Tables tables;
  const std::vector<Plan> plans = plan(runs, read_groups(summary, runs), &tables);
  const std::string scenario = summary.value("scenario", dir.filename().string());
  Script script;
  std::ostringstream os;
  os << "set encoding utf8\nset datafile separator comma\n";
  for (const auto& p : plans) {
    const std::string body =
        multiplot(p, scenario, summary.value("duration", 0.0), options.max_points);
    os << p.datablocks;
    for (const auto& [file, terminal] :
         {std::pair{p.figure.png, "pngcairo enhanced font 'sans,11' size "},
          std::pair{p.figure.svg, "svg enhanced font 'sans,11' size "}}) {
      const fs::path tmp = dir / ("." + file + tag);
      os << "set terminal " << terminal << kWidth << ',' << height_of(p) << "\nset output "
         << gp_quote(tmp.string()) << '\n'
         << body << "unset output\n";
      script.renames.emplace_back(tmp, dir / file);
    }
    script.figures.push_back(p.figure);
  }
  script.text = os.str();
  return script;
}

}  // namespace

std::string figure_script(const std::string& dir, const FigureOptions& options) {
  return build_script(fs::absolute(dir), options, ".tmp").text;
}

namespace {

// every planned PNG and SVG exists and is newer than summary.json and every CSV
bool figures_current(const fs::path& dir, const std::vector<Figure>& figures) {
  fs::file_time_type data = fs::last_write_time(dir / "summary.json");
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".csv") data = std::max(data, entry.last_write_time());
  for (const auto& f : figures)
    for (const auto& file : {dir / f.png, dir / f.svg})
      if (!fs::exists(file) || fs::last_write_time(file) < data) return false;
  return true;
}

}  // namespace

std::vector<Figure> write_figures(const std::string& dir_name, const FigureOptions& options) {
  const fs::path dir = fs::absolute(dir_name);
  if (options.keep_current && fs::exists(dir / "summary.json")) {
    std::vector<Figure> planned = planned_figures(dir.string());
    if (figures_current(dir, planned)) return planned;
  }
  const std::string tag = ".tmp" + std::to_string(getpid());
  const Script script = build_script(dir, options, tag);
  if (script.figures.empty()) return {};
  const fs::path script_file = fs::temp_directory_path() / ("robosmc_figures" + tag + ".gp");
  const fs::path log_file = fs::temp_directory_path() / ("robosmc_figures" + tag + ".log");
  std::ofstream(script_file) << script.text;
  const int status = std::system((shell_quote(options.gnuplot) + " " +
                                  shell_quote(script_file.string()) + " >" +
                                  shell_quote(log_file.string()) + " 2>&1")
                                     .c_str());
  std::stringstream log;
  log << std::ifstream(log_file).rdbuf();
  fs::remove(script_file);
  fs::remove(log_file);
  if (status != 0) {
    for (const auto& r : script.renames) fs::remove(r.first);
    throw FigureError("gnuplot (" + options.gnuplot + ") failed on " + dir.string() + ": " +
                      (log.str().empty() ? "exit status " + std::to_string(status) : log.str()));
  }
  for (const auto& [tmp, target] : script.renames) fs::rename(tmp, target);
  return script.figures;
}

}  // namespace robosmc::app
