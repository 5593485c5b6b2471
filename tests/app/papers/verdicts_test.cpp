// Each reproduction's verdicts pinned, and its headline numbers held within their ensemble's
// spread (issue 17 item 6), on fewer draws than the reproduction runs so CI can afford them.
//
// The expectations are the full ensembles of `robosmc reproduce all` (scenarios/campaigns/*:
// Wang 2020 Table 2 over 30 draws, Ferrara Table III over 200, Galicki experiment 3 over 50; the
// numbers as docs/<paper>.md print them). Every claim there is decided — its 95 % Wilson interval
// lies wholly above or below one half — so here, on D draws of the same campaigns (their seeds,
// full durations), each claim must be decided the same way: "holds" = the interval's low
// end above 0.5, "does not hold" = its high end below 0.5. A flipped verdict fails; so does a claim
// that became undecided, or one missing or new (the claim lists must match).
//
// Headline numbers (each controller's ensemble mean of the paper's metric) must lie within four
// standard errors of the full ensemble's mean at D draws: |m_D − m_N| <= 4 σ √(N/D) with
// σ = (CI half-width at N) / 1.96. That is a range from the ensemble's spread, not one run's
// digits: a change that moves a number past it moved it by more than the draws explain.
// D: Wang 8 (each draw is 5 Panda runs of 37.5 s), Ferrara 40, Galicki 10; Wang's coupling study
// (c = 0 and 1 only) and its feed-forward / bandwidth-limited presets 4 each.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/papers/ensemble.hpp"
#include "app/papers/ferrara2015/ferrara2015.hpp"
#include "app/papers/galicki2015/galicki2015.hpp"
#include "app/papers/wang2020/wang2020.hpp"
#include "app/scenario/exit_status.hpp"
#include "support/scratch_dir.hpp"

#include <yaml-cpp/yaml.h>
#include "support/float_build.hpp"

namespace robosmc::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Pinned {
  std::string claim;
  bool holds;
};

// a mean and its 95 % CI over the full ensemble of N draws; NaN: every run diverged
struct Headline {
  std::string what;
  double mean, low, high;
};

EnsembleOptions options(const std::string& campaign, const test::ScratchDir& dir,
                        std::uint64_t draws) {
  EnsembleOptions o;
  o.campaign_file = std::string(ROBOSMC_SOURCE_DIR) + "/scenarios/campaigns/" + campaign;
  o.out_dir = (dir / "ensemble").string();
  o.jobs = 2;
  o.draws = draws;
  return o;
}

// every recorded claim decided as pinned, and no claim missing or new
void expect_verdicts(const nlohmann::json& record, const std::vector<Pinned>& pinned) {
  std::map<std::string, bool> expected;
  for (const auto& p : pinned) expected[p.claim] = p.holds;
  std::set<std::string> seen;
  for (const auto& c : record.at("claims")) {
    const std::string claim = c.at("claim").get<std::string>();
    seen.insert(claim);
    const auto it = expected.find(claim);
    if (it == expected.end()) {
      ADD_FAILURE() << "a claim not pinned: " << claim;
      continue;
    }
    const double low = c.at("ci")[0].get<double>(), high = c.at("ci")[1].get<double>();
    if (it->second)
      EXPECT_GT(low, 0.5) << claim << " should hold: " << c.at("text").get<std::string>();
    else
      EXPECT_LT(high, 0.5) << claim << " should not hold: " << c.at("text").get<std::string>();
  }
  for (const auto& p : pinned)
    EXPECT_TRUE(seen.count(p.claim)) << "claim no longer reported: " << p.claim;
}

// m_D within four standard errors (at D draws) of the full ensemble's mean
void expect_within_spread(const Headline& full, double mean_d, std::size_t n, std::size_t d) {
  if (std::isnan(full.mean)) {
    EXPECT_TRUE(std::isnan(mean_d)) << full.what << ": every run diverged in the full ensemble";
    return;
  }
  const double sigma = (full.high - full.low) / 2.0 / 1.96 * std::sqrt(double(n) / double(d));
  EXPECT_LE(std::abs(mean_d - full.mean), 4.0 * sigma)
      << full.what << ": " << mean_d << " at " << d << " draws, " << full.mean << " [" << full.low
      << ", " << full.high << "] at " << n;
}

