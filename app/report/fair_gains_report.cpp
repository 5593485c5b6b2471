#include "app/report/fair_gains_report.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/output/table.hpp"
#include "app/report/figure_plan.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_json_file(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not JSON (" + e.what() + ")");
  }
}

std::string cell_number(const nlohmann::json& v) {
  return v.is_number() ? format_general(v.get<double>(), 4) : std::string("-");
}

// "kp 100 → 1000" per gain, or "eta × 3.2" for a factor on the scenario's list
std::string gains_cell(const nlohmann::json& gains) {
  std::string cell;
  for (const nlohmann::json& g : gains) {
    cell += cell.empty() ? "" : "<br>";
    const std::string label = g.value("gain", std::string());
    if (g.contains("tuned_list"))
      cell += escape_html(label.substr(0, label.find(' '))) + " × " + cell_number(g["tuned"]);
    else
      cell += escape_html(label) + " " + cell_number(g["start"]) + " → " + cell_number(g["tuned"]);
  }
  return cell;
}

}  // namespace

std::string escape_html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string fair_gains_file(const std::string& folder) {
  const fs::path file = fs::absolute(folder).parent_path() / "fair_gains.json";
  return fs::path(folder).filename() == "ensemble" && fs::exists(file) ? file.string() : "";
}

void fair_gains_tables(const std::string& folder, std::ostream& os) {
  const std::string file = fair_gains_file(folder);
  if (file.empty()) return;
  const nlohmann::json s = read_json_file(file);
  os << "<h3>Fair gains: " << escape_html(s.value("study", std::string())) << "</h3>\n<p>Every "
     << "controller tuned by <code>robosmc tune</code> under one budget, "
     << s.value("budget", 0) << " closed-loop runs each, on one objective (<code>"
     << escape_html(fs::path(s.value("objective", std::string())).filename().string())
     << "</code>); both sets of gains judged on the same " << s.value("held_out_draws", 0)
     << " held-out draws. A held-out score far above the training one is over-fitting.</p>\n"
     << "<table><tr><th>controller</th><th>gains: scenario → tuned</th>"
     << "<th>training score</th><th>held-out score</th></tr>\n";
  for (const nlohmann::json& c : s["controllers"]) {
    const nlohmann::json& t = c["training"];
    const nlohmann::json& h = c["held_out_score"];
    os << "<tr><td>" << escape_html(c.value("controller", std::string())) << "</td><td>"
       << gains_cell(c["gains"]) << "</td><td>" << cell_number(t["paper_gains"]) << " → "
       << cell_number(t["tuned"]) << "</td><td>" << cell_number(h["paper_gains"]) << " → "
       << cell_number(h["tuned"]) << "</td></tr>\n";
  }
  os << "</table>\n<table><tr><th>claim</th><th>at the scenario's gains</th>"
     << "<th>at fair gains</th></tr>\n";
  for (const nlohmann::json& c : s["claims"])
    os << "<tr><td>" << escape_html(c.value("claim", std::string())) << "</td><td>"
       << escape_html(c["paper_gains"].value("text", std::string())) << "</td><td>"
       << escape_html(c["fair_gains"].value("text", std::string())) << "</td></tr>\n";
  os << "</table>\n";
}

std::string fair_gains_convergence_plot(const std::string& folder, std::string& data) {
  const std::string file = fair_gains_file(folder);
  if (file.empty()) return "";
  const nlohmann::json s = read_json_file(file);
  const fs::path tune_dir = fs::path(file).parent_path() / "tune";
  std::ostringstream blocks, plot;
  blocks.precision(17);
  std::size_t k = 0;
  for (const nlohmann::json& c : s["controllers"]) {
    const std::string name = c.value("controller", std::string());
    const nlohmann::json tune = read_json_file(tune_dir / name / "tune.json");
    blocks << "$convergence_" << k << " << EOD\n";
    std::size_t i = 0;
    for (const nlohmann::json& v : tune["convergence"])
      if (v.is_number() && v.get<double>() > 0.0) blocks << ++i << ' ' << v.get<double>() << '\n';
    blocks << "EOD\n";
    plot << (k ? ", " : "plot ") << "$convergence_" << k << " using 1:2 with steps lw 2 title "
         << figure_plan::gp_quote(name);
    ++k;
  }
  data += blocks.str();
  return "set title " + figure_plan::gp_quote(s.value("study", std::string()) +
                                              " — the best training score after each evaluation") +
         " noenhanced\nset logscale y\nset grid\nset xlabel 'evaluation'\n"
         "set ylabel 'training score (objective)'\nset key outside right noenhanced\n" +
         plot.str() + "\nunset logscale y\nunset xlabel\n";
}

}  // namespace robosmc::app
