// Campaign files: the edits each run makes to its scenario, the run order and seeds, and bad
// input rejected with the file, the key and the rule.
#include "app/campaign/campaign_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "app/papers/registry.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

// a two-link arm whose two controllers share one nominal model through a YAML alias
const char* kScenario = R"(name: tiny
plant:
  type: planar_arm
  lengths: [1.0, 0.8]
  masses: [2.0, 1.8]
trajectory:
  type: quintic
  q1: [0.5, 0.5]
  duration: 0.1
sample_time: 0.001
duration: 0.05
seed: 3
sensors:
  position_noise_std: 1.0e-5
controllers:
  - name: pd
    type: pd
    kp: 100.0
    kd: 10.0
    model: &nominal
      type: planar_arm
      lengths: [1.0, 0.8]
      masses: [2.0, 1.5]
  - name: ct
    type: computed_torque
    kp: 100.0
    kd: 20.0
    model: *nominal
)";

class CampaignFile : public ::testing::Test {
 protected:
  test::ScratchDir dir{"campaign_file"};
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  }
  Campaign load(const std::string& body) {
    write("tiny.yaml", kScenario);
    return load_campaign(write("c.yaml", "name: c\nscenario: tiny.yaml\n" + body), registry());
  }
  // the message of the ScenarioError that loading `body` throws ("" if none)
  std::string error_of(const std::string& body) {
    try {
      load(body);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  }
};

YAML::Node run_tree(const Campaign& c, std::uint64_t i) {
  return YAML::Load(plan_run(c, i).scenario);
}

TEST_F(CampaignFile, GridEditsSetScaleAndAddExactly) {
  const Campaign c = load(R"(draws: 2
vary:
  - key: plant.masses
    scale: [0.5, 2.0]
  - key: sensors.position_noise_std
    set: [1.0e-4, 2.0e-4, 3.0e-4]
  - key: controllers.pd.kp
    add: [5.0]
)");
  ASSERT_EQ(c.grid_points(), 6u);
  ASSERT_EQ(c.runs(), 12u);
  // run i: grid point i / 2 (the last dimension fastest), draw i % 2
  for (std::uint64_t i = 0; i < c.runs(); ++i) {
    const RunPlan plan = plan_run(c, i);
    EXPECT_EQ(plan.grid_point, i / 2);
    EXPECT_EQ(plan.draw, i % 2);
    const YAML::Node t = YAML::Load(plan.scenario);
    const std::uint64_t g = i / 2;
    const double factor = g / 3 == 0 ? 0.5 : 2.0;
    EXPECT_EQ(t["plant"]["masses"][0].as<double>(), 2.0 * factor);
    EXPECT_EQ(t["plant"]["masses"][1].as<double>(), 1.8 * factor);
    const double noise[] = {1.0e-4, 2.0e-4, 3.0e-4};
    EXPECT_EQ(t["sensors"]["position_noise_std"].as<double>(), noise[g % 3]);
    EXPECT_EQ(t["controllers"][0]["kp"].as<double>(), 105.0);
    EXPECT_EQ(t["controllers"][1]["kp"].as<double>(), 100.0);  // only the named controller
    EXPECT_EQ(t["seed"].as<std::uint64_t>(), plan.seed);
  }
}

TEST_F(CampaignFile, AnAliasedModelIsEditedOnceAndStaysShared) {
  const Campaign c = load("vary:\n  - key: controllers.*.model.masses\n    scale: [2.0]\n");
  const YAML::Node t = run_tree(c, 0);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(t["controllers"][k]["model"]["masses"][0].as<double>(), 4.0);  // not 8
    EXPECT_EQ(t["controllers"][k]["model"]["masses"][1].as<double>(), 3.0);
  }
}

TEST_F(CampaignFile, DrawsAreWithinTheirBoundsPerElementAndReproducible) {
  const Campaign c = load(R"(seed: 11
draws: 50
vary:
  - key: plant.masses
    scale: {uniform: [0.8, 1.2]}
    per_element: true
  - key: plant.lengths
    scale: {loguniform: [0.5, 2.0]}
)");
  std::set<std::uint64_t> seeds;
  int elements_differ = 0;
  for (std::uint64_t i = 0; i < c.runs(); ++i) {
    const YAML::Node t = run_tree(c, i);
    const double f0 = t["plant"]["masses"][0].as<double>() / 2.0;
    const double f1 = t["plant"]["masses"][1].as<double>() / 1.8;
    EXPECT_GE(f0, 0.8 - 1e-15);
    EXPECT_LE(f0, 1.2 + 1e-15);
    EXPECT_GE(f1, 0.8 - 1e-15);
    EXPECT_LE(f1, 1.2 + 1e-15);
    elements_differ += std::abs(f0 - f1) > 1e-12;
    // one factor for the whole list without per_element
    EXPECT_NEAR(t["plant"]["lengths"][0].as<double>() / 1.0,
                t["plant"]["lengths"][1].as<double>() / 0.8, 1e-12);
    seeds.insert(plan_run(c, i).seed);
    EXPECT_EQ(plan_run(c, i).scenario, plan_run(c, i).scenario);  // a pure function of i
  }
  EXPECT_EQ(elements_differ, 50);
  EXPECT_EQ(seeds.size(), 50u);
}