double number(const nlohmann::json& v) {
  return v.is_null() ? kNaN : v.get<double>();
}

TEST(PaperVerdicts, Wang2020Table2) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the verdicts' headline numbers and spreads are the double build's (the float build's numbers: docs/float.md)");
  const std::vector<Pinned> pinned = {
      {"Table 2 row 1: FFOTSMCSPO < FOTSMCSPO < TSMCSPO < FOSMCSPO < SMCSPO (MAE)", false},
      {"Table 2 row 1: FFOTSMCSPO has the lowest MAE", true},
      {"Table 2 row 2: FFOTSMCSPO < FOTSMCSPO < TSMCSPO < FOSMCSPO < SMCSPO (MAE)", false},
      {"Table 2 row 2: FFOTSMCSPO has the lowest MAE", false},
      {"Table 2 row 3: FFOTSMCSPO < FOTSMCSPO < TSMCSPO < FOSMCSPO < SMCSPO (MAE)", false},
      {"Table 2 row 3: FFOTSMCSPO has the lowest MAE", true},
      {"Table 2 row 4: FFOTSMCSPO < FOTSMCSPO < TSMCSPO < FOSMCSPO < SMCSPO (MAE)", false},
      {"Table 2 row 4: FFOTSMCSPO has the lowest MAE", false},
      {"Table 2 row 5: FFOTSMCSPO < FOTSMCSPO < TSMCSPO < FOSMCSPO < SMCSPO (MAE)", false},
      {"Table 2 row 5: FFOTSMCSPO has the lowest MAE", false},
      {"Table 2 row 6: FFOTSMCSPO < FOTSMCSPO < TSMCSPO < FOSMCSPO < SMCSPO (MAE)", false},
      {"Table 2 row 6: FFOTSMCSPO has the lowest MAE", false},
      {"Table 2 row 7: FFOTSMCSPO < FOTSMCSPO < TSMCSPO < FOSMCSPO < SMCSPO (MAE)", false},
      {"Table 2 row 7: FFOTSMCSPO has the lowest MAE", false},
      {"Table 2 row X-axis: FFOTSMCSPO < FOTSMCSPO < TSMCSPO < FOSMCSPO < SMCSPO (MAE)", false},
      {"Table 2 row X-axis: FFOTSMCSPO has the lowest MAE", true},
      {"Table 2 row Y-axis: FFOTSMCSPO < FOTSMCSPO < TSMCSPO < FOSMCSPO < SMCSPO (MAE)", false},
      {"Table 2 row Y-axis: FFOTSMCSPO has the lowest MAE", true},
      {"Table 2 row Z-axis: FFOTSMCSPO < FOTSMCSPO < TSMCSPO < FOSMCSPO < SMCSPO (MAE)", false},
      {"Table 2 row Z-axis: FFOTSMCSPO has the lowest MAE", false},
      {"Table 2: FFOTSMCSPO < FOTSMCSPO < TSMCSPO < FOSMCSPO < SMCSPO on all 10 rows (MAE)", false},
  };
  // Table 2 MAE [deg] per row and controller
  const std::vector<Headline> table2 = {
      {"1/FFOTSMCSPO", 0.05606, 0.05537, 0.05672},
      {"1/FOSMCSPO", 0.1106, 0.1091, 0.1121},
      {"1/FOTSMCSPO", 0.06221, 0.06141, 0.06298},
      {"1/SMCSPO", 0.2565, 0.2549, 0.2581},
      {"1/TSMCSPO", 0.182, 0.1812, 0.1828},
      {"2/FFOTSMCSPO", 0.01545, 0.01535, 0.01554},
      {"2/FOSMCSPO", 0.007417, 0.00738, 0.007458},
      {"2/FOTSMCSPO", 0.01567, 0.01556, 0.01579},
      {"2/SMCSPO", 0.002772, 0.002766, 0.002779},
      {"2/TSMCSPO", 0.003688, 0.003682, 0.003694},
      {"3/FFOTSMCSPO", 0.06484, 0.06424, 0.06545},
      {"3/FOSMCSPO", 0.1269, 0.1247, 0.1289},
      {"3/FOTSMCSPO", 0.07126, 0.07044, 0.07204},
      {"3/SMCSPO", 0.3279, 0.3254, 0.3304},
      {"3/TSMCSPO", 0.2218, 0.2203, 0.2232},
      {"4/FFOTSMCSPO", 0.01199, 0.01194, 0.01204},
      {"4/FOSMCSPO", 0.007998, 0.007995, 0.008},
      {"4/FOTSMCSPO", 0.009974, 0.009941, 0.01001},
      {"4/SMCSPO", 0.004139, 0.004129, 0.00415},
      {"4/TSMCSPO", 0.005886, 0.005884, 0.005888},
      {"5/FFOTSMCSPO", 0.0135, 0.01346, 0.01354},
      {"5/FOSMCSPO", 0.001945, 0.001939, 0.001952},
      {"5/FOTSMCSPO", 0.01277, 0.01271, 0.01282},
      {"5/SMCSPO", 0.002372, 0.002349, 0.002396},
      {"5/TSMCSPO", 0.001954, 0.001938, 0.001971},
      {"6/FFOTSMCSPO", 0.007286, 0.007261, 0.007311},
      {"6/FOSMCSPO", 0.004496, 0.004492, 0.0045},
      {"6/FOTSMCSPO", 0.005905, 0.00589, 0.005919},
      {"6/SMCSPO", 0.002844, 0.002824, 0.002865},
      {"6/TSMCSPO", 0.003794, 0.003779, 0.003809},
      {"7/FFOTSMCSPO", 0.0005901, 0.0005845, 0.0005956},
      {"7/FOSMCSPO", 0.0004575, 0.0004536, 0.0004613},
      {"7/FOTSMCSPO", 0.0005143, 0.0005057, 0.0005237},
      {"7/SMCSPO", 0.0009467, 0.0009366, 0.0009571},
      {"7/TSMCSPO", 0.0007948, 0.0007845, 0.0008055},
      {"X-axis/FFOTSMCSPO", 0.1795, 0.1778, 0.1812},
      {"X-axis/FOSMCSPO", 0.3266, 0.3193, 0.3337},
      {"X-axis/FOTSMCSPO", 0.2, 0.1973, 0.2028},
      {"X-axis/SMCSPO", 0.815, 0.8089, 0.8209},
      {"X-axis/TSMCSPO", 0.5747, 0.5714, 0.5779},
      {"Y-axis/FFOTSMCSPO", 0.8317, 0.8205, 0.8424},
      {"Y-axis/FOSMCSPO", 1.894, 1.861, 1.927},
      {"Y-axis/FOTSMCSPO", 0.9412, 0.9256, 0.9565},
      {"Y-axis/SMCSPO", 4.746, 4.721, 4.77},
      {"Y-axis/TSMCSPO", 3.373, 3.358, 3.389},
      {"Z-axis/FFOTSMCSPO", 0.1607, 0.1599, 0.1616},
      {"Z-axis/FOSMCSPO", 0.07642, 0.07558, 0.07728},
      {"Z-axis/FOTSMCSPO", 0.1574, 0.1564, 0.1585},
      {"Z-axis/SMCSPO", 0.06161, 0.06063, 0.06253},
      {"Z-axis/TSMCSPO", 0.05248, 0.05193, 0.053},
  };
  const test::ScratchDir dir("paper_verdicts_wang");
  std::ostringstream out, err;
  nlohmann::json record;
  constexpr std::size_t kDraws = 8;
  ASSERT_EQ(
      ensemble_wang2020(options("wang2020_table2_ensemble.yaml", dir, kDraws), out, err, &record),
      kExitOk)
      << err.str();
  EXPECT_EQ(record.at("draws").get<std::size_t>(), kDraws);
  expect_verdicts(record, pinned);
  std::map<std::string, double> got;
  for (const auto& row : record.at("table2"))
    for (const auto& [name, c] : row.at("controllers").items())
      got[row.at("row").get<std::string>() + "/" + name] = number(c.at("mean"));
  ASSERT_EQ(got.size(), table2.size());
  for (const auto& h : table2) expect_within_spread(h, got.at(h.what), 30, kDraws);
}

