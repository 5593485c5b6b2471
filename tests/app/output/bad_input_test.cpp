// Bad input to `robosmc run` (issue 19, "Bad input"): each case exits 2 with one message naming
// the file, the key (or the --set argument) and the rule or limit, and writes nothing. The base is
// scenarios/basics/planar2_pd_vs_computed_torque.yaml cut to 0.2 s (200 samples).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/output/run_scenario.hpp"
#include "app/papers/registry.hpp"
#include "app/scenario/exit_status.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

std::string base_scenario() {
  std::string s =
      test::read_file(ROBOSMC_SOURCE_DIR "/scenarios/basics/planar2_pd_vs_computed_torque.yaml");
  const std::string from = "duration: 4.0 ";
  EXPECT_NE(s.find(from), std::string::npos);
  return s.replace(s.find(from), from.size(), "duration: 0.2 ");
}

std::string edit(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

class BadInput : public ::testing::Test {
 protected:
  /// Runs `text` (as dir_/s.yaml) with the overrides into dir_/out; returns the exit status.
  int run(const std::string& text, std::vector<std::string> overrides = {},
          std::string out_dir = "") {
    std::ofstream(dir_ / "s.yaml") << text;
    RunOptions o;
    o.scenario = (dir_ / "s.yaml").string();
    o.out_dir = out_dir.empty() ? (dir_ / "out").string() : out_dir;
    o.overrides = std::move(overrides);
    o.quiet = true;
    std::ostringstream out, err;
    const int status = run_scenario(registry(), o, out, err);
    err_ = err.str();
    return status;
  }

  /// Exit 2, one line naming every fragment, none of `absent`, and nothing written: dir_ holds
  /// the scenario file alone.
  void expect_bad(const std::string& text, const std::vector<std::string>& overrides,
                  const std::vector<std::string>& fragments,
                  const std::vector<std::string>& absent = {}) {
    EXPECT_EQ(run(text, overrides), kExitBadInput) << err_;
    expect_message(fragments, absent);
  }

  void expect_message(const std::vector<std::string>& fragments,
                      const std::vector<std::string>& absent = {}) {
    for (const auto& f : fragments) EXPECT_NE(err_.find(f), std::string::npos) << f << "\n" << err_;
    for (const auto& a : absent) EXPECT_EQ(err_.find(a), std::string::npos) << a << "\n" << err_;
    EXPECT_EQ(std::count(err_.begin(), err_.end(), '\n'), 1) << "one message: " << err_;
    std::vector<std::string> written;
    for (const auto& e : fs::recursive_directory_iterator(dir_))
      if (e.path().filename() != "s.yaml") written.push_back(e.path().string());
    EXPECT_TRUE(written.empty()) << "nothing may be written on bad input: " << written.front();
  }

  test::ScratchDir scratch_{"bad_input"};
  const fs::path& dir_ = scratch_.path();
  const std::string base_ = base_scenario();
  std::string err_;
};

// ---- unbounded sizes: checked against a stated limit before anything is allocated or run ----

TEST_F(BadInput, ADelayOverItsLimit) {
  expect_bad(base_, {"actuation_delay=1000000000"},
             {"s.yaml: --set actuation_delay=1000000000: actuation_delay: 1000000000 samples",
              "over the limit of 100000 (limits.max_delay;", "--set limits.max_delay=N"});
  expect_bad(base_, {"sensors.delay=1000000000"},
             {"--set sensors.delay=1000000000: sensors.delay: 1000000000 samples",
              "limit of 100000 (limits.max_delay"});
}

TEST_F(BadInput, SamplesOverTheLimit) {
  expect_bad(base_, {"sample_time=1e-9", "substeps=1"},
             {"s.yaml: line 19: duration: duration 0.2 s / sample_time 1e-09 s = 200000000 "
              "samples per run, over the limit of 10000000 (limits.max_samples; raise it with the "
              "scenario key limits: {max_samples: N} or --set limits.max_samples=N)"});
  expect_bad(base_, {"duration=1e9"},
             {"--set duration=1e9", "= 1e+12 samples per run", "limits.max_samples"});
  // beyond what a run can count: the same limit, not an overflow into 0 samples
  expect_bad(base_, {"duration=1e16"}, {"1e+19 samples per run", "limits.max_samples"});
}

TEST_F(BadInput, IntegratorStepsOverTheLimit) {
  expect_bad(
      base_, {"substeps=1000000000"},
      {"--set substeps=1000000000: substeps: 200 samples × 1000000000 substeps = 200000000000 "
       "integrator steps per run, over the limit of 100000000 (limits.max_steps"});
}

TEST_F(BadInput, LoggedValuesOverTheLimit) {
  // pd logs t, 4 columns per joint and the 3 of the end effector's error: 12
  expect_bad(base_, {"limits.max_log_values=1000"},
             {"controller 'pd': 200 samples × 12 log columns = 2400 logged values per run, over "
              "the limit of 1000 (limits.max_log_values"});
}

TEST_F(BadInput, ALimitIsRaisedByTheScenarioAndMustBeAWholeNumberAboveZero) {
  // the same delay passes once the scenario raises the limit (the run writes its folder)
  ASSERT_EQ(run(base_ + "limits:\n  max_delay: 1000\n", {"actuation_delay=500"}), kExitOk) << err_;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json"));
  fs::remove_all(dir_ / "out");
  expect_bad(base_, {"limits.max_samples=0"},
             {"--set limits.max_samples=0: limits.max_samples: expected a whole number from 1 to"});
  expect_bad(base_ + "limits:\n  max_sample: 5\n", {}, {"limits", "unknown key 'max_sample'"});
}

TEST_F(BadInput, AFileThatNeverEndsOrIsTooLarge) {
  RunOptions o;
  o.scenario = "/dev/zero";
  o.out_dir = (dir_ / "out").string();
  std::ostringstream out, err;
  EXPECT_EQ(run_scenario(registry(), o, out, err), kExitBadInput);
  err_ = err.str();
  expect_message({"/dev/zero: the scenario file is larger than the limit of 4 MiB"});
  // a long list under an unknown key: refused by its size, before YAML reads it
  std::string big = base_ + "junk:\n";
  while (big.size() <= (std::size_t{4} << 20)) big += "  - 1.0\n";
  expect_bad(big, {}, {"s.yaml: the scenario file is larger than the limit of 4 MiB"});
}

// ---- silent nonsense ------------------------------------------------------------------------

TEST_F(BadInput, WholeNumbersDoNotWrapInto32Bits) {
  expect_bad(base_, {"substeps=4294967297"},
             {"--set substeps=4294967297: substeps: expected a whole number from 0 to "
              "2147483647, got 4294967297"});
  expect_bad(base_, {"actuation_delay=4294967296"}, {"actuation_delay", "got 4294967296"});
  expect_bad(base_, {"substeps=2147483648"}, {"got 2147483648"}, {"-2147483648"});
  expect_bad(edit(base_, "kp: [400.0, 200.0]", "kp: [400.0, 200.0]\n    nope: 1"), {},
             {"unknown key 'nope'"});  // (a controller key table still rejects unknown keys)
}

TEST_F(BadInput, ANegativeSettlingBand) {
  expect_bad(base_, {"metrics.settling_band=-0.001"},
             {"--set metrics.settling_band=-0.001: metrics: settling_band = -0.001 must be > 0"});
}

TEST_F(BadInput, AReferenceThatIsNotFiniteOrBeyondTheDivergenceBound) {
  // the quintic to 1e308 overflows its acceleration once it moves (t0 = 0.5 s)
  expect_bad(base_, {"trajectory.q1=1e308", "duration=4"},
             {"s.yaml: line 14: trajectory: qdddot[0] = inf is not finite at t = 0.5 s"});
  const std::string fast = edit(base_,
                                "  type: quintic\n  q1: [0.0, 1.5707963267948966]\n  t0: 0.5\n"
                                "  duration: 2.0\n",
                                "  type: sinusoid\n  amplitude: 0.1\n  omega: 1e300\n");
  expect_bad(fast, {}, {"trajectory: qddot[0] = ", "is not finite at t = 0 s"});
  // finite, but every run would diverge at once (no joint limits on this arm)
  expect_bad(base_, {"trajectory.q1=1e300", "duration=4"},
             {"trajectory: leaves the divergence bound (divergence.position): q[0] = ",
              "> q_max[0] = 1000"});
}

// ---- writes where it must not ----------------------------------------------------------------

TEST_F(BadInput, ANameThatIsNotAFolderName) {
  // the default folder out/<name>, from a working folder deep enough that ../../../../ stays
  // inside the scratch folder if the check were missing
  const fs::path deep = dir_ / "a" / "b" / "c" / "d";
  fs::create_directories(deep);
  const fs::path cwd = fs::current_path();
  fs::current_path(deep);
  std::ofstream(dir_ / "s.yaml") << edit(base_, "name: planar2_pd_vs_computed_torque",
                                         "name: ../../../../elsewhere/x");
  RunOptions o;
  o.scenario = (dir_ / "s.yaml").string();
  std::ostringstream out, err;
  const int status = run_scenario(registry(), o, out, err);
  fs::current_path(cwd);
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_NE(err.str().find("s.yaml: line 1: name: '../../../../elsewhere/x' must not contain '/'"),
            std::string::npos)
      << err.str();
  EXPECT_FALSE(fs::exists(dir_ / "a" / "elsewhere"));
  EXPECT_TRUE(fs::is_empty(deep));
  fs::remove_all(dir_ / "a");
  expect_bad(edit(base_, "name: planar2_pd_vs_computed_torque", "name: \"\""), {},
             {"line 1: name: must not be empty"});
  expect_bad(edit(base_, "name: planar2_pd_vs_computed_torque", "name: .."), {},
             {"name: '..' is not a name"});
}

TEST_F(BadInput, AnOutFolderRobosmcMayNotReplace) {
  // someone's folder (as `--out /` would be): refused before anything runs, left as it was
  fs::create_directory(dir_ / "mine");
  std::ofstream(dir_ / "mine" / "notes.txt") << "keep me\n";
  EXPECT_EQ(run(base_, {}, (dir_ / "mine").string()), kExitBadInput);
  EXPECT_NE(err_.find("mine: is not empty and was not written by robosmc"), std::string::npos)
      << err_;
  EXPECT_EQ(test::read_file(dir_ / "mine" / "notes.txt"), "keep me\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "mine"), {}), 1);
  fs::remove_all(dir_ / "mine");
  EXPECT_EQ(run(base_, {}, "/"), kExitBadInput);
  expect_message({"output folder /: is the root folder"});
  // a folder that cannot be created: exit 2 before simulating
  std::ofstream(dir_ / "file") << "";
  EXPECT_EQ(run(base_, {}, (dir_ / "file" / "out").string()), kExitBadInput);
  EXPECT_NE(err_.find("file/out: cannot create"), std::string::npos) << err_;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 2);  // s.yaml and file
}

TEST_F(BadInput, AnEarlierOutputIsReplacedWhole) {
  ASSERT_EQ(run(base_), kExitOk) << err_;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "pd_gravity.csv.zst"));
  RunOptions o;
  o.scenario = (dir_ / "s.yaml").string();
  o.out_dir = (dir_ / "out").string();
  o.controllers = {"pd"};
  o.quiet = true;
  std::ostringstream out, err;
  ASSERT_EQ(run_scenario(registry(), o, out, err), kExitOk) << err.str();
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir_ / "out"))
    files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{".robosmc", "pd.csv.zst", "scenario.yaml",
                                             "summary.json"}));  // no stale pd_gravity.csv.zst
}

