// `robosmc reproduce PAPER --tuned` (app/papers/fair_gains.hpp): the bundled studies load, bad
// studies are refused naming the key and the rule, Wang's study scenario keeps the Table 2 setup
// of the reproduction's scenario, and a small study end to end: its held-out campaign gives, draw
// by draw, the very ||e||_RMS each tune judged its gains on, each claim's count is the count of
// draws where the per-draw values satisfy it, and the report shows the study.
#include "app/papers/fair_gains.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "app/campaign/records.hpp"
#include "app/papers/registry.hpp"
#include "app/report/figures.hpp"
#include "app/report/report.hpp"
#include "app/scenario/exit_status.hpp"
#include "app/scenario/scenario.hpp"
#include "support/one_link.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

TEST(FairGains, EveryBundledStudyLoads) {
  int count = 0;
  for (const auto& e : fs::directory_iterator(ROBOSMC_SOURCE_DIR "/scenarios/tuning")) {
    const std::string name = e.path().filename().string();
    if (name.find("_fair_gains.yaml") == std::string::npos) continue;
    SCOPED_TRACE(name);
    const FairGainsStudy s = load_fair_gains_study(e.path().string(), registry());
    EXPECT_FALSE(s.claims.empty());
    EXPECT_GE(s.controllers.size(), 2u);
    ++count;
  }
  EXPECT_EQ(count, 3);  // one per paper
}

// the study's Panda scenario is the reproduction's Table 2 setup: plant, start, trajectory,
// timing and the five presets node for node
TEST(FairGains, WangsStudyScenarioKeepsTheTable2Setup) {
  const YAML::Node paper = YAML::LoadFile(ROBOSMC_SOURCE_DIR "/scenarios/wang2020/panda_7dof.yaml");
  const YAML::Node study =
      YAML::LoadFile(ROBOSMC_SOURCE_DIR "/scenarios/wang2020/panda_7dof_fair_gains.yaml");
  auto text = [](const YAML::Node& n) {
    YAML::Emitter e;
    e << n;
    return std::string(e.c_str());
  };
  for (const char* key :
       {"plant", "initial_state", "trajectory", "sample_time", "duration", "seed"})
    EXPECT_EQ(text(study[key]), text(paper[key])) << key;
  int presets = 0;
  for (const YAML::Node& c : study["controllers"]) {
    const std::string name = c["name"].as<std::string>();
    if (name == "pd" || name == "computed_torque") continue;
    for (const YAML::Node& p : paper["controllers"])
      if (p["name"].as<std::string>() == name) {
        EXPECT_EQ(text(c), text(p)) << name;
        ++presets;
      }
  }
  EXPECT_EQ(presets, 5);
}

// a one-link arm (no gravity, 10 ms sample, encoder noise): two PDs, cheap enough to tune
const std::string kScenario = test::one_link_scenario("fair_one_link", R"(  - {name: soft, type: pd, kp: 30.0, kd: 3.0}
  - {name: stiff, type: pd, kp: 300.0, kd: 8.0}
  - {name: relay, type: zero_torque}
)");

const char* kObjective = R"(weights: {rms: 1.0, chattering: 0.0, saturation: 0.0}
scales: {rms: 0.01}
training: {draws: 2, seed: 1}
held_out: {draws: 6, seed: 77}
)";

struct Study {
  test::ScratchDir dir{"fair_gains"};
  std::string file = (dir / "study.yaml").string();
  Study(const std::string& study_text = "") {
    std::ofstream(dir / "one_link.yaml") << kScenario;
    std::ofstream(dir / "objective.yaml") << kObjective;
    std::ofstream(file) << (study_text.empty() ? R"(name: one_link_fair
scenario: one_link.yaml
objective: objective.yaml
budget: 24
controllers: [soft, stiff]
claims:
  - {text: stiff is better, ordered: [stiff, soft]}
  - {text: soft is better in chattering, ordered: [soft, stiff], metric: chattering}
)"
                                                   : study_text);
  }
};