// The coupling study (section (g), NOT IN THE PAPER) at its two ends, c = 0 and c = 1, on D = 4
// draws each (a copy of the bundled campaign with the other grid points left out; 4 of 4 is the
// fewest draws whose Wilson interval clears one half). The full ensemble: 10 draws per c.
TEST(PaperVerdicts, Wang2020CouplingStudyAtItsEnds) {
  const std::string chain = "FFOTSMCSPO < FOTSMCSPO < TSMCSPO < FOSMCSPO < SMCSPO";
  const std::string calm =
      "TSMCSPO, FOSMCSPO and SMCSPO at the torque limit on under 1 % of joints 1 and 3's samples";
  const std::vector<Pinned> pinned = {
      {"c = 0: " + chain + " on all 10 Table 2 rows (MAE)", false},
      {"c = 0: FFOTSMCSPO has the lowest ||e||_RMS", false},
      {"c = 0: " + calm, true},
      {"c = 1: " + chain + " on all 10 Table 2 rows (MAE)", false},
      {"c = 1: FFOTSMCSPO has the lowest ||e||_RMS", true},
      {"c = 1: " + calm, false},
  };
  // ||e||_RMS [rad] per coupling and controller, the full ensemble (10 draws)
  const std::vector<Headline> rms = {
      {"0/FFOTSMCSPO", 2.922e-04, 2.909e-04, 2.935e-04},
      {"0/FOTSMCSPO", 2.7563e-04, 2.7507e-04, 2.7620e-04},
      {"0/TSMCSPO", 6.4659e-05, 6.4620e-05, 6.4698e-05},
      {"0/FOSMCSPO", 7.9912e-05, 7.9866e-05, 7.9959e-05},
      {"0/SMCSPO", 1.23380e-04, 1.23311e-04, 1.23449e-04},
      {"1/FFOTSMCSPO", 0.001934, 0.001917, 0.001950},
      {"1/FOTSMCSPO", 0.002077, 0.002045, 0.002113},
      {"1/TSMCSPO", 0.005833, 0.005802, 0.005859},
      {"1/FOSMCSPO", 0.003572, 0.003532, 0.003611},
      {"1/SMCSPO", 0.008529, 0.008463, 0.008589},
  };
  const test::ScratchDir dir("paper_verdicts_wang_coupling");
  YAML::Node campaign = YAML::LoadFile(std::string(ROBOSMC_SOURCE_DIR) +
                                       "/scenarios/campaigns/wang2020_coupling.yaml");
  campaign["scenario"] = std::string(ROBOSMC_SOURCE_DIR) + "/scenarios/wang2020/panda_7dof.yaml";
  YAML::Node grid = campaign["vary"][0];
  ASSERT_EQ(grid["key"].as<std::string>(), "plant");
  for (const char* key : {"set", "labels"}) {
    YAML::Node ends;
    ends.push_back(grid[key][0]);
    ends.push_back(grid[key][grid[key].size() - 1]);
    grid[key] = ends;
  }
  ASSERT_EQ(grid["labels"][0].as<std::string>(), "0");
  ASSERT_EQ(grid["labels"][1].as<std::string>(), "1");
  const std::string copy = (dir / "wang2020_coupling_ends.yaml").string();
  std::ofstream(copy) << YAML::Dump(campaign) << '\n';
  EnsembleOptions o = options("wang2020_coupling.yaml", dir, 4);
  o.campaign_file = copy;
  std::ostringstream out, err;
  nlohmann::json record;
  ASSERT_EQ(coupling_wang2020(o, out, err, &record), kExitOk) << err.str();
  expect_verdicts(record, pinned);
  std::map<std::string, double> got;
  for (const auto& point : record.at("coupling"))
    for (const auto& [name, c] : point.at("controllers").items())
      got[point.at("coupling").get<std::string>() + "/" + name] = number(c.at("rms_norm"));
  ASSERT_EQ(got.size(), rms.size());
  for (const auto& h : rms) expect_within_spread(h, got.at(h.what), 10, 4);
}

