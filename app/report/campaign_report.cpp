#include "app/report/campaign_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/campaign/records.hpp"
#include "app/report/fair_gains_report.hpp"
#include "app/report/figure_plan.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;
using figure_plan::gp_quote;

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                          "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};

bool finished(const std::string& status) {
  return status == "ok" || status == "bound_exceeded";
}

// `name`'s values of the runs `controller` finished, one per line, as a gnuplot datablock
std::string datablock(const std::string& name, const std::vector<double>& values,
                      const std::vector<std::string>& status, std::size_t& points) {
  std::ostringstream os;
  os.precision(17);
  os << '$' << name << " << EOD\n";
  points = 0;
  for (std::size_t r = 0; r < values.size(); ++r)
    if (finished(status[r]) && std::isfinite(values[r]) && values[r] > 0.0) {
      os << values[r] << '\n';
      ++points;
    }
  os << "EOD\n";
  return os.str();
}

struct Drawing {
  Figure figure;
  std::string body;  // the plot commands, drawn once per terminal
  int height = 500;
};

std::string xtics(const std::vector<std::string>& names) {
  std::ostringstream os;
  os << "set xtics (";
  for (std::size_t i = 0; i < names.size(); ++i)
    os << (i ? ", " : "") << gp_quote(names[i]) << ' ' << i + 1;
  os << ") rotate by -30 noenhanced\n";
  return os.str();
}

}  // namespace

bool is_campaign_folder(const std::string& dir) {
  return fs::exists(fs::path(dir) / "campaign.sqlite");
}