TEST_F(CampaignFile, RunsOfOneDrawShareTheirSeedAndDrawsAcrossGridPoints) {
  const Campaign c = load(R"(draws: 3
vary:
  - key: sensors.position_noise_std
    set: [1.0e-5, 2.0e-5]
  - key: plant.masses
    scale: {normal: [1.0, 0.1]}
)");
  for (std::uint64_t d = 0; d < 3; ++d) {
    const RunPlan a = plan_run(c, d), b = plan_run(c, 3 + d);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(YAML::Load(a.scenario)["plant"]["masses"][0].as<double>(),
              YAML::Load(b.scenario)["plant"]["masses"][0].as<double>());
  }
  EXPECT_NE(plan_run(c, 0).seed, plan_run(c, 1).seed);
}

TEST_F(CampaignFile, AddingADimensionLeavesTheOthersDrawsAlone) {
  const Campaign one =
      load("draws: 4\nvary:\n  - key: plant.masses\n    scale: {uniform: [0.5, 1.5]}\n");
  const Campaign two = load(
      "draws: 4\nvary:\n  - key: plant.masses\n    scale: {uniform: [0.5, 1.5]}\n"
      "  - key: plant.lengths\n    scale: {uniform: [0.9, 1.1]}\n");
  for (std::uint64_t i = 0; i < 4; ++i)
    EXPECT_EQ(run_tree(one, i)["plant"]["masses"][1].as<double>(),
              run_tree(two, i)["plant"]["masses"][1].as<double>());
}

TEST_F(CampaignFile, TheRunScenarioLoadsAsAFileWould) {
  const Campaign c = load("vary:\n  - key: sample_time\n    set: [0.002]\n");
  const Scenario s = load_scenario_text(plan_run(c, 0).scenario, c.scenario_file, registry());
  EXPECT_EQ(s.simulator.params().sample_time, 0.002);
  EXPECT_EQ(s.simulator.params().seed, plan_run(c, 0).seed);
  EXPECT_EQ(s.controllers.size(), 2u);
}

TEST_F(CampaignFile, BadInputNamesTheFileTheKeyAndTheRule) {
  EXPECT_NE(error_of("vary:\n  - key: plant.masss\n    scale: [1.1]\n").find("nothing at 'masss'"),
            std::string::npos);
  EXPECT_NE(error_of("vary:\n  - key: plant.mystery\n    set: [1]\n").find("unknown key 'mystery'"),
            std::string::npos);
  const std::string bounds =
      error_of("vary:\n  - key: plant.masses\n    scale: {uniform: [1.2, 0.8]}\n");
  EXPECT_NE(bounds.find("c.yaml: line 5: vary[0].scale.uniform"), std::string::npos) << bounds;
  EXPECT_NE(bounds.find("expected low < high"), std::string::npos) << bounds;
  EXPECT_NE(error_of("draws: 0\n").find("draws: expected at least 1 draw"), std::string::npos);
  EXPECT_NE(error_of("vary:\n  - key: plant.masses\n    scale: {loguniform: [0, 2]}\n")
                .find("must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of("vary:\n  - key: plant.masses\n    scale: {normal: [1, -1]}\n")
                .find("sd = -1 must be >= 0"),
            std::string::npos);
  EXPECT_NE(error_of("vary:\n  - key: plant.masses\n    scale: [0.9]\n    per_element: true\n")
                .find("applies to a distribution"),
            std::string::npos);
  EXPECT_NE(error_of("vary:\n  - key: plant.masses\n    scale: [0.9]\n    set: [1]\n")
                .find("a dimension has one of set, scale or add"),
            std::string::npos);
  EXPECT_NE(error_of("vary:\n  - key: plant.type\n    scale: [0.9]\n").find("not a number"),
            std::string::npos);
  EXPECT_NE(
      error_of(
          "draws: 100000\nvary:\n  - key: seed\n    set: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, "
          "13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, "
          "34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, "
          "55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, "
          "76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, "
          "97, 98, 99, 100, 101]\n")
          .find("the limit is 10000000"),
      std::string::npos);
  EXPECT_NE(error_of("unknown_key: 1\n").find("unknown key 'unknown_key'"), std::string::npos);
  // found by fuzz/campaign_fuzz: a scenario path the file system refuses (a name over 255
  // bytes) threw std::filesystem::filesystem_error
  std::string long_name = "name: c\nscenario: " + std::string(300, 'x') + ".yaml\n";
  try {
    load_campaign_text(long_name, (dir / "c.yaml").string(), registry());
    ADD_FAILURE() << "a campaign naming no scenario file loaded";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("scenario: no scenario file at"), std::string::npos)
        << e.what();
  }
  // found by fuzz/campaign_fuzz: a grid value that is not UTF-8 reached the records' JSON writer
  // (an uncaught nlohmann::json::type_error)
  EXPECT_NE(error_of("vary:\n  - key: seed\n    set: [1]\n    labels: [\"a\xFF\"]\n")
                .find("c.yaml: line 6, column 16: byte 0xFF is not UTF-8"),
            std::string::npos)
      << error_of("vary:\n  - key: seed\n    set: [1]\n    labels: [\"a\xFF\"]\n");
}

TEST(BundledCampaigns, AllLoad) {
  // every campaign shipped with robosmc parses, and every grid value's scenario builds
  int count = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(ROBOSMC_SOURCE_DIR "/scenarios/campaigns")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    Campaign c;
    EXPECT_NO_THROW(c = load_campaign(e.path().string(), registry()));
    EXPECT_GE(c.runs(), 30u);
    ++count;
  }
  EXPECT_GE(count, 5);
}

}  // namespace
}  // namespace robosmc::app