// The feed-forward and bandwidth-limited presets over 4 of the 30 draws (section (h), NOT IN THE
// PAPER).
TEST(PaperVerdicts, Wang2020FeedForwardAndBandwidthLimited) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the verdicts' headline numbers and spreads are the double build's (the float build's numbers: docs/float.md)");
  const std::vector<Pinned> pinned = {
      {"FOSMCSPO_ff < TSMCSPO_ff < SMCSPO_ff < FOTSMCSPO_ff < FFOTSMCSPO_ff (||e||_RMS)", true},
      {"every *_ff preset has a lower ||e||_RMS than every *_bl preset", true},
      {"the paper's FFOTSMCSPO_ff < FOTSMCSPO_ff < TSMCSPO_ff < FOSMCSPO_ff < SMCSPO_ff on all 10 "
       "Table 2 rows (MAE)",
       false},
      {"the paper's FFOTSMCSPO_bl < FOTSMCSPO_bl < TSMCSPO_bl < FOSMCSPO_bl < SMCSPO_bl on all 10 "
       "Table 2 rows (MAE)",
       false},
  };
  // ||e||_RMS [rad] per controller, the full ensemble (30 draws)
  const std::vector<Headline> rms = {
      {"FFOTSMCSPO_ff", 3.759e-04, 3.745e-04, 3.774e-04},
      {"FOTSMCSPO_ff", 3.471e-04, 3.460e-04, 3.482e-04},
      {"TSMCSPO_ff", 3.98572e-07, 3.98490e-07, 3.98655e-07},
      {"FOSMCSPO_ff", 3.2547e-07, 3.2511e-07, 3.2579e-07},
      {"SMCSPO_ff", 1.3745e-06, 1.3707e-06, 1.3784e-06},
      {"FFOTSMCSPO_bl", 0.007452, 0.007420, 0.007482},
      {"FOTSMCSPO_bl", 0.007931, 0.007887, 0.007971},
      {"TSMCSPO_bl", 0.66, 0.17, 1.33},  // 5 of 30 draws lose the arm (up to 5.4 rad)
      {"FOSMCSPO_bl", 0.008244, 0.008186, 0.008295},
      {"SMCSPO_bl", 5.303, 5.253, 5.344},
  };
  const test::ScratchDir dir("paper_verdicts_wang_ff");
  std::ostringstream out, err;
  nlohmann::json record;
  constexpr std::size_t kDraws = 4;
  ASSERT_EQ(feedforward_wang2020(options("wang2020_feedforward_ensemble.yaml", dir, kDraws), out,
                                 err, &record),
            kExitOk)
      << err.str();
  EXPECT_EQ(record.at("draws").get<std::size_t>(), kDraws);
  expect_verdicts(record, pinned);
  std::map<std::string, double> got;
  for (const auto& c : record.at("controllers"))
    got[c.at("controller").get<std::string>()] = number(c.at("rms_norm"));
  ASSERT_EQ(got.size(), rms.size());
  for (const auto& h : rms) expect_within_spread(h, got.at(h.what), 30, kDraws);
}

