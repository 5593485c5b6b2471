// The scenario key `faults:`: every key reaches SimulationParams (YAML's .nan and .inf included),
// `--set` edits it, and a bad element fails naming the file, the line and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "app/scenario/registry.hpp"
#include "app/scenario/scenario.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

// line numbers matter: the error tests name them
const char* kFaults = R"(name: faults
plant:
  type: planar_arm
  lengths: [1.0, 0.8]
  masses: [2.0, 1.5]
  torque_limit: [50, 30]
trajectory:
  type: constant
  q: [0.2, 0.1]
sample_time: 0.01
duration: 1.0
faults:
  - kind: sensor_value
    joints: [2]
    start: 0.05
    value: .nan
  - kind: sensor_value
    value: 1e30
    probability: 0.25
    duration: .inf
  - kind: sensor_value
    value: -.inf
  - kind: actuator_loss
    joints: 1
    fraction: 0.5
    start: 0.1
    duration: 0.2
  - kind: sensor_hold
    joints: [1, 2]
    value: .NaN
  - kind: sensor_stuck
    start: 0.5
    duration: 0.1
  - kind: sensor_missing
    start: 0.3
  - kind: late_sample
    start: 0.7
    value: +.Inf
controllers:
  - name: pd
    type: pd
    kp: 100
    kd: 20
)";

class ScenarioFaults : public ::testing::Test {
 protected:
  Scenario load(const std::string& text, const LoadOptions& options = {}) {
    const std::string path = (scratch_ / "scenario.yaml").string();
    std::ofstream(path) << text;
    return load_scenario(path, Registry::builtin(), options);
  }

  /// The message of loading `text`, which must fail.
  std::string error(const std::string& text) {
    try {
      (void)load(text);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    ADD_FAILURE() << "loaded";
    return "";
  }

  /// kFaults with its first `from` replaced by `to`.
  static std::string edit(const std::string& from, const std::string& to) {
    std::string s = kFaults;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  }

  test::ScratchDir scratch_{"scenario_faults"};
};

TEST_F(ScenarioFaults, EveryKeyReachesTheSimulationParams) {
  Scenario sc = load(kFaults);
  const std::vector<FaultParams>& f = sc.simulator.params().faults;
  ASSERT_EQ(f.size(), 8u);
  EXPECT_EQ(f[0].kind, FaultKind::sensor_value);
  EXPECT_EQ(f[0].joints, std::vector<int>{2});
  EXPECT_EQ(f[0].start, 0.05);
  EXPECT_EQ(f[0].duration, 0.0);
  EXPECT_EQ(f[0].probability, 1.0);
  EXPECT_TRUE(std::isnan(f[0].value));
  EXPECT_EQ(f[1].value, 1e30);
  EXPECT_EQ(f[1].probability, 0.25);
  EXPECT_EQ(f[1].duration, INFINITY);
  EXPECT_TRUE(f[1].joints.empty());
  EXPECT_EQ(f[2].value, -INFINITY);
  EXPECT_EQ(f[3].kind, FaultKind::actuator_loss);
  EXPECT_EQ(f[3].joints, std::vector<int>{1});  // one number: one joint
  EXPECT_EQ(f[3].fraction, 0.5);
  EXPECT_EQ(f[3].start, 0.1);
  EXPECT_EQ(f[3].duration, 0.2);
  EXPECT_EQ(f[4].kind, FaultKind::sensor_hold);
  EXPECT_EQ(f[4].joints, (std::vector<int>{1, 2}));
  EXPECT_TRUE(std::isnan(f[4].value));
  EXPECT_EQ(f[5].kind, FaultKind::sensor_stuck);
  EXPECT_EQ(f[6].kind, FaultKind::sensor_missing);
  EXPECT_EQ(f[7].kind, FaultKind::late_sample);
  EXPECT_EQ(f[7].value, INFINITY);

  // they act in the run
  const RunResult r = sc.simulator.run(*sc.controllers[0].controller);
  EXPECT_EQ(r.status, RunStatus::ok);
  EXPECT_GT(r.faults_injected, 0);
  EXPECT_GT(r.input_not_finite, 0);
  EXPECT_TRUE(r.log.data.allFinite());
}

TEST_F(ScenarioFaults, SetEditsAFaultByIndex) {
  LoadOptions o;
  o.overrides = {"faults.1.probability=0.5", "faults.3.fraction=0.25"};
  Scenario sc = load(kFaults, o);
  EXPECT_EQ(sc.simulator.params().faults[1].probability, 0.5);
  EXPECT_EQ(sc.simulator.params().faults[3].fraction, 0.25);
}

TEST_F(ScenarioFaults, BadElementsNameTheFileTheLineAndTheKey) {
  auto expect = [](const std::string& message, const std::vector<std::string>& fragments) {
    for (const auto& f : fragments) EXPECT_NE(message.find(f), std::string::npos) << message;
  };
  expect(error(edit("kind: sensor_value", "kind: sensor_glitch")),
         {"scenario.yaml: line 13: faults[0].kind: expected sensor_value, sensor_hold, "
          "sensor_missing, sensor_stuck, actuator_loss or late_sample, got 'sensor_glitch'"});
  expect(error(edit("probability: 0.25", "probability: 0")),
         {"scenario.yaml: line 19: faults[1]: probability = 0 must be in (0, 1]"});
  expect(error(edit("probability: 0.25", "probability: 1.5")),
         {"line 19: faults[1]: probability = 1.5 must be in (0, 1]"});
  expect(error(edit("probability: 0.25", "probability: often")),
         {"line 19: faults[1].probability: expected a number"});
  expect(error(edit("fraction: 0.5", "fraction: 2")),
         {"line 25: faults[3]: fraction = 2 must be in [0, 1]"});
  expect(error(edit("joints: [2]", "joints: [3]")),
         {"line 14: faults[0]: joints[0] = 3 must be in [1, 2]"});
  expect(error(edit("joints: [2]", "joints: [1.5]")),
         {"line 14: faults[0].joints: expected joint numbers (whole numbers from 1), got 1.5"});
  expect(error(edit("duration: 0.2", "duration: -0.2")),
         {"line 27: faults[3]: duration = -0.2 must be >= 0"});
  expect(error(edit("kind: sensor_missing", "kind: sensor_missing\n    joints: [1]")),
         {"faults[6]: joints must be empty for sensor_missing"});
  expect(error(edit("kind: sensor_stuck", "kind: sensor_stuck\n    probability: 0.5")),
         {"faults[5]: probability = 0.5 must be 1 for sensor_stuck"});
  expect(error(edit("probability: 0.25", "probabilty: 0.25")),
         {"line 19: faults[1].probabilty: unknown key 'probabilty'"});
  expect(error(edit("  - kind: sensor_value\n    value: -.inf", "  - value: -.inf")),
         {"faults[2]: missing key 'kind'"});
  expect(error(edit("value: 1e30", "value: .nanx")), {"faults[1].value: expected a number"});
}

}  // namespace
}  // namespace robosmc::app