// ---- half-written output ---------------------------------------------------------------------

TEST_F(BadInput, AFailureAfterSimulatingLeavesNothing) {
  std::ofstream(dir_ / "s.yaml") << base_;
  RunOptions o;
  o.scenario = (dir_ / "s.yaml").string();
  o.out_dir = (dir_ / "out").string();
  o.quiet = true;
  o.annotate = [](nlohmann::json&) { throw std::runtime_error("disk full"); };
  std::ostringstream out, err;
  EXPECT_EQ(run_scenario(registry(), o, out, err), kExitFailure);  // the CSVs were written
  err_ = err.str();
  expect_message({"disk full"});
}

TEST_F(BadInput, AControllerNameTooLongForAFileFailsAtLoad) {
  expect_bad(edit(base_, "  - name: pd\n", "  - name: " + std::string(300, 'p') + "\n"), {},
             {"line 25: controllers[0].name: 'pppppppppppppppppppp…' is 300 characters long, more "
              "than the limit of 100 (it names a file)"});
}

// Found by fuzz/campaign_fuzz: text that is not UTF-8 ran, then summary.json's writer threw (exit
// 1, a raw JSON library message, after simulating)
TEST_F(BadInput, TextThatIsNotUtf8FailsAtLoad) {
  expect_bad(edit(base_, "  - name: pd\n", "  - name: pd\xFF\n"), {},
             {"s.yaml: line 25, column 13: byte 0xFF is not UTF-8"});
  expect_bad(base_, {"description=caf\xE9"},
             {"s.yaml: --set argument 1: line 1, column 16: byte 0xE9 is not UTF-8"});
  expect_bad(base_ + "trajectory_note: \"a\x1B[31m\"\n", {},
             {"control character U+001B is not allowed in YAML text"});
}