TEST(PaperVerdicts, Ferrara2015Table3) {
  const std::vector<Pinned> pinned = {
      {"SSOSM < PD (||e||_RMS)", true},
      {"issosm < SSOSM (||e||_RMS)", false},
      {"issosm_zero < SSOSM (||e||_RMS)", false},
      {"issosm_fd < SSOSM (||e||_RMS)", false},
      {"Table III's ordering issosm < SSOSM < PD (||e||_RMS)", false},
      {"Table III's ordering issosm_zero < SSOSM < PD (||e||_RMS)", false},
      {"Table III's ordering issosm_fd < SSOSM < PD (||e||_RMS)", false},
  };
  // Table III ||e||_RMS [rad] per controller
  const std::vector<Headline> table3 = {
      {"pd", 0.04434, 0.04332, 0.04534},   {"ssosm", 0.009202, 0.008917, 0.009502},
      {"issosm", 0.4616, 0.4214, 0.5032},  {"issosm_zero", 0.03432, 0.03186, 0.03693},
      {"issosm_fd", 1.008, 0.9524, 1.061},
  };
  const test::ScratchDir dir("paper_verdicts_ferrara");
  std::ostringstream out, err;
  nlohmann::json record;
  constexpr std::size_t kDraws = 40;
  ASSERT_EQ(ensemble_ferrara2015(options("ferrara2015_table3_ensemble.yaml", dir, kDraws), out, err,
                                 &record),
            kExitOk)
      << err.str();
  EXPECT_EQ(record.at("draws").get<std::size_t>(), kDraws);
  expect_verdicts(record, pinned);
  std::map<std::string, double> got;
  for (const auto& r : record.at("table3"))
    got[r.at("controller").get<std::string>()] = number(r.at("rms_norm_mean"));
  ASSERT_EQ(got.size(), table3.size());
  for (const auto& h : table3) expect_within_spread(h, got.at(h.what), 200, kDraws);
}

