// `robosmc run` and scenario files: the command-line contract's outputs and its error rules
// (exit 2, one message naming file, key, line and what was expected, nothing half-written).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/commands.hpp"
#include "app/output/run_scenario.hpp"
#include "app/output/timeseries.hpp"
#include "app/papers/registry.hpp"
#include "app/scenario/scenario.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

const char* kGood = R"(name: tiny
description: a two-link arm, PD and computed torque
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
  duration: 1.0
sample_time: 0.001
duration: 1.2
seed: 3
controllers:
  - name: pd
    type: pd
    kp: [400, 200]
    kd: 20
  - name: ct
    type: computed_torque
)";

class RunCommand : public ::testing::Test {
 protected:
  std::string write(const std::string& text, const std::string& name = "scenario.yaml") {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  /// Runs and returns the exit status; `err_` holds the message.
  int run(const std::string& text, std::vector<std::string> overrides = {}) {
    RunOptions o;
    o.scenario = write(text);
    o.out_dir = (dir_ / "out").string();
    o.overrides = std::move(overrides);
    std::ostringstream out, err;
    const int status = run_scenario(registry(), o, out, err);
    out_ = out.str();
    err_ = err.str();
    return status;
  }

  /// Replaces the first occurrence of `from` in the good scenario.
  static std::string edit(const std::string& from, const std::string& to) {
    std::string s = kGood;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  }

  void expect_bad(const std::string& text, const std::vector<std::string>& fragments) {
    EXPECT_EQ(run(text), kExitBadInput) << out_;
    for (const auto& f : fragments) EXPECT_NE(err_.find(f), std::string::npos) << err_;
    EXPECT_EQ(std::count(err_.begin(), err_.end(), '\n'), 1) << "one message: " << err_;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << "nothing may be written on bad input";
  }

  test::ScratchDir scratch_{"run_test"};
  const fs::path& dir_ = scratch_.path();
  std::string out_, err_;
};

TEST_F(RunCommand, WritesTheSummaryAndOneCsvPerRun) {
  ASSERT_EQ(run(kGood), kExitOk) << err_;
  std::ifstream in(dir_ / "out" / "summary.json");
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["scenario"], "tiny");
  EXPECT_EQ(s["plant"], "planar_arm(2)");
  EXPECT_EQ(s["dof"], 2);
  EXPECT_EQ(s["sample_time"], 0.001);
  EXPECT_EQ(s["duration"], 1.2);
  const auto& m = s["manifest"];
  for (const char* key : {"version", "commit", "scenario_sha256", "compiler", "build_type", "mujoco"})
    EXPECT_TRUE(m[key].is_string() && !m[key].get<std::string>().empty()) << key;
  EXPECT_EQ(m["seed"], 3);
  EXPECT_EQ(m["scenario_sha256"], sha256_hex(kGood));
  ASSERT_EQ(s["runs"].size(), 2u);
  for (const auto& r : s["runs"]) {
    EXPECT_EQ(r["status"], "ok");
    const auto& mt = r["metrics"];
    for (const char* key : {"mae", "max_abs", "final_abs", "settling_time", "chattering"})
      EXPECT_EQ(mt[key].size(), 2u) << key;
    EXPECT_TRUE(mt["rms_norm"].is_number());
    EXPECT_TRUE(mt["control_energy"].is_number());
    EXPECT_EQ(mt["mae_task"].size(), 3u);
    EXPECT_EQ(r["timeseries"], r["controller"].get<std::string>() + ".csv.zst");
    const Timeseries ts =
        read_timeseries((dir_ / "out" / r["timeseries"].get<std::string>()).string());
    const std::vector<std::string> first(ts.columns.begin(), ts.columns.begin() + 9);
    EXPECT_EQ(first, (std::vector<std::string>{"t", "q_1", "qd_1", "e_1", "tau_1", "q_2", "qd_2",
                                               "e_2", "tau_2"}));
    EXPECT_EQ(ts.rows(), 1200u);  // 1 kHz: every sample is within the default 2 kHz
  }
  // computed torque on the exact model tracks far better than PD
  EXPECT_LT(s["runs"][1]["metrics"]["rms_norm"].get<double>(),
            0.1 * s["runs"][0]["metrics"]["rms_norm"].get<double>());
  EXPECT_NE(out_.find("ct "), std::string::npos);
  // no temporary files left behind
  for (const auto& e : fs::directory_iterator(dir_ / "out"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos);
}

TEST_F(RunCommand, SameSeedSameRun) {
  const std::string noisy = edit("seed: 3", "seed: 3\nsensors:\n  position_noise_std: 0.001");
  ASSERT_EQ(run(noisy), kExitOk) << err_;
  const std::string first = test::read_file(dir_ / "out" / "pd.csv.zst");
  ASSERT_EQ(run(noisy), kExitOk);
  const std::string second = test::read_file(dir_ / "out" / "pd.csv.zst");
  EXPECT_GT(first.size(), 1000u);  // a time series, not an empty or missing file
  EXPECT_EQ(first, second);
}

TEST_F(RunCommand, OverridesAndControllerSelection) {
  ASSERT_EQ(run(kGood, {"controllers.pd.kp=[50,25]", "duration=0.3", "seed=9"}), kExitOk) << err_;
  std::ifstream in(dir_ / "out" / "summary.json");
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["duration"], 0.3);
  EXPECT_EQ(s["manifest"]["seed"], 9);
  EXPECT_EQ(s["manifest"]["overrides"].size(), 3u);
  // the gain override acted: PD at kp = (50, 25) tracks worse than at the file's (400, 200)
  // (measured 0.117 vs 0.079 rad: the first 0.3 s are mostly the initial error's transient)
  ASSERT_EQ(s["runs"][0]["controller"], "pd");
  const double soft = s["runs"][0]["metrics"]["rms_norm"].get<double>();
  ASSERT_EQ(run(kGood, {"duration=0.3", "seed=9"}), kExitOk) << err_;
  std::ifstream again(dir_ / "out" / "summary.json");
  const auto file_gains = nlohmann::json::parse(again);
  EXPECT_GT(soft, 1.2 * file_gains["runs"][0]["metrics"]["rms_norm"].get<double>());

