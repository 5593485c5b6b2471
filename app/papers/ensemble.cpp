#include "app/papers/ensemble.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <thread>

#include "app/campaign/run_campaign.hpp"
#include "app/output/output_folder.hpp"
#include "app/output/staged_folder.hpp"
#include "app/papers/catalog.hpp"
#include "app/scenario/bundled_data.hpp"
#include "app/scenario/exit_status.hpp"
#include "app/scenario/yaml_node.hpp"

namespace robosmc::app {
namespace {

std::size_t shortest(const std::vector<std::vector<double>>& values) {
  if (values.empty()) return 0;
  std::size_t n = values[0].size();
  for (const auto& v : values) n = std::min(n, v.size());
  return n;
}

bool all_finite(const std::vector<std::vector<double>>& values, std::size_t d) {
  return std::all_of(values.begin(), values.end(),
                     [d](const std::vector<double>& v) { return std::isfinite(v[d]); });
}

std::string seconds_text(double s) {
  char buf[48];
  if (s < 10.0)
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 120.0)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else
    std::snprintf(buf, sizeof buf, "%.1f min", s / 60.0);
  return buf;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

// The value at a dotted path of maps in `node`, as a number; NaN when absent or not a number.
double number_at(YAML::Node node, const std::string& key) {
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) {
    if (!node.IsMap() || !node[part]) return std::nan("");
    node = node[part];
  }
  const auto v = number_of(node);
  return v ? *v : std::nan("");
}

}  // namespace

// ---- verdicts ----------------------------------------------------------------------------------

DrawVerdicts ordered_in_draws(const std::vector<std::vector<double>>& values) {
  const std::size_t n = shortest(values);
  DrawVerdicts holds(n, false);
  for (std::size_t d = 0; d < n; ++d) {
    bool ok = all_finite(values, d);
    for (std::size_t c = 1; ok && c < values.size(); ++c) ok = values[c - 1][d] < values[c][d];
    holds[d] = ok;
  }
  return holds;
}

DrawVerdicts lowest_in_draws(const std::vector<std::vector<double>>& values) {
  const std::size_t n = shortest(values);
  DrawVerdicts holds(n, false);
  for (std::size_t d = 0; d < n; ++d) {
    bool ok = all_finite(values, d);
    for (std::size_t c = 1; ok && c < values.size(); ++c) ok = values[0][d] < values[c][d];
    holds[d] = ok;
  }
  return holds;
}

DrawVerdicts at_most_in_draws(const std::vector<double>& values,
                              const std::vector<double>& bounds) {
  const std::size_t n = std::min(values.size(), bounds.size());
  DrawVerdicts holds(n, false);
  for (std::size_t d = 0; d < n; ++d)
    holds[d] = std::isfinite(values[d]) && !std::isnan(bounds[d]) && values[d] <= bounds[d];
  return holds;
}

DrawVerdicts all_in_draws(const std::vector<DrawVerdicts>& claims) {
  if (claims.empty()) return {};
  std::size_t n = claims[0].size();
  for (const auto& c : claims) n = std::min(n, c.size());
  DrawVerdicts holds(n, true);
  for (const auto& c : claims)
    for (std::size_t d = 0; d < n; ++d) holds[d] = holds[d] && c[d];
  return holds;
}

stats::Proportion verdict_share(const DrawVerdicts& holds, double level) {
  const auto yes = static_cast<std::size_t>(std::count(holds.begin(), holds.end(), true));
  return stats::wilson(yes, holds.size(), level);
}