TEST(PaperVerdicts, Galicki2015Experiment3) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the verdicts' headline numbers and spreads are the double build's (the float build's numbers: docs/float.md)");
  const std::vector<Pinned> pinned = {
      {"Good performance under 1e-8 noise (tsm_implicit_diff: every joint within 0.001 rad over "
       "the last 2 s)",
       true},
      {"Good performance under 1e-8 noise (tsm_implicit_exact: every joint within 0.001 rad over "
       "the last 2 s)",
       true},
      {"The literal u_r of (16) diverges at h = 1e-4 s (tsm_literal_exact)", true},
      {"The literal u_r of (16) diverges at h = 1e-4 s (tsm_literal_diff)", true},
      {"tsm_implicit_diff has a lower final |e| (max joint) than first_order_smc", true},
      {"tsm_implicit_diff has a lower chattering than first_order_smc", true},
      {"tsm_implicit_exact has a lower final |e| (max joint) than tsm_implicit_diff", true},
  };
  // final |e| (max joint) [rad] per controller; NaN: every run diverged
  const std::vector<Headline> experiment3 = {
      {"tsm_literal_exact", kNaN, kNaN, kNaN},
      {"tsm_implicit_exact", 2.5e-07, 2.475e-07, 2.525e-07},
      {"tsm_literal_diff", kNaN, kNaN, kNaN},
      {"tsm_implicit_diff", 8.315e-05, 7.186e-05, 9.504e-05},
      {"first_order_smc", 0.0002691, 0.0002661, 0.0002723},
  };
  const test::ScratchDir dir("paper_verdicts_galicki");
  std::ostringstream out, err;
  nlohmann::json record;
  constexpr std::size_t kDraws = 10;
  ASSERT_EQ(ensemble_galicki2015(options("galicki2015_experiment3_ensemble.yaml", dir, kDraws), out,
                                 err, &record),
            kExitOk)
      << err.str();
  EXPECT_EQ(record.at("draws").get<std::size_t>(), kDraws);
  expect_verdicts(record, pinned);
  std::map<std::string, double> got;
  for (const auto& r : record.at("experiment3"))
    got[r.at("controller").get<std::string>()] = number(r.at("final_abs_mean"));
  ASSERT_EQ(got.size(), experiment3.size());
  for (const auto& h : experiment3) expect_within_spread(h, got.at(h.what), 50, kDraws);
}

}  // namespace
}  // namespace robosmc::app