  RunOptions o;
  o.scenario = write(kGood);
  o.out_dir = (dir_ / "sel").string();
  o.controllers = {"ct"};
  std::ostringstream out, err;
  ASSERT_EQ(run_scenario(registry(), o, out, err), kExitOk);
  std::ifstream sel(dir_ / "sel" / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(sel)["runs"].size(), 1u);
  o.controllers = {"nope"};
  EXPECT_EQ(run_scenario(registry(), o, out, err), kExitBadInput);
  EXPECT_NE(err.str().find("--controller nope"), std::string::npos);
}

// log_rate thins the time series only: the metrics are the full-rate run's, bit for bit
TEST_F(RunCommand, TheLogRateThinsTheTimeSeriesNotTheMetrics) {
  ASSERT_EQ(run(kGood, {"log_rate=full"}), kExitOk) << err_;
  const auto full = nlohmann::json::parse(test::read_file(dir_ / "out" / "summary.json"));
  EXPECT_EQ(full["log"], nlohmann::json({{"rate", 1000.0}, {"stride", 1}, {"format", "csv.zst"}}));
  const Timeseries every = read_timeseries((dir_ / "out" / "pd.csv.zst").string());
  ASSERT_EQ(every.rows(), 1200u);

  ASSERT_EQ(run(kGood, {"log_rate=300", "log_format=csv"}), kExitOk) << err_;
  const auto thin = nlohmann::json::parse(test::read_file(dir_ / "out" / "summary.json"));
  // 300 Hz of 1 kHz: every 4th sample (250 Hz), the highest rate not above 300 Hz
  EXPECT_EQ(thin["log"], nlohmann::json({{"rate", 250.0}, {"stride", 4}, {"format", "csv"}}));
  EXPECT_EQ(thin["runs"][0]["timeseries"], "pd.csv");
  EXPECT_FALSE(fs::exists(dir_ / "out" / "pd.csv.zst"));  // the folder is replaced whole
  EXPECT_EQ(thin["runs"][0]["samples"], 1200);
  for (std::size_t r = 0; r < 2; ++r)
    EXPECT_EQ(thin["runs"][r]["metrics"], full["runs"][r]["metrics"]) << r;
  const Timeseries rows = read_timeseries((dir_ / "out" / "pd.csv").string());
  ASSERT_EQ(rows.rows(), 301u);  // samples 0, 4, …, 1196 and the last, 1199
  for (std::size_t j = 0; j < rows.columns.size(); ++j) {
    for (std::size_t k = 0; k < 300; ++k)
      ASSERT_EQ(rows.values[j][k], every.values[j][4 * k]) << k << " " << rows.columns[j];
    EXPECT_EQ(rows.values[j][300], every.values[j][1199]) << rows.columns[j];
  }
}