namespace {

struct FewSeeds {  // the finite values of a few seeds: mean, sd and the estimate as printed
  double sd = 0.0;
  std::string estimate;  // "m [lo, hi]", empty when no value is finite
};

FewSeeds few_seeds(const std::vector<double>& values) {
  std::vector<double> finite;
  for (double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  if (finite.empty()) return {};
  double mean = 0.0, sq = 0.0;
  for (double v : finite) mean += v;
  mean /= double(finite.size());
  for (double v : finite) sq += (v - mean) * (v - mean);
  return {finite.size() > 1 ? std::sqrt(sq / double(finite.size() - 1)) : 0.0,
          stats::format_estimate(mean, stats::bootstrap_mean_ci(finite))};
}

}  // namespace

std::string mean_ci_sd(const std::vector<double>& values) {
  const FewSeeds f = few_seeds(values);
  if (f.estimate.empty()) return "—";
  char spread[32];
  std::snprintf(spread, sizeof(spread), "%.2g", f.sd);
  return f.estimate + " sd " + spread;
}

std::string supported_mean(const std::vector<double>& values) {
  const FewSeeds f = few_seeds(values);
  return f.estimate.empty() ? "—" : f.estimate.substr(0, f.estimate.find(" ["));
}

std::string holds_in(const stats::Proportion& share) {
  // the count too: format_share prints only the digits the CI supports, so 1 of 200 reads "0 %"
  return "holds in " + stats::format_share(share) + " of " + std::to_string(share.trials) +
         " draws (" + std::to_string(share.successes) + "/" + std::to_string(share.trials) + ")";
}

nlohmann::json interval_json(const stats::Interval& interval) {
  return nlohmann::json::array({finite_or_null(interval.low), finite_or_null(interval.high)});
}

nlohmann::json claim_json(const std::string& claim, const stats::Proportion& share) {
  return {
      {"claim", claim},
      {"holds_in", share.successes},
      {"draws", share.trials},
      {"share", finite_or_null(share.share)},
      {"ci", interval_json(share.ci)},
      {"text", holds_in(share)}};
}

// ---- an ensemble -------------------------------------------------------------------------------

std::size_t Ensemble::draws() const {
  return records.run_indices().size();
}

std::vector<double> Ensemble::values(const std::string& controller, const std::string& metric,
                                     int joint, double scale) const {
  std::vector<double> v = records.metric(controller, metric, joint);
  const std::vector<std::string> status = records.statuses(controller);
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = i < status.size() && status[i] == "ok" ? v[i] * scale : std::nan("");
  return v;
}

stats::Proportion Ensemble::status_share(const std::string& controller,
                                         const std::string& status) const {
  const std::vector<std::string> s = records.statuses(controller);
  const auto n = static_cast<std::size_t>(std::count(s.begin(), s.end(), status));
  return stats::wilson(n, s.size(), bootstrap.level);
}

std::vector<double> Ensemble::scenario_number(const std::string& key) const {
  std::vector<double> out;
  for (std::uint64_t run : records.run_indices())
    out.push_back(number_at(YAML::Load(plan_run(campaign, run).scenario), key));
  return out;
}

std::string Ensemble::estimate(const std::vector<double>& values) const {
  const stats::Summary s = stats::summarize(values, bootstrap);
  if (s.finite == 0) return "-";
  return stats::format_estimate(s.mean, s.mean_ci);
}

nlohmann::json Ensemble::json() const {
  return {{"campaign", campaign.file},
          {"folder", folder},
          {"draws", draws()},
          {"varied", describe_draws(campaign)},
          {"confidence_level", bootstrap.level},
          {"bootstrap_resamples", bootstrap.resamples},
          {"records_sha256", records.digest()},
          {"wall_seconds", seconds},
          {"reading",
           "each claim is decided per draw from the records; 'holds in x % [lo, hi] of "
           "n draws' is the share of draws in which it holds with its Wilson interval; "
           "a draw whose run failed counts as not holding"}};
}

std::string describe_draws(const Campaign& c) {
  std::string text;
  for (const Dimension& d : c.dimensions) {
    if (!text.empty()) text += "; ";
    const char* op = d.edit == EditKind::set ? " = " : d.edit == EditKind::scale ? " *= " : " += ";
    text += d.key + op;
    if (d.is_grid()) {
      text += "{";
      for (std::size_t i = 0; i < d.labels.size(); ++i) text += (i ? ", " : "") + d.labels[i];
      text += "}";
    } else {
      const Distribution& dist = *d.distribution;
      switch (dist.kind) {
        case Distribution::Kind::uniform:
          text += "uniform(" + number_text(dist.a) + ", " + number_text(dist.b) + ")";
          break;
        case Distribution::Kind::loguniform:
          text += "loguniform(" + number_text(dist.a) + ", " + number_text(dist.b) + ")";
          break;
        case Distribution::Kind::normal:
          text += "normal(mean " + number_text(dist.a) + ", sd " + number_text(dist.b) + ")";
          break;
        case Distribution::Kind::choice:
          text += "one of " + std::to_string(dist.choices.size()) + " choices";
          break;
      }
      if (d.per_element) text += " per element";
    }
  }
  if (!text.empty()) text += "; ";
  text += c.seed_per_run ? "noise seed per draw" : "noise seed fixed (the scenario's)";
  return text;
}

std::optional<Ensemble> run_ensemble(const EnsembleOptions& o, const std::string& indent,
                                     std::ostream& out, std::ostream& err, int& status) {
  Campaign campaign;
  try {
    campaign = load_campaign(o.campaign_file, registry(), o.draws);
  } catch (const ScenarioError& e) {
    err << "robosmc reproduce: " << e.what() << '\n';
    status = kExitBadInput;
    return std::nullopt;
  }
  std::size_t controllers = campaign.controllers.size();
  if (controllers == 0) controllers = YAML::Load(campaign.scenario_text)["controllers"].size();
  out << indent << "ensemble: ";
  if (campaign.grid_points() > 1)  // a study over a grid: its draws at each point
    out << campaign.grid_points() << " grid points x " << campaign.draws << " draws = ";
  out << campaign.runs() << (campaign.grid_points() > 1 ? " runs" : " draws") << " x "
      << controllers << " controllers ("
      << describe_draws(campaign) << "), --jobs " << o.jobs;
  if (std::isfinite(o.seconds_per_draw)) {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const double parallel = std::min<double>(o.jobs, cores);
    out << "; expected about "
        << seconds_text(o.seconds_per_draw * static_cast<double>(campaign.runs()) / parallel)
        << " (" << seconds_text(o.seconds_per_draw) << " per draw, measured on the run above)";
  }
  out << '\n' << std::flush;

  // a fresh campaign each time: an earlier ensemble folder (robosmc's) is replaced whole
  namespace fs = std::filesystem;
  const fs::path db = fs::path(o.out_dir) / "campaign.sqlite";
  try {
    check_output_target(o.out_dir);
  } catch (const ScenarioError& e) {
    err << "robosmc reproduce: " << e.what() << '\n';
    status = kExitBadInput;
    return std::nullopt;
  }
  std::error_code ignored;
  fs::remove_all(o.out_dir, ignored);

  CampaignOptions co;
  co.file = o.campaign_file;
  co.out_dir = o.out_dir;
  co.jobs = o.jobs;
  co.draws = o.draws;
  co.quiet = false;  // the progress on err; the campaign's own table is not printed
  std::ostringstream table;
  const auto start = std::chrono::steady_clock::now();
  if (const int st = run_campaign(registry(), co, table, err)) {
    status = st;
    return std::nullopt;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  try {
    CampaignRecords records(db.string(), CampaignRecords::Mode::read);
    stats::BootstrapOptions b;
    b.resamples = campaign.bootstrap_resamples;
    b.level = campaign.confidence_level;
    b.seed = 1;
    out << indent << "ran in " << seconds_text(seconds) << "; records in " << db.string()
        << ", statistics in " << (fs::path(o.out_dir) / "summary.json").string() << '\n';
    Ensemble e{std::move(campaign), o.out_dir, std::move(records), b, seconds};
    if (e.draws() < 10)
      out << indent
          << "(fewer than 10 draws: a bootstrap interval of a mean covers less than its level; "
             "the shares' Wilson intervals stay valid)\n";
    return e;
  } catch (const std::exception& e) {
    err << "robosmc reproduce: " << e.what() << '\n';
    status = kExitFailure;
    return std::nullopt;
  }
}

void record_ensemble(const std::string& output_folder, const nlohmann::json& ensemble,
                     bool further) {
  const std::string path = (std::filesystem::path(output_folder) / "summary.json").string();
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the summary to add the ensemble to");
  nlohmann::json summary = nlohmann::json::parse(in);
  if (further)
    summary["further_ensembles"].push_back(ensemble);
  else
    summary["ensemble"] = ensemble;
  write_file_atomic(path, summary.dump(2) + "\n");
}

namespace {

int reproduce_into(const std::string& paper, const std::string& campaign,
                   const ReproduceOptions& options, double seconds_per_draw,
                   const std::string& folder, const std::string& ensemble_dir, bool further,
                   EnsembleSection section, std::ostream& out, std::ostream& err) {
  EnsembleOptions e;
  e.campaign_file = bundled_path(campaign);
  e.out_dir = (std::filesystem::path(options.out_dir) / ensemble_dir).string();
  e.jobs = options.jobs;
  e.draws = options.draws;
  e.seconds_per_draw = seconds_per_draw;
  try {  // the records are read back from the database: a disk error ends up here
    nlohmann::json verdicts;
    if (int status = section(e, out, err, &verdicts)) return status;
    record_ensemble((std::filesystem::path(options.out_dir) / folder).string(), verdicts, further);
  } catch (const std::exception& ex) {
    err << "robosmc reproduce " << paper << ": " << ex.what() << '\n';
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

int reproduce_ensemble(const std::string& paper, const std::string& campaign,
                       const ReproduceOptions& options, double seconds_per_draw,
                       const std::string& folder, EnsembleSection section, std::ostream& out,
                       std::ostream& err) {
  return reproduce_into(paper, campaign, options, seconds_per_draw, folder, "ensemble", false,
                        section, out, err);
}

int reproduce_further_ensemble(const std::string& paper, const std::string& campaign,
                               const ReproduceOptions& options, double seconds_per_draw,
                               const std::string& folder, const std::string& ensemble_dir,
                               EnsembleSection section, std::ostream& out, std::ostream& err) {
  return reproduce_into(paper, campaign, options, seconds_per_draw, folder, ensemble_dir, true,
                        section, out, err);
}

}  // namespace robosmc::app
