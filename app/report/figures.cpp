#include "app/report/figures.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>

#include "app/report/decimate.hpp"
#include "app/report/figure_plan.hpp"
#include "app/report/svg_paths.hpp"

namespace robosmc::app {

using namespace figure_plan;

namespace {

// eight colours, then the same colours dashed: up to 32 lines stay distinguishable
std::string line_style(std::size_t k) {
  return "lc rgb '" + colour(k) + "' dt " + std::to_string(k / 8 % 4 + 1);
}

constexpr int kWidth = 1100;       // [px]
constexpr int kTitleLine = 22;     // [px] per title line
constexpr int kBottom = 60;        // [px] below the last panel: its tick labels and t [s]

int title_lines(const Plan& p) { return 1 + !p.subtitle.empty() + !p.note.empty(); }

int height_of(const Plan& p) {
  return 20 + kTitleLine * title_lines(p) + kBottom +
         p.panel_height * static_cast<int>(p.panels.size());
}

// The lines' points go into datablocks ($line<N>, appended to `data`), each reduced to the
// smallest and largest value per pixel column of its panel, then to what differs from a straight
// line by half a pixel or more (decimate.hpp)
class LineData {
 public:
  LineData(Tables& tables, long max_points) : tables_(tables), max_points_(max_points) {}

  // the plot clauses of the panel's lines, drawn `columns` by `rows` pixels (at least)
  std::string clauses(const Panel& panel, int columns, int rows) {
    const auto [t_begin, t_end] = time_range(panel);
    const int buckets = static_cast<int>(std::max(1L, std::min<long>(columns, max_points_ / 2)));
    std::vector<std::vector<Point>> lines;
    Range y = panel.y;
    const bool fixed = !y.empty();
    for (const Series& s : panel.series) {
      const auto& t = tables_.of(*s.run)[static_cast<std::size_t>(s.run->column.at("t"))];
      lines.push_back(min_max_decimate(t, series_values(s, tables_), t_begin, t_end, buckets));
      if (panel.log_y)  // on a log axis only the positive values are drawn, as log10
        std::erase_if(lines.back(), [](const Point& p) { return !(p.v > 0.0); });
      for (Point& p : lines.back()) {
        if (panel.log_y) p.v = std::log10(p.v);
        if (!fixed) y.add(p.v);
      }
    }
    if (fixed && panel.log_y) y = {std::log10(y.lo), std::log10(y.hi)};
    const double t_scale = t_end > t_begin ? columns / (t_end - t_begin) : 0.0;
    const double v_scale = y.hi > y.lo ? rows / (y.hi - y.lo) : 0.0;
    std::string plot;
    char buffer[64];
    for (std::size_t k = 0; k < lines.size(); ++k) {
      const std::string name = "$line" + std::to_string(blocks_++);
      data_ += name + " << EOD\n";
      for (const Point& p : simplify(lines[k], t_scale, v_scale, t_scale > 0.0 && v_scale > 0.0 ? 0.5 : 0.0)) {
        const double v = panel.log_y ? std::pow(10.0, p.v) : p.v;
        const int n = std::snprintf(buffer, sizeof buffer, "%.9g,%.9g\n", p.t, v);
        data_.append(buffer, static_cast<std::size_t>(n));
      }
      data_ += "EOD\n";
      const Series& s = panel.series[k];
      plot += (k ? ", \\\n     " : "") + name + " using 1:2 with lines " + line_style(s.style) +
              " lw 1.5 title " + gp_quote(s.title) + " noenhanced";
    }
    return plot;
  }
  // the datablocks written so far, then empty
  std::string take() { return std::exchange(data_, {}); }

 private:
  // the time range of a panel's lines (the zoom window when it has one)
  std::pair<double, double> time_range(const Panel& panel) {
    if (panel.x_end > panel.x_begin) return {panel.x_begin, panel.x_end};
    double lo = INFINITY, hi = -INFINITY;
    for (const Series& s : panel.series) {
      const auto& t = tables_.of(*s.run)[static_cast<std::size_t>(s.run->column.at("t"))];
      if (!t.empty()) lo = std::min(lo, t.front()), hi = std::max(hi, t.back());
    }
    return {lo, hi};
  }

  Tables& tables_;
  long max_points_;
  long blocks_ = 0;
  std::string data_;
};

std::string multiplot(const Plan& p, const std::string& scenario, LineData& lines) {
  const double height = height_of(p);
  std::size_t longest = 0;
  for (const auto& t : p.legend) longest = std::max(longest, t.size());
  // room on the right for the key: about 9 px per character, the sample line and the box
  const double right = 1.0 - (static_cast<double>(longest) * 9.5 + 125.0) / kWidth;
  const int plot_columns = static_cast<int>(std::ceil((right - 0.1) * kWidth));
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
    os << "plot " << lines.clauses(panel, plot_columns, p.panel_height) << '\n';
  }
  os << "unset multiplot\n";
  return os.str();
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
  LineData lines(tables, options.max_points);
  for (const auto& p : plans) {
    const std::string body = multiplot(p, scenario, lines);
    os << p.datablocks << lines.take();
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
    if (is_timeseries_file(entry.path())) data = std::max(data, entry.last_write_time());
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
  for (const auto& [tmp, target] : script.renames) {
    if (target.extension() == ".svg") {  // half the bytes, the same picture (svg_paths.hpp)
      std::stringstream svg;
      svg << std::ifstream(tmp, std::ios::binary).rdbuf();
      std::ofstream compact(tmp, std::ios::binary | std::ios::trunc);
      compact << compact_svg_paths(svg.str());
      if (!compact.flush()) {  // a figure appears whole or not at all
        for (const auto& r : script.renames) fs::remove(r.first);
        throw FigureError("cannot write " + tmp.string());
      }
    }
    fs::rename(tmp, target);
  }
  return script.figures;
}

}  // namespace robosmc::app