std::vector<Figure> write_campaign_figures(const std::string& dir_name,
                                           const FigureOptions& options) {
  const fs::path dir = fs::absolute(dir_name);
  const CampaignRecords records((dir / "campaign.sqlite").string(), CampaignRecords::Mode::read);
  const std::vector<std::string> controllers = records.controllers();
  if (controllers.empty()) return {};
  const std::string name = records.meta("name");
  std::ostringstream data;
  std::vector<Drawing> drawings;
  std::vector<std::vector<std::string>> status;
  for (const std::string& c : controllers) status.push_back(records.statuses(c));

  // box plots of rms and max |e| per controller
  {
    Drawing d{{"distribution over the runs per controller", "fig_campaign_boxes.png",
               "fig_campaign_boxes.svg", ""},
              "",
              560};
    std::ostringstream body;
    body << "set multiplot layout 1,2 title " << gp_quote(name + " — finished runs per controller")
         << " noenhanced\nset style data boxplot\nset style boxplot outliers pointtype 7\n"
         << "set style fill solid 0.3\nset logscale y\nset grid y\nunset key\n"
         << xtics(controllers)
         << "set xrange [0.4:" << static_cast<double>(controllers.size()) + 0.6 << "]\n";
    for (const char* metric : {"rms_norm", "max_abs"}) {
      std::ostringstream plot;
      bool any = false;
      for (std::size_t k = 0; k < controllers.size(); ++k) {
        std::size_t points = 0;
        const std::string block = std::string(metric) + "_" + std::to_string(k);
        data << datablock(block, records.metric(controllers[k], metric, 0), status[k], points);
        if (points == 0) continue;
        plot << (any ? ", " : "plot ") << '$' << block << " using (" << k + 1 << "):1 lc rgb '"
             << kColours[k % 10] << "'";
        any = true;
      }
      body << "set ylabel "
           << gp_quote(std::string(metric) == "rms_norm" ? "‖e‖_RMS [rad]" : "max |e| [rad]")
           << " noenhanced\n"
           << (any ? plot.str() : "plot NaN") << "\n";
    }
    body << "unset multiplot\nunset logscale y\nset style data lines\n";
    d.body = body.str();
    drawings.push_back(d);
  }

  // a fair-gains study's held-out campaign: each controller's search
  {
    std::string blocks;
    const std::string body = fair_gains_convergence_plot(dir.string(), blocks);
    if (!body.empty()) {
      data << blocks;
      drawings.push_back({{"the search's convergence per controller (fair gains)",
                           "fig_tune_convergence.png", "fig_tune_convergence.svg", ""},
                          body,
                          480});
    }
  }

  // per dimension: failure shares per value (labels) or rms against the drawn number
  const std::vector<std::string> keys = records.dimension_keys();
  for (std::size_t j = 0; j < keys.size(); ++j) {
    const DimensionColumn values = records.dimension_column(static_cast<int>(j));
    const std::vector<std::string>& labels = values.labels;
    const bool labelled = values.labelled();
    const bool numbers = std::all_of(values.value.begin(), values.value.end(),
                                     [](double v) { return std::isfinite(v); });
    const std::string tag = std::to_string(j);
    if (labelled && labels.size() > 1) {
      // a table: one row per value, one column per controller's failed share [%]
      std::ostringstream block;
      block << "$failures_" << tag << " << EOD\n";
      for (std::uint32_t l = 0; l < labels.size(); ++l) {
        block << '"' << labels[l] << '"';
        for (std::size_t k = 0; k < controllers.size(); ++k) {
          std::size_t runs = 0, failed = 0;
          for (std::size_t r = 0; r < values.label.size(); ++r)
            if (values.label[r] == l && status[k][r] != "invalid") {
              ++runs;
              failed += status[k][r] != "ok";
            }
          block << ' '
                << (runs ? 100.0 * static_cast<double>(failed) / static_cast<double>(runs) : 0.0);
        }
        block << '\n';
      }
      block << "EOD\n";
      data << block.str();
      std::ostringstream body;
      body << "set title " << gp_quote(name + " — failed runs per value of " + keys[j])
           << " noenhanced\nset style data histograms\nset style histogram clustered gap 1\n"
           << "set style fill solid 0.8 border -1\nset boxwidth 0.9\nset yrange [0:105]\n"
           << "set ylabel 'failed runs [%]'\nset grid y\nset key outside right noenhanced\n"
           << "set xtics rotate by -30 noenhanced\nplot ";
      for (std::size_t k = 0; k < controllers.size(); ++k)
        body << (k ? ", " : "") << "$failures_" << tag << " using " << k + 2
             << (k == 0 ? ":xtic(1)" : "") << " title " << gp_quote(controllers[k]) << " lc rgb '"
             << kColours[k % 10] << "'" << (k >= 10 ? " fs pattern 2" : "");
      body << "\nunset yrange\nset style data lines\nset autoscale\n";
      drawings.push_back(
          {{"failed runs per value of " + keys[j], "fig_campaign_failures_" + tag + ".png",
            "fig_campaign_failures_" + tag + ".svg", ""},
           body.str(),
           520});
    } else if (!labelled && numbers) {
      std::ostringstream body;
      body << "set title " << gp_quote(name + " — ‖e‖_RMS against " + keys[j]) << " noenhanced\n"
           << "set logscale y\nset grid\nset xlabel " << gp_quote(keys[j] + " (the number drawn)")
           << " noenhanced\nset ylabel '‖e‖_RMS [rad]'\nset key outside right noenhanced\nplot ";
      bool any = false;
      for (std::size_t k = 0; k < controllers.size(); ++k) {
        const std::vector<double> rms = records.metric(controllers[k], "rms_norm", 0);
        std::ostringstream block;
        block.precision(17);
        block << "$vs_" << tag << "_" << k << " << EOD\n";
        std::size_t points = 0;
        for (std::size_t r = 0; r < rms.size(); ++r)
          if (finished(status[k][r]) && std::isfinite(rms[r]) && rms[r] > 0.0) {
            block << values.value[r] << ' ' << rms[r] << '\n';
            ++points;
          }
        block << "EOD\n";
        data << block.str();
        if (!points) continue;
        body << (any ? ", " : "") << "$vs_" << tag << "_" << k
             << " using 1:2 with points pt 7 ps 0.6 lc rgb '" << kColours[k % 10] << "' title "
             << gp_quote(controllers[k]);
        any = true;
      }
      if (!any) body << "NaN notitle";
      body << "\nunset logscale y\nunset xlabel\n";
      drawings.push_back({{"‖e‖_RMS against " + keys[j], "fig_campaign_vs_" + tag + ".png",
                           "fig_campaign_vs_" + tag + ".svg", ""},
                          body.str(),
                          520});
    }
  }

  // one script: the data, then each drawing once per terminal into temporary files
  const std::string pid = std::to_string(getpid());
  std::ostringstream script;
  script << "set encoding utf8\n" << data.str();
  std::vector<std::pair<fs::path, fs::path>> renames;
  std::vector<Figure> figures;
  for (const Drawing& d : drawings) {
    for (const auto& [file, terminal] :
         {std::pair{d.figure.png, "pngcairo enhanced font 'sans,11' size 1100,"},
          std::pair{d.figure.svg, "svg enhanced font 'sans,11' size 1100,"}}) {
      const fs::path tmp = dir / ("." + file + ".tmp" + pid);
      script << "reset\nset terminal " << terminal << d.height << "\nset output "
             << gp_quote(tmp.string()) << '\n'
             << d.body << "unset output\n";
      renames.emplace_back(tmp, dir / file);
    }
    figures.push_back(d.figure);
  }
  const fs::path script_file =
      fs::temp_directory_path() / ("robosmc_campaign_figures" + pid + ".gp");
  const fs::path log_file = fs::temp_directory_path() / ("robosmc_campaign_figures" + pid + ".log");
  std::ofstream(script_file) << script.str();
  const int rc = std::system((figure_plan::shell_quote(options.gnuplot) + " " +
                              figure_plan::shell_quote(script_file.string()) + " >" +
                              figure_plan::shell_quote(log_file.string()) + " 2>&1")
                                 .c_str());
  std::stringstream log;
  log << std::ifstream(log_file).rdbuf();
  fs::remove(script_file);
  fs::remove(log_file);
  if (rc != 0) {
    for (const auto& r : renames) fs::remove(r.first);
    throw FigureError("gnuplot (" + options.gnuplot + ") failed on " + dir.string() + ": " +
                      log.str());
  }
  for (const auto& [tmp, target] : renames) fs::rename(tmp, target);
  return figures;
}

}  // namespace robosmc::app