std::string refused(const std::string& study_text) {
  Study s(study_text);
  try {
    (void)load_fair_gains_study(s.file, registry());
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(FairGains, BadStudiesAreRefusedNamingTheKeyAndTheRule) {
  const std::string head = "name: x\nscenario: one_link.yaml\nobjective: objective.yaml\n";
  const std::string claims = "claims:\n  - {text: t, ordered: [stiff, soft]}\n";
  EXPECT_NE(refused(head + "budget: 0\ncontrollers: [soft, stiff]\n" + claims)
                .find("budget: 0: must be in [1, "),
            std::string::npos);
  EXPECT_NE(refused(head + "budget: 10\ncontrollers: [soft, soft]\n" + claims)
                .find("a controller is named twice"),
            std::string::npos);
  EXPECT_NE(refused(head + "budget: 10\ncontrollers: [soft, stiff]\nclaims:\n"
                           "  - {text: t, ordered: [stiff, nobody]}\n")
                .find("'nobody' is not one of the study's controllers"),
            std::string::npos);
  EXPECT_NE(refused(head + "budget: 10\ncontrollers: [soft, stiff]\nclaims:\n"
                           "  - {text: t, ordered: [stiff, soft], metric: speed}\n")
                .find("'speed': not a metric"),
            std::string::npos);
  EXPECT_NE(refused(head + "budget: 10\ncontrollers: [soft, stiff]\nclaims:\n"
                           "  - {text: t, ordered: [stiff, soft], lowest: [stiff, soft]}\n")
                .find("expected one of ordered or lowest"),
            std::string::npos);
  EXPECT_NE(refused(head + "budget: 10\ncontrollers: [soft, relay]\nclaims:\n"
                           "  - {text: t, ordered: [relay, soft]}\n")
                .find("'relay' (zero_torque) declares no tunable gains"),
            std::string::npos);
  EXPECT_NE(refused("name: x\nscenario: none.yaml\nobjective: objective.yaml\nbudget: 10\n"
                    "controllers: [soft]\n" + claims)
                .find("no scenario file at"),
            std::string::npos);
}

TEST(FairGains, TheHeldOutCampaignIsTheTunesJudgementDrawByDraw) {
  Study s;
  ReproduceOptions o;
  o.out_dir = (s.dir / "out").string();
  o.jobs = 2;
  std::ostringstream out, err;
  ASSERT_EQ(reproduce_fair_gains("test", s.file, o, out, err), kExitOk) << err.str();
  const fs::path dir = s.dir / "out" / "fair_gains";
  std::ifstream in(dir / "fair_gains.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  ASSERT_EQ(summary["controllers"].size(), 2u);
  EXPECT_EQ(summary["held_out_draws"], 6);

  const CampaignRecords records((dir / "ensemble" / "campaign.sqlite").string(),
                                CampaignRecords::Mode::read);
  std::vector<std::vector<double>> rms;  // soft, soft_tuned, stiff, stiff_tuned
  for (const char* c : {"soft", "soft_tuned", "stiff", "stiff_tuned"})
    rms.push_back(records.metric(c, "rms_norm", 0));
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string c = i == 0 ? "soft" : "stiff";
    std::ifstream tune_in(dir / "tune" / c / "tune.json");
    const nlohmann::json tune = nlohmann::json::parse(tune_in);
    const auto& start = tune["start"]["held_out_metrics"]["rms_norm_per_draw"];
    const auto& tuned = tune["tuned"]["held_out_metrics"]["rms_norm_per_draw"];
    ASSERT_EQ(start.size(), 6u);
    for (std::size_t d = 0; d < 6; ++d) {
      EXPECT_EQ(rms[2 * i][d], start[d].get<double>()) << c << " draw " << d;
      EXPECT_EQ(rms[2 * i + 1][d], tuned[d].get<double>()) << c << " tuned, draw " << d;
    }
    // the tuned PD is better on its own held-out draws than its start
    EXPECT_LT(tune["tuned"]["held_out"].get<double>(), tune["start"]["held_out"].get<double>());
  }
  // each claim's count, recounted from the per-draw values
  auto count = [&](std::size_t a, std::size_t b, const char* metric) {
    const char* names[] = {"soft", "soft_tuned", "stiff", "stiff_tuned"};
    const auto va = records.metric(names[a], metric, 0), vb = records.metric(names[b], metric, 0);
    std::size_t holds = 0;
    for (std::size_t d = 0; d < va.size(); ++d) holds += va[d] < vb[d];
    return holds;
  };
  const auto& claims = summary["claims"];
  ASSERT_EQ(claims.size(), 2u);
  EXPECT_EQ(claims[0]["paper_gains"]["holds_in"], count(2, 0, "rms_norm"));
  EXPECT_EQ(claims[0]["fair_gains"]["holds_in"], count(3, 1, "rms_norm"));
  EXPECT_EQ(claims[1]["paper_gains"]["holds_in"], count(0, 2, "chattering"));
  EXPECT_EQ(claims[1]["fair_gains"]["holds_in"], count(1, 3, "chattering"));
  EXPECT_NE(out.str().find("stiff is better: holds in"), std::string::npos) << out.str();

  // the report of the held-out campaign carries the study: gains, scores, claims, convergence
  (void)write_report(dir.string());
  std::ifstream page_in(dir / "ensemble" / "report.html");
  std::stringstream page;
  page << page_in.rdbuf();
  EXPECT_NE(page.str().find("gains: scenario → tuned"), std::string::npos);
  EXPECT_NE(page.str().find("<td>stiff is better</td>"), std::string::npos);
  EXPECT_NE(page.str().find("held-out score"), std::string::npos);
  if (gnuplot_available()) {
    EXPECT_TRUE(fs::exists(dir / "ensemble" / "fig_tune_convergence.svg"));
  }

  // a rerun resumes the searches from their records: the same tuned gains
  std::ostringstream out2, err2;
  ASSERT_EQ(reproduce_fair_gains("test", s.file, o, out2, err2), kExitOk) << err2.str();
  std::ifstream again_in(dir / "fair_gains.json");
  const nlohmann::json again = nlohmann::json::parse(again_in);
  EXPECT_EQ(again["controllers"][0]["gains"], summary["controllers"][0]["gains"]);
  EXPECT_EQ(again["claims"], summary["claims"]);
}

}  // namespace
}  // namespace robosmc::app