// `robosmc run … --log full --log csv` wins over the scenario's own log_rate and log_format
TEST_F(RunCommand, TheLogOptionOverridesTheScenario) {
  const std::string file = write(edit("seed: 3", "seed: 3\nlog_rate: 10\nlog_format: csv.zst"));
  CLI::App cli;
  int exit_code = -1;
  add_run_command(cli, exit_code);
  const std::string out = (dir_ / "out").string();
  const std::vector<std::string> args = {"robosmc", "run", file, "--log", "full",
                                         "--log", "csv", "--out", out};
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  testing::internal::CaptureStdout();
  cli.parse(static_cast<int>(argv.size()), argv.data());
  testing::internal::GetCapturedStdout();
  ASSERT_EQ(exit_code, kExitOk);
  const auto s = nlohmann::json::parse(test::read_file(dir_ / "out" / "summary.json"));
  EXPECT_EQ(s["log"], nlohmann::json({{"rate", 1000.0}, {"stride", 1}, {"format", "csv"}}));
  EXPECT_EQ(s["manifest"]["overrides"],
            nlohmann::json({"log_rate=full", "log_format=csv"}));  // recorded as --set's are
  EXPECT_EQ(read_timeseries((dir_ / "out" / "pd.csv").string()).rows(), 1200u);
}

TEST_F(RunCommand, BadLogRateOrFormat) {
  expect_bad(edit("seed: 3", "seed: 3\nlog_rate: 0"),
             {"scenario.yaml", "log_rate", "expected a rate in Hz > 0, or full (every sample), got 0"});
  expect_bad(edit("seed: 3", "seed: 3\nlog_rate: -5"), {"log_rate", "got -5"});
  expect_bad(edit("seed: 3", "seed: 3\nlog_rate: .inf"), {"log_rate", "got inf"});
  expect_bad(edit("seed: 3", "seed: 3\nlog_rate: fast"),
             {"log_rate", "expected a rate in Hz > 0, or full (every sample), got 'fast'"});
  expect_bad(edit("seed: 3", "seed: 3\nlog_rate: [1, 2]"), {"log_rate", "got a list or a map"});
  expect_bad(edit("seed: 3", "seed: 3\nlog_format: parquet"), {"log_format", "parquet", "csv.zst", "csv"});
}

TEST_F(RunCommand, BadOverride) {
  EXPECT_EQ(run(kGood, {"controllers.nobody.kp=1"}), kExitBadInput);
  EXPECT_NE(err_.find("no element 'nobody'"), std::string::npos) << err_;
  EXPECT_EQ(run(kGood, {"no_equals_sign"}), kExitBadInput);
}

TEST_F(RunCommand, MissingKey) {
  expect_bad(edit("sample_time: 0.001\n", ""), {"scenario.yaml", "missing key 'sample_time'"});
}

TEST_F(RunCommand, WrongType) {
  expect_bad(edit("kd: 20", "kd: fast"), {"scenario.yaml", "line 23", "controllers[0].kd",
                                          "expected a number or a list of numbers"});
  expect_bad(edit("masses: [2.0, 1.5]", "masses: [2.0, heavy]"),
             {"line 6", "plant.masses", "element 1 is not a number"});
}

TEST_F(RunCommand, WrongLength) {
  expect_bad(edit("kp: [400, 200]", "kp: [400, 200, 100]"),
             {"controllers[0].kp", "expected 2 values (one per joint) or one number, got 3"});
}

TEST_F(RunCommand, ZeroOrNegativeSampleTime) {
  expect_bad(edit("sample_time: 0.001", "sample_time: 0"), {"sample_time = 0 must be > 0"});
  expect_bad(edit("sample_time: 0.001", "sample_time: -0.001"), {"sample_time = -0.001 must be > 0"});
}

