// The controllers' guards seen from a scenario (docs/scenarios.md, "Guards"): the simulator's
// faults show up in each run's Status counts, and summary.json carries them, exactly.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/output/run_scenario.hpp"
#include "app/papers/registry.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

const char* kScenario = R"(name: guards
plant:
  type: planar_arm
  lengths: [1.0, 0.8]
  masses: [2.0, 1.5]
  torque_limit: [150, 60]
  q_min: [-3, -3]
  q_max: [3, 3]
initial_state:
  q: [-1.5, 0.0]
trajectory:
  type: cubic
  q1: [0.0, 1.0]
  duration: 0.5
sample_time: 0.001
duration: 0.5
controllers:
  - name: pd
    type: pd
    kp: [400, 200]
    kd: 20
  - name: ct
    type: computed_torque
)";

// one missing sample at 0.1 s, two in a row at 0.2 s, a NaN at 0.3 s, a 1e30 at 0.4 s
const char* kFaults = R"(faults:
  - {kind: sensor_missing, start: 0.1}
  - {kind: sensor_missing, start: 0.2, duration: 0.0015}
  - {kind: sensor_value, joints: [2], start: 0.3, value: .nan}
  - {kind: sensor_value, joints: [1], start: 0.4, value: 1e30}
guards:
  joint_limit_margin: 0.5
)";

class GuardsSummary : public ::testing::Test {
 protected:
  int run(const std::string& text) {
    const auto file = scratch_.path() / "s.yaml";
    std::ofstream(file) << text;
    RunOptions o;
    o.scenario = file.string();
    o.out_dir = (scratch_.path() / "out").string();
    o.quiet = true;
    std::ostringstream out, err;
    const int status = run_scenario(registry(), o, out, err, &runs_);
    err_ = err.str();
    return status;
  }
  nlohmann::json summary() const {
    std::ifstream in(scratch_.path() / "out" / "summary.json");
    return nlohmann::json::parse(in);
  }
  test::ScratchDir scratch_{"guards_summary"};
  ScenarioRuns runs_;
  std::string err_;
};

TEST_F(GuardsSummary, FaultsAreCountedWithTheirFirstTime) {
  ASSERT_EQ(run(std::string(kScenario) + kFaults), 0) << err_;
  const double h = 0.001;
  for (const ControllerRun& r : runs_.runs) {
    SCOPED_TRACE(r.controller);
    const StatusCounts& c = r.result.status_counts;
    auto at = [&c](Status s) { return c[static_cast<std::size_t>(s)]; };
    // the update after a missing sample (or two) comes 2 h (3 h) after the previous one
    EXPECT_EQ(at(Status::late_sample).count, 2);
    EXPECT_DOUBLE_EQ(at(Status::late_sample).first_t, 101 * h);
    EXPECT_EQ(at(Status::input_not_finite).count, 1);
    EXPECT_DOUBLE_EQ(at(Status::input_not_finite).first_t, 300 * h);
    EXPECT_EQ(at(Status::input_out_of_range).count, 1);  // 1e30 is beyond 3 + 0.5 rad
    EXPECT_DOUBLE_EQ(at(Status::input_out_of_range).first_t, 400 * h);
    EXPECT_EQ(at(Status::sample_time_repeated).count, 0);
    // every update counted once: 500 samples less the 3 missing
    long total = 0;
    for (const StatusCount& s : c) total += s.count;
    EXPECT_EQ(total, 497);
  }
  const auto s = summary();
  for (const auto& r : s["runs"]) {
    const auto& g = r["guards"];
    EXPECT_EQ(g["late_sample"]["count"], 2);
    EXPECT_DOUBLE_EQ(g["late_sample"]["first_t"].get<double>(), 101 * h);
    EXPECT_EQ(g["input_not_finite"]["count"], 1);
    EXPECT_EQ(g["input_out_of_range"]["count"], 1);
    EXPECT_FALSE(g.contains("ok"));
    EXPECT_FALSE(g.contains("sample_time_repeated"));  // only what occurred
    EXPECT_EQ(r["held_commands"]["input_not_finite"], 1);
  }
}

TEST_F(GuardsSummary, ACleanRunHasNoGuardsAndTheBoundsAreOptional) {
  // without bounds the 1e30 goes through the law (the earlier behaviour); no lateness
  ASSERT_EQ(run(std::string(kScenario) +
                "faults:\n  - {kind: sensor_value, joints: [1], start: 0.4, value: 1e30}\n"),
            0)
      << err_;
  // a copy: a range-for over summary()["runs"] would outlive the temporary (ASan caught it)
  const nlohmann::json with_fault = summary();
  for (const auto& r : with_fault["runs"]) {
    EXPECT_FALSE(r["guards"].contains("input_out_of_range"));
    EXPECT_FALSE(r["guards"].contains("late_sample"));
  }
  ASSERT_EQ(run(kScenario), 0) << err_;
  const nlohmann::json clean = summary();
  for (const auto& r : clean["runs"]) EXPECT_EQ(r["guards"], nlohmann::json::object());
}

TEST_F(GuardsSummary, BadGuardsAreBadInput) {
  EXPECT_EQ(run(std::string(kScenario) + "guards: {late_factor: 1}\n"), 2);
  EXPECT_NE(err_.find("late_factor = 1 must be > 1"), std::string::npos) << err_;
  EXPECT_EQ(run(std::string(kScenario) + "guards: {q_min: [0, 0], q_max: [1, -1]}\n"), 2);
  EXPECT_NE(err_.find("q_max[1] = -1 must be > q_min[1] = 0"), std::string::npos) << err_;
  EXPECT_EQ(run(std::string(kScenario) + "guards: {late: 2}\n"), 2);
  EXPECT_NE(err_.find("late"), std::string::npos) << err_;
}

}  // namespace
}  // namespace robosmc::app