// Found by fuzz/scenario_fuzz: a list as a map's key (`? [a, b] : 1`) threw yaml-cpp's
// BadConversion past the loader
TEST_F(BadInput, AKeyThatIsNotAWord) {
  expect_bad(base_ + "? [a, b]\n: 1\n", {}, {"a key must be a word, not a list or a map"});
}

// ---- messages that point at the right place --------------------------------------------------

TEST_F(BadInput, MessagesNameTheKeyTheUserWrote) {
  expect_bad(edit(base_, "q: [-1.5707963267948966, 0.0]", "q: [nan, 0]"), {},
             {"s.yaml: line 12: initial_state: q[0] = nan must be finite"}, {"trajectory"});
  expect_bad(base_ + "divergence:\n  position: 0\n", {}, {"divergence: position = 0 must be > 0"},
             {"runaway"});
  expect_bad(base_, {"controllers.pd.kd=fast"},
             {"s.yaml: --set controllers.pd.kd=fast: controllers[0].kd: expected a number"},
             {"line 1"});
  expect_bad(base_, {"sead=4"}, {"s.yaml: --set sead=4: sead: unknown key 'sead'"});
}

TEST_F(BadInput, AnIntegratorThePlantCannotUseNamesTheKeyAndTheRule) {
  const std::string line = "integrator: {type: dopri5}";
  expect_bad(base_, {"integrator.type=euler"}, {"integrator.type", "'euler'", "dopri5", "rk4"});
  expect_bad(base_, {"integrator.tolerance=0"},
             {"integrator", "tolerance = 0 must be in (0, 1e-3]"});
  expect_bad(base_, {"integrator.tolerance=0.1"}, {"tolerance = 0.1 must be in (0, 1e-3]"});
  expect_bad(edit(base_, line, "integrator: {type: rk4, tolerance: 1.0e-10}"), {},
             {"s.yaml: line 20", "rk4 takes no tolerance"});
  expect_bad(edit(base_, line, "integrator: {type: dopri5, tol: 1.0e-10}"), {},
             {"line 20", "unknown key 'tol'"});
  // a MuJoCo plant integrates with its model file's choice
  std::string panda =
      test::read_file(ROBOSMC_SOURCE_DIR "/scenarios/basics/panda_computed_torque_via_points.yaml");
  panda = edit(panda, "file: ../../robots/", "file: " ROBOSMC_SOURCE_DIR "/robots/");
  expect_bad(panda, {"integrator.type=dopri5"},
             {"integrator", "a MuJoCo plant steps with its model file's integrator"});
}