TEST_F(RunCommand, InvalidGain) {
  expect_bad(edit("kd: 20", "kd: -1"), {"scenario.yaml", "line 23", "controllers[0]",
                                        "kd[0] = -1 must be >= 0"});
}

TEST_F(RunCommand, UnknownControllerPlantAndKey) {
  expect_bad(edit("type: computed_torque", "type: magic"),
             {"controllers[1].type", "unknown controller 'magic'", "known: zero_torque, pd"});
  expect_bad(edit("type: planar_arm", "type: hovercraft"), {"plant.type", "unknown plant 'hovercraft'"});
  expect_bad(edit("kd: 20", "kd: 20\n    kpp: 3"), {"controllers[0]", "unknown key 'kpp'"});
  expect_bad(edit("seed: 3", "seed: 3\nsead: 4"), {"unknown key 'sead'"});
}

TEST_F(RunCommand, UnknownPreset) {
  std::string text = test::read_file(ROBOSMC_SOURCE_DIR "/scenarios/wang2020/siso_axis.yaml");
  const std::string from = "preset: SMCSPO,";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "preset: PID,");
  expect_bad(text, {"scenario.yaml", "line 26", "controllers[0]",
                    "preset = 'PID' must be one of SMCSPO, TSMCSPO, FOSMCSPO"});
}

TEST_F(RunCommand, ModelFileMissingOrUnparsable) {
  const std::string mujoco = edit(
      "  type: planar_arm\n  lengths: [1.0, 0.8]\n  masses: [2.0, 1.5]\n  torque_limit: [150, 60]\n"
      "  q_min: [-3, -3]\n  q_max: [3, 3]\n",
      "  type: mujoco\n  file: robot.xml\n");
  expect_bad(mujoco, {"plant.file", "robot.xml"});
  write("<mujoco><worldbody><body", "robot.xml");
  expect_bad(mujoco, {"plant.file", "robot.xml"});
}

TEST_F(RunCommand, TrajectoryOutsideTheJointLimits) {
  expect_bad(edit("q1: [0.0, 1.0]", "q1: [0.0, 3.5]"), {"trajectory", "joint limits", "q[1] = 3.0", "> q_max[1] = 3"});
}

TEST_F(RunCommand, NotYaml) {
  expect_bad("name: [unclosed\n", {"scenario.yaml", "not valid YAML"});
  RunOptions o;
  o.scenario = (dir_ / "absent.yaml").string();
  std::ostringstream out, err;
  EXPECT_EQ(run_scenario(registry(), o, out, err), kExitBadInput);
  EXPECT_NE(err.str().find("absent.yaml: cannot open"), std::string::npos);
}

TEST_F(RunCommand, ADivergingControllerDoesNotStopTheOthers) {
  // a PD with an absurd gain at a coarse step diverges; computed torque still runs
  const std::string text = edit("kp: [400, 200]", "kp: 1e7") + "divergence:\n  velocity: 1e3\n";
  std::string s = text;
  s.replace(s.find("torque_limit: [150, 60]"), 23, "torque_limit: [1e12, 1e12]");
  ASSERT_EQ(run(s), kExitOk) << err_;
  std::ifstream in(dir_ / "out" / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["runs"][0]["status"], "diverged");
  EXPECT_EQ(j["runs"][1]["status"], "ok");
}

TEST(BundledScenarios, AllLoad) {
  // every scenario shipped with robosmc parses and builds (running them is scripts/run.sh's job);
  // scenarios/campaigns/ holds campaign files and scenarios/tuning/ objective files, not scenarios
  // (tests/app/papers/reproduce_ensemble_test.cpp)
  int count = 0;
  for (const auto& e : fs::recursive_directory_iterator(ROBOSMC_SOURCE_DIR "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    if (e.path().parent_path().filename() == "campaigns") continue;  // campaign_file_test's
    if (e.path().parent_path().filename() == "tuning") continue;     // objective files: tuner_test's
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(load_scenario(e.path().string(), registry()));
    ++count;
  }
  EXPECT_GE(count, 2);
}

}  // namespace
}  // namespace robosmc::app
