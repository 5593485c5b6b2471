#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "app/papers/compare.hpp"
#include "app/output/table.hpp"
#include "app/papers/registry.hpp"
#include "app/scenario/scenario.hpp"
#include "support/one_link.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

// the controller families every plant's file must hold (by type)
const std::set<std::string> kFamilies = {
    "pd", "computed_torque", "ffotsmc_spo", "galicki_tsm", "first_order_smc", "inner_loop_pd",
    "ssosm", "issosm", "super_twisting", "adaptive_super_twisting", "boundary_layer_smc",
    "adaptive_smc"};

TEST(CompareCommand, EveryPlantFileLoadsWithEveryFamily) {
  const auto files = compare_scenarios();
  ASSERT_EQ(files.size(), 4u);
  std::set<std::string> plants;
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    const Scenario s = load_scenario(file, registry());  // throws on any bad key or limit violation
    plants.insert(s.plant);
    std::set<std::string> types;
    std::set<std::string> names;
    for (const auto& c : s.controllers) {
      types.insert(std::string(c.controller->type()));
      names.insert(c.name);
    }
    EXPECT_EQ(types, kFamilies);
    EXPECT_TRUE(names.count("FFOTSMCSPO") && names.count("SMCSPO"));
    for (const char* law :
         {"super_twisting", "adaptive_super_twisting", "boundary_layer_smc", "adaptive_smc"})
      for (const char* form : {"_explicit", "_implicit"})  // each with both discretizations
        EXPECT_TRUE(names.count(std::string(law) + form)) << law << form;
  }
  EXPECT_EQ(plants, (std::set<std::string>{"siso_axis", "edda", "comau_smart3", "mujoco"}));
}

TEST(CompareCommand, MatrixHasAnEntryPerControllerAndFilesAgree) {
  const test::ScratchDir scratch("compare_test");
  const fs::path& out = scratch.path();
  CompareOptions options;
  options.out_dir = out.string();
  options.plants = {"siso_axis"};
  options.report = false;
  std::ostringstream sout, serr;
  std::vector<CompareEntry> entries;
  ASSERT_EQ(run_compare(options, sout, serr, &entries), 0) << serr.str();

  std::string file;
  for (const auto& f : compare_scenarios())
    if (fs::path(f).stem() == "siso_axis") file = f;
  const Scenario s = load_scenario(file, registry());
  ASSERT_EQ(s.plant, "siso_axis");
  ASSERT_EQ(entries.size(), s.controllers.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    EXPECT_EQ(entries[i].controller, s.controllers[i].name);
    EXPECT_NE(sout.str().find(entries[i].controller), std::string::npos);
    // every family tracks the axis (a diverged run is a failure here, never skipped)
    EXPECT_EQ(entries[i].status, "ok") << entries[i].controller;
    // one joint: ||e||_RMS = rms(e) >= mean|e| = MAE (Cauchy-Schwarz)
    EXPECT_GE(entries[i].rms_norm, entries[i].mae_max) << entries[i].controller;
    EXPECT_GT(entries[i].max_abs_tau, 0.0);
  }

  std::ifstream json_file(out / "compare.json");
  const auto json = nlohmann::json::parse(json_file);
  ASSERT_EQ(json.at("matrix").size(), entries.size());
  EXPECT_DOUBLE_EQ(json["matrix"][0]["rms_norm"].get<double>(), entries[0].rms_norm);
  std::ifstream csv(out / "compare.csv");
  std::string line;
  std::size_t rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, entries.size() + 1);
  fs::remove_all(out);
}

// --tuned: on each plant the tunable controllers tuned under one budget and judged on 10 held-out
// noise seeds; the untunable ones are named and left out; exactly one controller is the lowest in
// each draw (the "lowest" shares add up to the draws); the objective's scale is the matrix's
// lowest ||e||_RMS on the plant
TEST(CompareCommand, TunedRedoesTheMatrixOnHeldOutDraws) {
  const test::ScratchDir scratch("compare_tuned");
  const fs::path scenarios = scratch.path() / "scenarios";
  fs::create_directories(scenarios);
  std::ofstream(scenarios / "one_link.yaml") << test::one_link_scenario("compare_one_link", R"(  - {name: soft, type: pd, kp: 30.0, kd: 3.0}
  - {name: stiff, type: pd, kp: 300.0, kd: 8.0}
  - {name: relay, type: zero_torque}
  - {name: no_kd, type: pd, kp: 30.0, kd: 0.0}
)");
  CompareOptions options;
  options.out_dir = (scratch.path() / "out").string();
  options.scenario_dir = scenarios.string();
  options.report = false;
  options.tuned = true;
  options.budget = 8;
  options.jobs = 2;
  std::ostringstream sout, serr;
  std::vector<CompareEntry> entries;
  ASSERT_EQ(run_compare(options, sout, serr, &entries), 0) << serr.str();
  std::ifstream in(scratch.path() / "out" / "compare_tuned.json");
  const auto json = nlohmann::json::parse(in);
  ASSERT_EQ(json["plants"].size(), 1u);
  const auto& plant = json["plants"][0];
  EXPECT_EQ(plant["not_tunable"], nlohmann::json::array({"relay"}));
  // kd = 0 gives an empty relative range: left out with the tuner's reason, not the end of it
  ASSERT_EQ(plant["no_search_space"].size(), 1u);
  EXPECT_NE(plant["no_search_space"][0].get<std::string>().find("no_kd (controllers.no_kd.kd"),
            std::string::npos)
      << plant["no_search_space"];
  ASSERT_EQ(plant["controllers"].size(), 2u);
  ASSERT_EQ(plant["claims"].size(), 2u);
  for (const char* gains : {"paper_gains", "fair_gains"}) {
    int lowest = 0;
    for (const auto& c : plant["claims"]) lowest += c[gains]["holds_in"].get<int>();
    EXPECT_EQ(lowest, 10) << gains;
  }
  const double best = std::min(entries[0].rms_norm, entries[1].rms_norm);  // soft, stiff
  std::ifstream objective(scratch.path() / "out" / "tuned" / "one_link" / "objective.yaml");
  std::stringstream text;
  text << objective.rdbuf();
  EXPECT_NE(text.str().find("scales: {rms: " + format_general(best, 17) + "}"), std::string::npos)
      << text.str();
  // a budget outside the tuner's limits is refused before anything runs
  options.budget = 0;
  options.out_dir = (scratch.path() / "refused").string();
  EXPECT_EQ(run_compare(options, sout, serr), 2);
  EXPECT_FALSE(fs::exists(options.out_dir));
}

TEST(CompareCommand, UnknownPlantIsBadInput) {
  CompareOptions options;
  options.plants = {"no_such_plant"};
  const test::ScratchDir scratch("compare_bad");
  options.out_dir = scratch.path().string();
  std::ostringstream sout, serr;
  EXPECT_EQ(run_compare(options, sout, serr), 2);
  EXPECT_NE(serr.str().find("known: comau_smart3"), std::string::npos) << serr.str();
}

}  // namespace
}  // namespace robosmc::app
