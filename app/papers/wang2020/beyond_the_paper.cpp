// `robosmc reproduce wang2020`, the ensembles of what the paper does not do (issue 17 items 1–2):
// section (g), the coupling study (the five Table 2 presets with the Panda's inertial coupling
// scaled), and section (h), the feed-forward and bandwidth-limited variants over the Table 2
// ensemble's draws. Both decide their claims draw by draw, as section (f) does.
#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/output/table.hpp"
#include "app/papers/wang2020/table2.hpp"
#include "app/papers/wang2020/wang2020.hpp"
#include "app/scenario/exit_status.hpp"
#include "robosmc/stats/ensemble.hpp"

namespace robosmc::app {
namespace {

using wang2020::kOrder;

// a printed table whose columns are as wide as their widest cell (a mean [CI] has as many
// digits as its interval supports, so the widths are known only once the cells are)
void print_fitted(const std::vector<std::string>& headers,
                  const std::vector<std::vector<std::string>>& rows, std::ostream& out) {
  std::vector<Column> columns;
  for (std::size_t i = 0; i < headers.size(); ++i) {
    std::size_t w = headers[i].size();
    for (const auto& r : rows) w = std::max(w, r[i].size());
    columns.push_back({headers[i], w + 2});
  }
  const Table t(columns, "    ");
  t.header(out);
  for (const auto& r : rows) t.row(out, r);
}

// entries [g·draws, (g+1)·draws) of a per-run vector: grid point g's draws
template <typename T>
std::vector<T> grid_slice(const std::vector<T>& v, std::size_t g, std::size_t draws) {
  const std::size_t begin = std::min(v.size(), g * draws), end = std::min(v.size(), begin + draws);
  return std::vector<T>(v.begin() + static_cast<std::ptrdiff_t>(begin),
                        v.begin() + static_cast<std::ptrdiff_t>(end));
}

std::vector<std::vector<double>> grid_slice(const std::vector<std::vector<double>>& v,
                                            std::size_t g, std::size_t draws) {
  std::vector<std::vector<double>> out;
  for (const auto& column : v) out.push_back(grid_slice(column, g, draws));
  return out;
}

// per run: the mean of two joints' saturated shares (joints 1 and 3, the coaxial pair)
std::vector<double> saturation_of(const Ensemble& e, const std::string& controller, int a,
                                  int b) {
  const std::vector<double> x = e.values(controller, "saturation", a);
  const std::vector<double> y = e.values(controller, "saturation", b);
  std::vector<double> mean(std::min(x.size(), y.size()));
  for (std::size_t i = 0; i < mean.size(); ++i) mean[i] = 0.5 * (x[i] + y[i]);
  return mean;
}

std::string chain_of(const std::vector<std::string>& names, const std::string& suffix = "") {
  std::string chain;
  for (std::size_t c = 0; c < names.size(); ++c) chain += (c ? " < " : "") + names[c] + suffix;
  return chain;
}

// the paper's ordering on all ten Table 2 rows, per draw, and the fewest..most rows it holds on
struct RowsVerdict {
  DrawVerdicts every_row;
  int fewest = 10, most = 0;
};

RowsVerdict table2_rows(const Ensemble& e, const std::string& suffix, std::size_t g,
                        std::size_t draws) {
  std::vector<DrawVerdicts> rows;
  for (int row = 0; row < 10; ++row)
    rows.push_back(ordered_in_draws(grid_slice(wang2020::row_values(e, row, suffix), g, draws)));
  RowsVerdict v{all_in_draws(rows)};
  for (std::size_t d = 0; d < v.every_row.size(); ++d) {
    int held = 0;
    for (const auto& r : rows) held += d < r.size() && r[d];
    v.fewest = std::min(v.fewest, held);
    v.most = std::max(v.most, held);
  }
  return v;
}

// a share as a table cell: "100 % [72, 100] (10/10)"
std::string share_cell(const stats::Proportion& p) {
  return stats::format_share(p) + " (" + std::to_string(p.successes) + "/" +
         std::to_string(p.trials) + ")";
}

// the draws in which every value is below `bound` (a failed run is not)
DrawVerdicts all_below(const std::vector<std::vector<double>>& values, double bound) {
  std::vector<DrawVerdicts> each;
  for (const auto& v : values)
    each.push_back(at_most_in_draws(v, std::vector<double>(v.size(), bound)));
  return all_in_draws(each);
}

// ‖e‖_RMS above which a run has lost the arm: a tenth of a radian, RMS over the whole run, is
// far outside any tracking (the working runs are 1e-7–1e-2 rad) and inside what a run that
// leaves the trajectory reaches (SMCSPO_bl: 5 rad)
constexpr double kLostArm = 0.1;

// the three integer presets (α = 1): the ones the coupling mechanism is about
const std::vector<std::string> kIntegerPresets = {"TSMCSPO", "FOSMCSPO", "SMCSPO"};

// a joint is "calm" below this saturated share (a run that chatters at the limit is at 10–95 %)
constexpr double kCalm = 0.01;

}  // namespace

int coupling_wang2020(const EnsembleOptions& options, std::ostream& out, std::ostream& err,
                      nlohmann::json* record) {
  out << "(g) NOT IN THE PAPER: the coupling study (" << options.campaign_file
      << ").\n"
         "    The five presets of Table 2 (identified diagonal model, exact SPO, the paper's gains) "
         "on the\n"
         "    Panda's rigid-body dynamics (robosmc's dopri5; no joint-limit constraints) with M(q)'s "
         "off-diagonal\n"
         "    terms scaled by c (c = 0: no inertial coupling; the bias forces stay the arm's); each "
         "cell the\n"
         "    mean [95 % CI] over the draws of q(0) + N(0, (1e-9 rad)^2), common to every c\n";
  int status = kExitOk;
  const std::optional<Ensemble> ens = run_ensemble(options, "    ", out, err, status);
  if (!ens) return status;
  const Ensemble& e = *ens;
  const std::size_t grid = e.campaign.grid_points();
  const std::size_t draws = e.campaign.draws;
  std::vector<std::string> labels;
  for (const Dimension& d : e.campaign.dimensions)
    if (d.is_grid()) labels = d.labels;
  if (labels.size() != grid) {
    err << "robosmc reproduce wang2020: " << options.campaign_file
        << ": expected one grid dimension (the coupling)\n";
    return kExitFailure;
  }

  std::vector<std::string> headers = {"c"};
  for (const auto& c : kOrder) headers.push_back(c);
  std::vector<std::vector<double>> rms, sat13;
  for (const auto& c : kOrder) {
    rms.push_back(e.values(c, "rms_norm", 0));
    sat13.push_back(saturation_of(e, c, 1, 3));
  }
  std::vector<std::vector<std::string>> rms_rows, sat_rows;
  for (std::size_t g = 0; g < grid; ++g) {
    std::vector<std::string> r = {labels[g]}, s = {labels[g]};
    for (std::size_t c = 0; c < kOrder.size(); ++c) {
      r.push_back(e.estimate(grid_slice(rms[c], g, draws)));
      s.push_back(e.estimate(grid_slice(sat13[c], g, draws)));
    }
    rms_rows.push_back(r);
    sat_rows.push_back(s);
  }
  out << "    ||e||_RMS [rad]:\n";
  print_fitted(headers, rms_rows, out);
  out << "    share of samples at the torque limit, joints 1 and 3 (their mean):\n";
  print_fitted(headers, sat_rows, out);

  out << "    claims per c, as the share of the " << draws
      << " draws in which each holds [Wilson 95 % CI]:\n";
  const std::string paper_chain = chain_of(kOrder);
  std::vector<std::string> claim_headers = {"c", "Table 2 ordering, all 10 rows",
                                            "rows it holds on", "FFOTSMCSPO lowest ||e||_RMS",
                                            "integer presets calm on joints 1, 3"};
  std::vector<std::vector<std::string>> claim_rows;
  nlohmann::json claims = nlohmann::json::array(), per_c = nlohmann::json::array();
  std::vector<std::vector<double>> integer_sat;
  for (const auto& name : kIntegerPresets) integer_sat.push_back(saturation_of(e, name, 1, 3));
  for (std::size_t g = 0; g < grid; ++g) {
    const RowsVerdict rows = table2_rows(e, "", g, draws);
    const stats::Proportion ordering = verdict_share(rows.every_row, e.bootstrap.level);
    const stats::Proportion lowest =
        verdict_share(lowest_in_draws(grid_slice(rms, g, draws)), e.bootstrap.level);
    const stats::Proportion calm =
        verdict_share(all_below(grid_slice(integer_sat, g, draws), kCalm), e.bootstrap.level);
    claim_rows.push_back({labels[g], share_cell(ordering),
                          std::to_string(rows.fewest) + ".." + std::to_string(rows.most),
                          share_cell(lowest), share_cell(calm)});
    const std::string at = "c = " + labels[g] + ": ";
    claims.push_back(claim_json(at + paper_chain + " on all 10 Table 2 rows (MAE)", ordering));
    claims.push_back(claim_json(at + "FFOTSMCSPO has the lowest ||e||_RMS", lowest));
    claims.push_back(claim_json(at + "TSMCSPO, FOSMCSPO and SMCSPO at the torque limit on under "
                                     "1 % of joints 1 and 3's samples",
                                calm));
    nlohmann::json point = {{"coupling", labels[g]}, {"controllers", nlohmann::json::object()}};
    for (std::size_t c = 0; c < kOrder.size(); ++c) {
      const stats::Summary r = stats::summarize(grid_slice(rms[c], g, draws), e.bootstrap);
      const stats::Summary s = stats::summarize(grid_slice(sat13[c], g, draws), e.bootstrap);
      point["controllers"][kOrder[c]] = {{"rms_norm", r.mean},
                                         {"rms_norm_ci", interval_json(r.mean_ci)},
                                         {"saturation_joints_1_3", s.mean},
                                         {"finite", r.finite}};
    }
    per_c.push_back(point);
  }
  print_fitted(claim_headers, claim_rows, out);
  out << "    (\"calm\": TSMCSPO, FOSMCSPO and SMCSPO each at the limit on under 1 % of the "
         "samples of joints 1 and 3)\n";
  if (record) {
    *record = e.json();
    (*record)["coupling"] = per_c;
    (*record)["claims"] = claims;
  }
  return kExitOk;
}

int feedforward_wang2020(const EnsembleOptions& options, std::ostream& out, std::ostream& err,
                         nlohmann::json* record) {
  out << "(h) NOT IN THE PAPER: the feed-forward (*_ff) and bandwidth-limited-SPO (*_bl) presets "
         "of section (b)\n"
         "    over the Table 2 ensemble's draws ("
      << options.campaign_file
      << "); each cell the mean [95 % CI] over the draws\n";
  int status = kExitOk;
  const std::optional<Ensemble> ens = run_ensemble(options, "    ", out, err, status);
  if (!ens) return status;
  const Ensemble& e = *ens;
  const std::size_t draws = e.draws();

  // the one-run ordering of the *_ff presets (docs/wang2020.md "What works on a 7-DOF arm")
  const std::vector<std::string> ff_order = {"FOSMCSPO", "TSMCSPO", "SMCSPO", "FOTSMCSPO",
                                             "FFOTSMCSPO"};
  std::vector<std::vector<std::string>> rows;
  std::vector<std::vector<double>> ff_rms, bl_rms, ff_chain;
  nlohmann::json table = nlohmann::json::array();
  for (const char* suffix : {"_ff", "_bl"}) {
    for (const auto& c : kOrder) {
      const std::string name = c + suffix;
      const std::vector<double> rms = e.values(name, "rms_norm", 0);
      const std::vector<double> sat = e.values(name, "saturation", 0);
      const stats::Proportion lost = verdict_share(
          all_below({rms}, kLostArm), e.bootstrap.level);  // holds = kept the arm
      const stats::Proportion lost_share =
          stats::wilson(lost.trials - lost.successes, lost.trials, e.bootstrap.level);
      rows.push_back({name, e.estimate(rms), e.estimate(sat), share_cell(lost_share)});
      (std::string(suffix) == "_ff" ? ff_rms : bl_rms).push_back(rms);
      const stats::Summary s = stats::summarize(rms, e.bootstrap);
      table.push_back({{"controller", name},
                       {"rms_norm", s.mean},
                       {"rms_norm_ci", interval_json(s.mean_ci)},
                       {"finite", s.finite}});
    }
  }
  for (const auto& c : ff_order) ff_chain.push_back(e.values(c + "_ff", "rms_norm", 0));
  print_fitted({"controller", "||e||_RMS [rad]", "saturated share (mean over joints)",
                "lost the arm (||e||_RMS > 0.1 rad)"},
               rows, out);

  // every *_ff below every *_bl, draw by draw
  DrawVerdicts ff_beats_bl(draws, true);
  for (std::size_t d = 0; d < draws; ++d)
    for (const auto& f : ff_rms)
      for (const auto& b : bl_rms)
        ff_beats_bl[d] = ff_beats_bl[d] && d < f.size() && d < b.size() &&
                         std::isfinite(f[d]) && std::isfinite(b[d]) && f[d] < b[d];
  const RowsVerdict ff_rows = table2_rows(e, "_ff", 0, draws);
  const RowsVerdict bl_rows = table2_rows(e, "_bl", 0, draws);
  struct Claim {
    std::string text;
    stats::Proportion share;
  };
  const std::vector<Claim> claims = {
      {chain_of(ff_order, "_ff") + " (||e||_RMS)",
       verdict_share(ordered_in_draws(ff_chain), e.bootstrap.level)},
      {"every *_ff preset has a lower ||e||_RMS than every *_bl preset",
       verdict_share(ff_beats_bl, e.bootstrap.level)},
      {"the paper's " + chain_of(kOrder, "_ff") + " on all 10 Table 2 rows (MAE)",
       verdict_share(ff_rows.every_row, e.bootstrap.level)},
      {"the paper's " + chain_of(kOrder, "_bl") + " on all 10 Table 2 rows (MAE)",
       verdict_share(bl_rows.every_row, e.bootstrap.level)},
  };
  out << "    claims, as the share of the " << draws
      << " draws in which each holds [Wilson 95 % CI]:\n";
  nlohmann::json claims_json = nlohmann::json::array();
  for (const Claim& c : claims) {
    out << "    " << c.text << ": " << holds_in(c.share) << '\n';
    claims_json.push_back(claim_json(c.text, c.share));
  }
  out << "    the paper's ordering holds per draw on " << ff_rows.fewest << ".." << ff_rows.most
      << " of the 10 rows with the feed-forward, on " << bl_rows.fewest << ".." << bl_rows.most
      << " with the bandwidth-limited SPO\n";
  if (record) {
    *record = e.json();
    (*record)["controllers"] = table;
    (*record)["claims"] = claims_json;
  }
  return kExitOk;
}

}  // namespace robosmc::app
