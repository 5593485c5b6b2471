// Replay files (docs/replay.md): `robosmc run --record` writes one per controller; replaying it
// reproduces every command bit for bit (pd, the fractional ffotsmc_spo with its memory,
// galicki_tsm, issosm, under sensor noise and a fault); --set changes the commands and says by
// how much; --out writes the CSV; every kind of bad file is refused with exit 2 and a message
// naming the file and what is wrong.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/output/replay.hpp"
#include "app/output/run_scenario.hpp"
#include "app/papers/registry.hpp"
#include "app/scenario/limits.hpp"
#include "support/scratch_dir.hpp"
#include "support/float_build.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

// a noisy two-link arm with a missing sample: every replayed controller sees noise and a late one
const char* kScenario = R"(name: replayed
plant:
  type: planar_arm
  lengths: [1.0, 0.8]
  masses: [2.0, 1.5]
  torque_limit: [150, 60]
initial_state:
  q: [-0.2, 0.1]
trajectory:
  type: quintic
  q1: [0.3, -0.2]
  duration: 0.2
sample_time: 0.001
duration: 0.25
sensors:
  position_noise_std: 1.0e-4
  velocity_noise_std: 1.0e-3
faults:
  - {kind: sensor_missing, start: 0.1}
controllers:
  - name: pd
    type: pd
    kp: [400, 200]
    kd: 20
  - name: spo
    type: ffotsmc_spo
  - name: tsm
    type: galicki_tsm
  - name: issosm
    type: issosm
)";

