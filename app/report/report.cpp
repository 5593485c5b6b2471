#include "app/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "app/scenario/exit_status.hpp"
#include "app/report/campaign_report.hpp"
#include "app/report/figures.hpp"
#include "robosmc/stats/ensemble.hpp"
#include "app/output/output_folder.hpp"
#include "app/report/fair_gains_report.hpp"
#include "app/scenario/limits.hpp"
#include "app/scenario/yaml_node.hpp"
#include "robosmc/version.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

// an SVG file as a data: URI in a double-quoted attribute: percent-encoded only where the URI,
// the attribute or HTML's character references would read it otherwise (about 3 % longer,
// where base64 is 33 %); the URL parser drops raw tabs and newlines, so those are encoded too
std::string svg_data_uri(const std::string& svg) {
  std::string out = "data:image/svg+xml;charset=utf-8,";
  out.reserve(out.size() + svg.size() + svg.size() / 16);
  static const char* hex = "0123456789ABCDEF";
  for (const char c : svg) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '%' || c == '#' || c == '"' || c == '&' || c == '\n' || c == '\r' || c == '\t') {
      out += '%';
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string number(const nlohmann::json& v, bool fixed = false) {
  if (!v.is_number()) return "–";
  std::ostringstream os;
  if (fixed) {
    os << std::fixed << std::setprecision(1) << v.get<double>();
  } else {
    os << std::scientific << std::setprecision(3) << v.get<double>();
  }
  return os.str();
}

nlohmann::json max_of(const nlohmann::json& a) {
  nlohmann::json m;
  for (const auto& v : a)
    if (v.is_number() && (!m.is_number() || v.get<double>() > m.get<double>())) m = v;
  return m;
}

std::string text(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

void summary_table(const nlohmann::json& s, std::ostream& os) {
  os << "<table class=\"summary\"><thead><tr><th>controller</th><th>status</th>"
        "<th>‖e‖<sub>RMS</sub> [rad]</th><th>max MAE [rad]</th><th>max |e| [rad]</th>"
        "<th>max final |e| [rad]</th><th>max chattering [N·m/s]</th><th>energy</th>"
        "<th>saturated [%]</th></tr></thead><tbody>\n";
  for (const auto& run : s.value("runs", nlohmann::json::array())) {
    const auto& m = run.value("metrics", nlohmann::json::object());
    long saturated = 0;
    for (const auto& v : run.value("saturated_samples", nlohmann::json::array()))
      if (v.is_number()) saturated = std::max(saturated, v.get<long>());
    const double samples = std::max(1.0, run.value("samples", 1.0));
    os << "<tr><td>" << escape_html(run.value("controller", "")) << "</td><td>"
       << escape_html(run.value("status", "")) << "</td><td>" << number(m.value("rms_norm", nlohmann::json()))
       << "</td><td>" << number(max_of(m.value("mae", nlohmann::json::array()))) << "</td><td>"
       << number(max_of(m.value("max_abs", nlohmann::json::array()))) << "</td><td>"
       << number(max_of(m.value("final_abs", nlohmann::json::array()))) << "</td><td>"
       << number(max_of(m.value("chattering", nlohmann::json::array()))) << "</td><td>"
       << number(m.value("control_energy", nlohmann::json())) << "</td><td>"
       << number(100.0 * static_cast<double>(saturated) / samples, true) << "</td></tr>\n";
    if (run.contains("over_seeds") || run.contains("paper")) {
      os << "<tr class=\"message\"><td colspan=\"9\">";
      if (run.contains("over_seeds")) {
        const auto& o = run["over_seeds"];
        os << "‖e‖<sub>RMS</sub> over " << o.value("seeds", 0) << " seeds: "
           << number(o.value("rms_norm_mean", nlohmann::json())) << " ± "
           << number(o.value("rms_norm_sd", nlohmann::json())) << " rad (the row above and the "
           << "figures are the first seed). ";
      }
      if (run.contains("paper")) {
        const auto& paper = run["paper"];
        os << "Paper (" << escape_html(paper.value("source", std::string())) << "): ";
        if (paper.contains("rms_norm"))
          os << "‖e‖<sub>RMS</sub> " << number(paper["rms_norm"]) << " rad. ";
        if (paper.contains("mae")) os << "per-joint MAE marked × in the metrics figure.";
      }
      os << "</td></tr>\n";
    }
    if (run.contains("message"))
      os << "<tr class=\"message\"><td colspan=\"9\">" << escape_html(text(run["message"]))
         << "</td></tr>\n";
  }
  os << "</tbody></table>\n";
}

// `robosmc reproduce`'s verdicts over its ensemble (summary.json "ensemble",
// app/papers/ensemble.hpp)
void ensemble_verdicts(const nlohmann::json& e, const std::string& title, std::ostream& os) {
  os << "<h3>" << escape_html(title) << "</h3>\n<p>" << escape_html(text(e.value("draws", nlohmann::json())))
     << " draws of <code>" << escape_html(e.value("campaign", std::string())) << "</code> ("
     << escape_html(e.value("varied", std::string())) << "; records in <code>"
     << escape_html(e.value("folder", std::string()))
     << "</code>): the share of draws in which each claim holds, with its Wilson "
     << escape_html(text(e.value("confidence_level", nlohmann::json()))) << " interval.</p>\n<ul>\n";
  for (const auto& c : e.value("claims", nlohmann::json::array()))
    os << "<li>" << escape_html(c.value("claim", std::string())) << ": "
       << escape_html(c.value("text", std::string())) << "</li>\n";
  os << "</ul>\n";
}

// the reproduction's ensemble, then the further ones it runs (variants, studies)
void all_ensemble_verdicts(const nlohmann::json& s, std::ostream& os) {
  if (s.contains("ensemble") && s["ensemble"].is_object())
    ensemble_verdicts(s["ensemble"], "Claims over the ensemble", os);
  for (const auto& e : s.value("further_ensembles", nlohmann::json::array()))
    if (e.is_object()) ensemble_verdicts(e, "Claims beyond the paper, over an ensemble", os);
}

// DIR/compare.json read back, checked like a scenario: the keys compare_matrix reads, of their
// types (ScenarioError naming the file and the key)
nlohmann::json read_compare_file(const fs::path& file) {
  const std::string path = file.string();
  nlohmann::json c;
  try {
    c = nlohmann::json::parse(read_input_file(path, "compare file"));
  } catch (const nlohmann::json::parse_error& e) {
    throw ScenarioError(path + ": not valid JSON at byte " + std::to_string(e.byte));
  }
  auto fail = [&path](const std::string& key, const std::string& what) {
    throw ScenarioError(path + ": " + key + ": " + what);
  };
  if (!c.is_object()) fail("(top level)", "expected an object");
  if (c.contains("what") && !c["what"].is_string()) fail("what", "expected a string");
  if (c.contains("matrix") && !c["matrix"].is_array()) fail("matrix", "expected a list");
  for (std::size_t i = 0; c.contains("matrix") && i < c["matrix"].size(); ++i) {
    const nlohmann::json& r = c["matrix"][i];
    const std::string at = "matrix[" + std::to_string(i) + "]";
    if (!r.is_object()) fail(at, "expected an object");
    for (const char* key : {"plant", "controller", "status"})
      if (r.contains(key) && !r[key].is_string()) fail(at + "." + key, "expected a string");
    for (const char* key :
         {"rms_norm", "mae_max", "chattering_max", "max_abs_tau", "saturated_share"})
      if (r.contains(key) && !r[key].is_number() && !r[key].is_null())
        fail(at + "." + key, "expected a number or null");
  }
  return c;
}

// `robosmc compare`'s plant × controller matrix (DIR/compare.json), one row per run
void compare_matrix(const nlohmann::json& c, const std::string& folder, std::ostream& os) {
  os << "<section>\n<h2>Controller × plant matrix</h2>\n<p>Folder <code>" << escape_html(folder)
     << "</code>. " << escape_html(c.value("what", ""))
     << ". ‖e‖<sub>RMS</sub> and MAE (largest over joints) in rad, chattering (largest over joints) "
        "in N·m/s, max |τ| in N·m, the share of samples at the torque limit (largest over "
        "joints).</p>\n<table class=\"summary\"><thead><tr><th>plant</th><th>controller</th>"
        "<th>status</th><th>‖e‖<sub>RMS</sub></th><th>MAE</th><th>chattering</th><th>max |τ|</th>"
        "<th>saturated [%]</th></tr></thead><tbody>\n";
  for (const auto& r : c.value("matrix", nlohmann::json::array())) {
    const nlohmann::json share = r.value("saturated_share", nlohmann::json());
    os << "<tr><td>" << escape_html(r.value("plant", "")) << "</td><td>"
       << escape_html(r.value("controller", "")) << "</td><td>" << escape_html(r.value("status", ""))
       << "</td><td>" << number(r.value("rms_norm", nlohmann::json())) << "</td><td>"
       << number(r.value("mae_max", nlohmann::json())) << "</td><td>"
       << number(r.value("chattering_max", nlohmann::json())) << "</td><td>"
       << number(r.value("max_abs_tau", nlohmann::json())) << "</td><td>"
       << (share.is_number() ? number(100.0 * share.get<double>(), true) : "–") << "</td></tr>\n";
  }
  os << "</tbody></table>\n<p>Each plant's section below holds its scenario file, which states "
        "the gain rule and what every controller knows of the plant.</p>\n</section>\n";
}

void manifest_table(const nlohmann::json& s, std::ostream& os) {
  os << "<table class=\"manifest\"><tbody>\n";
  for (const char* key : {"plant", "dof", "sample_time", "duration", "substeps", "integrator"})
    if (s.contains(key))
      os << "<tr><th>" << key << (std::string(key) == "sample_time" || std::string(key) == "duration"
                                      ? " [s]" : "")
         << "</th><td>" << escape_html(text(s[key])) << "</td></tr>\n";
  const nlohmann::json manifest = s.value("manifest", nlohmann::json::object());
  for (const auto& [key, value] : manifest.items()) {
    std::string shown = text(value);
    if (key == "overrides" && value.is_array()) {
      shown.clear();
      for (const auto& o : value) shown += (shown.empty() ? "" : ", ") + text(o);
      if (shown.empty()) shown = "none";
    }
    os << "<tr><th>" << escape_html(key) << "</th><td><code>" << escape_html(shown) << "</code></td></tr>\n";
  }
  os << "</tbody></table>\n";
}

std::string estimate(const nlohmann::json& m) {
  if (m.is_null() || m["mean"].is_null()) return "-";
  if (m["mean_ci"][0].is_null()) return number(m["mean"]) + " (" + text(m["finite"]) + " runs)";
  return stats::format_estimate(m["mean"].get<double>(),
                                {m["mean_ci"][0].get<double>(), m["mean_ci"][1].get<double>()});
}

stats::Proportion share(std::size_t successes, std::size_t trials, const nlohmann::json& p) {
  stats::Proportion out;
  out.successes = successes;
  out.trials = trials;
  if (!p["share"].is_null()) out.share = p["share"].get<double>();
  if (!p["ci"][0].is_null()) out.ci = {p["ci"][0].get<double>(), p["ci"][1].get<double>()};
  return out;
}

// A campaign folder's statistics (summary.json of robosmc campaign, docs/campaigns.md).
void campaign_tables(const nlohmann::json& s, std::ostream& os) {
  const nlohmann::json& c = s["campaign"];
  os << "<p>" << text(c["records"]) << " of " << text(c["runs_planned"])
     << " runs recorded; campaign file <code>" << escape_html(text(c["file"])) << "</code> (sha256 <code>"
     << escape_html(text(c["sha256"]).substr(0, 16)) << "…</code>), records digest <code>"
     << escape_html(text(c["records_sha256"]).substr(0, 16)) << "…</code>. Means over the runs that "
     << "finished, with their " << text(s["statistics"]["confidence_level"])
     << " bootstrap CI; failure shares with their Wilson CI.</p>\n";
  os << "<table><tr><th>controller</th><th>failed</th><th>diverged</th><th>non-finite</th>"
        "<th>bound exceeded</th><th>‖e‖<sub>RMS</sub> [rad]</th><th>max |e| [rad]</th>"
        "<th>energy [N²m²s]</th><th>saturation</th><th>faults injected</th></tr>\n";
  for (const auto& [name, b] : s["controllers"].items()) {
    const nlohmann::json& f = b["failures"];
    const nlohmann::json& m = b["metrics"];
    auto metric = [&m](const char* k) { return m.contains(k) ? estimate(m[k]) : std::string("-"); };
    os << "<tr><td>" << escape_html(name) << "</td><td>"
       << escape_html(stats::format_share(share(f["failed"], f["runs"], f))) << "</td><td>"
       << text(f["diverged"]) << "</td><td>" << text(f["nonfinite"]) << "</td><td>"
       << text(f["bound_exceeded"]) << "</td><td>" << escape_html(metric("rms_norm")) << "</td><td>"
       << escape_html(metric("max_abs")) << "</td><td>" << escape_html(metric("control_energy"))
       << "</td><td>" << escape_html(metric("saturation")) << "</td><td>"
       << text(b["totals"]["faults_injected"]) << "</td></tr>\n";
  }
  os << "</table>\n";
  if (!s["comparisons"].empty()) {
    os << "<h3>Paired comparisons (‖e‖<sub>RMS</sub>, same draw; a failed run loses)</h3>\n"
          "<table><tr><th>A</th><th>B</th><th>A lower in</th><th>pairs</th>"
          "<th>mean A − B [rad]</th></tr>\n";
    for (const nlohmann::json& p : s["comparisons"]) {
      if (p["metric"] != "rms_norm") continue;
      const nlohmann::json& w = p["a_wins"];
      const nlohmann::json& d = p["mean_difference_ci"];
      os << "<tr><td>" << escape_html(text(p["a"])) << "</td><td>" << escape_html(text(p["b"])) << "</td><td>"
         << escape_html(stats::format_share(share(w["successes"], w["trials"], w))) << "</td><td>"
         << text(p["pairs"]) << "</td><td>"
         << (d[0].is_null() ? std::string("-") : "[" + number(d[0]) + ", " + number(d[1]) + "]")
         << "</td></tr>\n";
    }
    os << "</table>\n";
  }
  for (const nlohmann::json& d : s["by_dimension"]) {
    os << "<h3>Failed runs per value of <code>" << escape_html(text(d["key"])) << "</code></h3>\n<table><tr><th>value</th>";
    for (const auto& [name, b] : d["values"][0]["controllers"].items()) os << "<th>" << escape_html(name) << "</th>";
    os << "</tr>\n";
    for (const nlohmann::json& v : d["values"]) {
      os << "<tr><td>" << escape_html(text(v["label"])) << "</td>";
      for (const auto& [name, b] : v["controllers"].items())
        os << "<td>" << text(b["failures"]["failed"]) << "/" << text(b["failures"]["runs"]) << "<br><small>"
           << escape_html(estimate(b["metrics"].value("rms_norm", nlohmann::json()))) << "</small></td>";
      os << "</tr>\n";
    }
    os << "</table>\n";
  }
}

const char* kStyle =
    R"(body{font-family:sans-serif;max-width:1200px;margin:1em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1em}
th,td{border:1px solid #ccc;padding:0.2em 0.6em;text-align:right}
th{background:#f2f2f2}
td:first-child,.manifest td,.manifest th{text-align:left}
.message td{text-align:left;color:#a00;font-size:90%}
pre{background:#f7f7f7;padding:0.5em;overflow-x:auto;font-size:85%}
figure{margin:1em 0}
figure img{max-width:100%;height:auto;border:1px solid #eee}
figcaption{font-size:90%;color:#555}
section{border-top:2px solid #888;margin-top:2em}
.footer{font-size:85%;color:#777}
)";

std::string page(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" +
         escape_html(title) + "</title>\n<style>" + kStyle + "</style></head><body>\n" + body +
         "<p class=\"footer\">Written by robosmc " + escape_html(kVersion) + ".</p>\n</body></html>\n";
}

std::string megabytes(std::uintmax_t bytes) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << static_cast<double>(bytes) / 1e6 << " MB";
  return os.str();
}

// the figures in a page: the SVG in the page (its lines are decimated per pixel column:
// figures.hpp), the PNG and the SVG as files beside it
void figure_list(const fs::path& folder, const std::vector<const Figure*>& figures,
                 std::ostream& os) {
  for (const Figure* f : figures)
    os << "<figure><img class=\"figure\" alt=\"" << escape_html(f->title) << "\" src=\""
       << svg_data_uri(read_bytes(folder / f->svg)) << "\"><figcaption>" << escape_html(f->title)
       << " (<a href=\"" << escape_html(f->png) << "\"><code>" << escape_html(f->png)
       << "</code></a>, <a href=\"" << escape_html(f->svg) << "\"><code>" << escape_html(f->svg)
       << "</code></a>)</figcaption></figure>\n";
}

// An output folder's pages: report.html with its summary, verdicts, manifest, scenario and the
// figures of its first figure group, and report_<group>.html per further group (so that a
// reproduction with seventeen runs in four groups is four pages of a few MB, not one of 11).
struct FolderPages {
  std::string heading;
  nlohmann::json summary;
  std::vector<fs::path> pages;       // report.html first
  std::vector<std::string> titles;   // of the group pages
  std::vector<std::size_t> figures;  // per page
};

std::string page_name(const std::string& group, bool first) {
  return first ? "report.html" : "report_" + group + ".html";
}

// draws the folder's figures and writes its pages; `more` is appended to its first page (the
// index of the folders below a folder that is one itself)
FolderPages write_folder_pages(const fs::path& folder, const std::string& more) {
  FolderPages out;
  out.summary = read_summary_file((folder / "summary.json").string());
  const nlohmann::json& s = out.summary;
  FigureOptions figure_options;
  figure_options.keep_current = true;  // a folder drawn by an earlier report is not redrawn
  const bool campaign = is_campaign_folder(folder.string());
  const std::vector<Figure> figures = campaign
                                          ? write_campaign_figures(folder.string(), figure_options)
                                          : write_figures(folder.string(), figure_options);
  const std::string name = folder.filename().string();
  out.heading =
      campaign ? "campaign " + s["campaign"].value("name", name) : s.value("scenario", name);

  // the groups in drawing order, with their titles (the subtitle of their figures)
  std::vector<std::string> groups;
  std::map<std::string, std::vector<const Figure*>> of_group;
  for (const Figure& f : figures) {
    if (!of_group.count(f.group)) groups.push_back(f.group);
    of_group[f.group].push_back(&f);
  }
  if (groups.empty()) groups.push_back("");
  std::map<std::string, std::string> group_title;
  for (const auto& g : s.value("figures", nlohmann::json::array()))
    if (g.is_object())
      group_title[g.value("name", std::string())] = g.value("title", std::string());
  auto title_of = [&](const std::string& g) {
    const std::string t = group_title.count(g) ? group_title[g] : std::string();
    return t.empty() ? g : g + ": " + t;
  };

  std::ostringstream os;
  os << "<h1>" << escape_html(out.heading) << "</h1>\n<p>Folder <code>"
     << escape_html(fs::absolute(folder).string()) << "</code></p>\n";
  if (!s.value("description", std::string()).empty())
    os << "<p>" << escape_html(s["description"].get<std::string>()) << "</p>\n";
  if (campaign) {
    os << "<h2>Campaign " << escape_html(text(s["campaign"]["name"])) << "</h2>\n";
    campaign_tables(s, os);
    fair_gains_tables(folder.string(), os);
  } else {
    os << "<h2>Summary</h2>\n";
    summary_table(s, os);
    all_ensemble_verdicts(s, os);
    os << "<h2>Scenario and software</h2>\n";
    manifest_table(s, os);
  }
  const fs::path scenario_copy = folder / "scenario.yaml";
  if (fs::exists(scenario_copy))
    os << "<details><summary>scenario file (<code>scenario.yaml</code>)</summary><pre>"
       << escape_html(read_bytes(scenario_copy)) << "</pre></details>\n";
  os << "<h2>Figures" << (groups.size() > 1 ? ": " + escape_html(title_of(groups.front())) : "")
     << "</h2>\n";
  if (groups.size() > 1) {
    os << "<p>The other figure groups, one page each:</p>\n<ul>\n";
    for (std::size_t k = 1; k < groups.size(); ++k)
      os << "<li><a href=\"" << page_name(groups[k], false) << "\">" << escape_html(title_of(groups[k]))
         << "</a> (" << of_group[groups[k]].size() << " figures)</li>\n";
    os << "</ul>\n";
  }
  figure_list(folder, of_group[groups.front()], os);
  os << more;
  for (std::size_t k = 0; k < groups.size(); ++k) {
    std::string body = os.str();
    if (k > 0) {
      std::ostringstream g;
      g << "<h1>" << escape_html(out.heading) << "</h1>\n<p>Figures " << escape_html(title_of(groups[k]))
        << "; the folder's summary, scenario and other figures: <a href=\"report.html\">"
           "report.html</a>.</p>\n";
      figure_list(folder, of_group[groups[k]], g);
      body = g.str();
      out.titles.push_back(title_of(groups[k]));
    }
    const fs::path path = folder / page_name(groups[k], k == 0);
    write_file_atomic(
        path.string(),
        page("robosmc report: " + out.heading + (k > 0 ? " (" + groups[k] + ")" : ""), body));
    out.pages.push_back(path);
    out.figures.push_back(of_group[groups[k]].size());
  }
  return out;
}

// an output folder in a parent's index: its tables (without figures) and links to its pages
void index_section(const fs::path& dir, const fs::path& folder, const FolderPages& f,
                   std::ostream& os) {
  const std::string relative = fs::relative(folder, dir).string();
  os << "<section>\n<h2>" << escape_html(f.heading) << "</h2>\n<p>Folder <code>" << escape_html(relative)
     << "</code>. Figures, scenario and software: ";
  for (std::size_t k = 0; k < f.pages.size(); ++k) {
    const std::string href = fs::relative(f.pages[k], dir).string();
    os << (k == 0 ? "" : ", ") << "<a href=\"" << escape_html(href) << "\">"
       << escape_html(k == 0 ? "report.html" : f.titles[k - 1]) << "</a> (" << f.figures[k]
       << " figures, " << megabytes(fs::file_size(f.pages[k])) << ")";
  }
  os << ".</p>\n";
  const nlohmann::json& s = f.summary;
  if (!s.value("description", std::string()).empty())
    os << "<p>" << escape_html(s["description"].get<std::string>()) << "</p>\n";
  if (is_campaign_folder(folder.string())) {
    campaign_tables(s, os);
    fair_gains_tables(folder.string(), os);
  } else {
    summary_table(s, os);
    all_ensemble_verdicts(s, os);
  }
  os << "</section>\n";
}

FolderPages folder_pages(const fs::path& folder, const std::string& more) {
  try {
    return write_folder_pages(folder, more);
  } catch (const nlohmann::json::exception& e) {  // a field read_summary_file does not check
    throw ScenarioError(folder.string() + "/summary.json: not as robosmc writes it (" + e.what() +
                        ")");
  }
}

}  // namespace

std::string write_report(const std::string& dir_name) {
  const std::vector<std::string> folders = output_folders(dir_name);
  if (folders.empty())
    throw std::invalid_argument(dir_name +
                                " holds no output folder (no summary.json at or under it)");
  const fs::path dir(dir_name);
  const bool own = fs::exists(dir / "summary.json");  // dir is an output folder itself
  std::ostringstream index;
  // robosmc compare's matrix, in this folder or one below it (out/compare under out)
  std::vector<fs::path> matrices;
  if (fs::exists(dir / "compare.json")) matrices.push_back(dir / "compare.json");
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_directory() && fs::exists(entry.path() / "compare.json"))
      matrices.push_back(entry.path() / "compare.json");
  std::sort(matrices.begin(), matrices.end());
  for (const auto& file : matrices)
    compare_matrix(read_compare_file(file), fs::relative(file.parent_path(), dir).string(), index);
  const std::size_t below = folders.size() - (own ? 1 : 0);
  if (below > 0)
    index << "<p>" << below << " output folder" << (below == 1 ? "" : "s")
          << (own ? " below this one" : "")
          << ", each with its summary here and its figures on its own page(s).</p>\n";
  for (std::size_t k = own ? 1 : 0; k < folders.size(); ++k)
    index_section(dir, folders[k], folder_pages(folders[k], ""), index);

  const fs::path path = dir / "report.html";
  if (own) {
    (void)folder_pages(dir,
                       index.str().empty() ? "" : "<h2>Below this folder</h2>\n" + index.str());
  } else {
    write_file_atomic(
        path.string(),
        page("robosmc report: " + fs::weakly_canonical(dir).filename().string(),
             "<h1>robosmc report</h1>\n<p>Folder <code>" + escape_html(fs::absolute(dir).string()) +
                 "</code>.</p>\n" + index.str()));
  }
  return path.string();
}

}  // namespace robosmc::app