TEST_F(BadInput, TheIntegratorChosenIsTheOneRecordedInTheSummary) {
  ASSERT_EQ(run(base_), kExitOk) << err_;
  nlohmann::json s = nlohmann::json::parse(test::read_file(dir_ / "out" / "summary.json"));
  EXPECT_EQ(s["integrator"], "dopri5 (tolerance 1e-10)");
  for (const auto& r : s["runs"]) {  // at least one step per sample, six evaluations per step
    const nlohmann::json& c = r["integrator_counts"];
    EXPECT_GE(c["steps"].get<long>(), r["samples"].get<long>()) << r["controller"];
    EXPECT_GE(c["evaluations"].get<long>(), 6 * c["steps"].get<long>()) << r["controller"];
    EXPECT_EQ(c["forced"], 0);
  }
  const std::string rk4 =
      edit(base_, "integrator: {type: dopri5}", "integrator: {type: rk4}\nsubsteps: 10");
  ASSERT_EQ(run(rk4), kExitOk) << err_;
  s = nlohmann::json::parse(test::read_file(dir_ / "out" / "summary.json"));
  EXPECT_EQ(s["integrator"], "rk4");
  EXPECT_FALSE(s["runs"][0].contains("integrator_counts"));
}

}  // namespace
}  // namespace robosmc::app