class Replay : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_ / "s.yaml") << kScenario;
    RunOptions o;
    o.scenario = (dir_ / "s.yaml").string();
    o.out_dir = (dir_ / "out").string();
    o.quiet = true;
    o.record = true;
    std::ostringstream out, err;
    ASSERT_EQ(run_scenario(registry(), o, out, err), 0) << err.str();
  }
  std::string file(const std::string& controller) const {
    return (dir_ / "out" / (controller + ".replay")).string();
  }
  int replay(ReplayOptions o) {
    std::ostringstream out, err;
    const int status = run_replay(registry(), o, out, err);
    out_ = out.str();
    err_ = err.str();
    return status;
  }
  std::string bytes(const std::string& controller) const {
    std::ifstream in(file(controller), std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  // `content` as a replay file; run_replay's exit status
  int replay_bytes(const std::string& content) {
    const std::string path = (dir_ / "bad.replay").string();
    std::ofstream(path, std::ios::binary) << content;
    return replay({path, "", {}, ""});
  }
  void expect_bad(const std::string& content, const std::string& fragment) {
    EXPECT_EQ(replay_bytes(content), 2) << out_;
    EXPECT_NE(err_.find((dir_ / "bad.replay").string() + ": "), std::string::npos) << err_;
    EXPECT_NE(err_.find(fragment), std::string::npos) << err_;
    EXPECT_EQ(std::count(err_.begin(), err_.end(), '\n'), 1) << err_;
  }

  test::ScratchDir scratch_{"replay"};
  const fs::path& dir_ = scratch_.path();
  std::string out_, err_;
};

TEST_F(Replay, EveryControllerIsReproducedBitForBit) {
  std::ifstream in(dir_ / "out" / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  for (const char* c : {"pd", "spo", "tsm", "issosm"}) {
    SCOPED_TRACE(c);
    const ReplayFile f = ReplayFile::read(file(c));
    EXPECT_EQ(f.header().controller, c);
    EXPECT_EQ(f.header().dof, 2u);
    EXPECT_EQ(f.samples(), 249u);  // 250 samples, one missing: no update there
    EXPECT_EQ(f.header().scenario_text, kScenario);
    EXPECT_EQ(fs::file_size(file(c)), 8 + 4 + 4 + encode_replay_header(f.header()).size() + 8 +
                                          249 * replay_sample_bytes(2));
    const ReplayComparison cmp = replay_controller(registry(), f, {file(c), "", {}, ""});
    EXPECT_EQ(cmp.samples, 249u);
    EXPECT_EQ(cmp.differing, 0u);
    EXPECT_EQ(replay({file(c), "", {}, ""}), 0) << err_;
    EXPECT_NE(out_.find("reproduced bit for bit"), std::string::npos) << out_;
  }
  for (const auto& r : summary["runs"])
    EXPECT_EQ(r["replay"], r["controller"].get<std::string>() + ".replay");
  // the recorded statuses include the late sample after the missing one
  const ReplayFile f = ReplayFile::read(file("pd"));
  ReplaySample s = f.make_sample();
  f.sample(100, s);
  EXPECT_DOUBLE_EQ(s.t, 0.101);
  EXPECT_EQ(s.status, Status::late_sample);
}

TEST_F(Replay, ChangedParametersChangeTheCommandsAndTheCsvShowsThem) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the change of the command is checked against 400 e in double to 1e-9 relative");
  EXPECT_EQ(replay({file("pd"), "", {"controllers.pd.kp=[800,200]"}, ""}), 1) << err_;
  EXPECT_NE(out_.find("of 249 samples differ, the first is sample 0"), std::string::npos) << out_;
  const ReplayFile f = ReplayFile::read(file("pd"));
  const ReplayComparison cmp =
      replay_controller(registry(), f, {file("pd"), "", {"controllers.pd.kp=[800,200]"}, ""});
  // only joint 1's gain changed: Δτ_1 = 400 e_1 at every sample
  ReplaySample s = f.make_sample();
  double max_diff = 0.0;
  for (std::uint64_t k = 0; k < f.samples(); ++k) {
    f.sample(k, s);
    max_diff = std::max(max_diff, std::abs(400.0 * (s.reference.q[0] - s.measured.q[0])));
  }
  EXPECT_NEAR(cmp.max_abs_difference, max_diff, 1e-9 * max_diff);
  EXPECT_GT(cmp.differing, 200u);
  // another controller of the scenario fed pd's inputs
  EXPECT_EQ(replay({file("pd"), "tsm", {}, ""}), 1);
  // the CSV: one row per sample, recorded and replayed tau side by side
  ASSERT_EQ(replay({file("pd"), "", {"controllers.pd.kp=[800,200]"}, (dir_ / "csv").string()}),
            1);
  std::ifstream csv(dir_ / "csv" / "replay_pd.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "t,tau_recorded_1,tau_replayed_1,tau_recorded_2,tau_replayed_2,status_recorded,"
            "status_replayed");
  long rows = 0;
  while (std::getline(csv, row)) ++rows;
  EXPECT_EQ(rows, 249);
  // a bad --set is bad input
  EXPECT_EQ(replay({file("pd"), "", {"controllers.pd.kp=[-1,1]"}, ""}), 2);
  EXPECT_NE(err_.find("kp"), std::string::npos) << err_;
}

TEST_F(Replay, ARecordingTooLargeToReadBackIsRefusedBeforeTheRun) {
  Scenario sc = load_scenario((dir_ / "s.yaml").string(), registry(), {{}, {"pd"}});
  ReplayRecorder recorder(replay_header(sc, "pd"));
  try {
    recorder.begin(*sc.controllers.front().controller, 9'000'000);  // 121 B each: 1.09 GB
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("over the replay files' limit of 1 GiB"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(Replay, BadFilesExitTwoNamingTheFileAndTheFault) {
  const std::string good = bytes("pd");
  auto patched = [&good](std::size_t at, std::uint32_t v) {
    std::string b = good;
    std::memcpy(b.data() + at, &v, 4);
    return b;
  };
  expect_bad("", "truncated: the magic number needs 8 bytes");
  expect_bad("RSMCRPX" + good.substr(7), "not a robosmc replay file");
  expect_bad(patched(8, 7), "version 7 is not supported (this robosmc reads 1)");
  expect_bad(patched(12, 0x04030201), "written on a machine of the other byte order");
  expect_bad(patched(16, 5000), "the scenario path = 5000 is over the limit of 4096");
  expect_bad(patched(16, 4000).substr(0, 100),
             "truncated: the scenario path needs 4000 bytes at byte 20, the file has 80 more");
  expect_bad(good.substr(0, 40), "truncated");
  expect_bad(good.substr(0, good.size() - 1), "(truncated)");
  expect_bad(good + "x", "the header states 249 samples");
  std::string bad_status = good;
  bad_status.back() = static_cast<char>(200);
  expect_bad(bad_status, "sample 248: status byte 200 is not a status");

  // a header written with sizes beyond the limits, or implying more bytes than there are
  ReplayHeader h = ReplayFile::read(file("pd")).header();
  auto file_of = [](const ReplayHeader& header, std::uint64_t samples, const std::string& body) {
    std::string b(kReplayMagic, sizeof kReplayMagic);
    b.append(reinterpret_cast<const char*>(&kReplayVersion), 4);
    b.append(reinterpret_cast<const char*>(&kReplayEndianness), 4);
    b += encode_replay_header(header);
    b.append(reinterpret_cast<const char*>(&samples), 8);
    return b + body;
  };
  expect_bad(file_of(h, 1u << 20, ""), "the header states 1048576 samples");
  expect_bad(file_of(h, std::uint64_t{1} << 62, ""), "(truncated)");
  ReplayHeader wide = h;
  wide.dof = 5000;
  expect_bad(file_of(wide, 0, ""), "dof = 5000 is over the limit of 1000");
  wide.dof = 0;
  expect_bad(file_of(wide, 0, ""), "dof = 0");
  ReplayHeader many = h;
  many.overrides.assign(2000, "a=1");
  expect_bad(file_of(many, 0, ""), "the override count = 2000 is over the limit of 1024");
  ReplayHeader long_text = h;
  long_text.scenario_text.assign(kMaxInputBytes + 1, 'x');
  expect_bad(file_of(long_text, 0, ""), "the scenario text = 4194305 is over the limit");
  // a valid file whose scenario no longer loads
  ReplayHeader broken = h;
  broken.scenario_text = "name: x\n";
  expect_bad(file_of(broken, 0, ""), "plant");
  EXPECT_EQ(replay({(dir_ / "missing.replay").string(), "", {}, ""}), 2);
  EXPECT_NE(err_.find("missing.replay: cannot open the replay file"), std::string::npos) << err_;
}

}  // namespace
}  // namespace robosmc::app
