// robosmc realtime's loop: the timed thread and the simulated robot's plant thread handing the
// state and the torque over through their mailboxes give, in lockstep, the same run as a
// synchronous loop bit for bit; the command's bad input exits 2 with nothing written (that a
// cycle allocates nothing: control_cycle_alloc_test.cpp, outside the TSan pass). No test asserts a speed (the command measures them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <functional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/papers/registry.hpp"
#include "app/realtime/realtime_loop.hpp"
#include "app/realtime/run_realtime.hpp"
#include "app/realtime/simulated_robot.hpp"
#include "app/scenario/exit_status.hpp"
#include "app/scenario/scenario.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

const std::string kPlanar2 =
    ROBOSMC_SOURCE_DIR "/scenarios/basics/planar2_pd_vs_computed_torque.yaml";

// the swing-up from t = 0 (the scenario holds the start, exactly, until 0.5 s)
const std::vector<std::string> kMoveAtOnce = {"trajectory.t0=0"};

Scenario load(const std::string& controller) {
  return load_scenario(kPlanar2, registry(), {kMoveAtOnce, {controller}});
}

class NoExternalInput final : public ExternalInput {
 public:
  void evaluate(double, const JointState&, Eigen::Ref<Vector>,
                Eigen::Ref<Vector>) const noexcept override {}
};

bool same_bits(const Vector& a, const Vector& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

TEST(RealtimeLoop, LockstepRunEqualsASynchronousLoopBitForBit) {
  constexpr long kCycles = 300;  // 0.3 s at the scenario's 1 kHz
  // the timed loop over the simulated robot, waiting for each state
  Scenario timed = load("computed_torque");
  const double h = timed.simulator.params().sample_time;
  SimulatedRobot robot(timed.simulator.plant(), timed.simulator.initial_state(), h, true);
  ControlCycle cycle(robot, *timed.controllers.front().controller, timed.simulator.trajectory());
  RealtimeSettings settings;
  settings.cycles = kCycles;
  settings.sample_time = h;
  settings.request_fifo = false;
  settings.request_lock = false;
  std::ostringstream warnings;
  robot.start();
  const RealtimeRecord record = run_realtime_loop(cycle, settings, warnings);
  robot.stop();
  EXPECT_EQ(warnings.str(), "");  // nothing was requested, nothing refused
  EXPECT_EQ(record.update_ns.size(), static_cast<std::size_t>(kCycles));
  EXPECT_EQ(record.wake_latency_ns.size(), static_cast<std::size_t>(kCycles));
  EXPECT_EQ(record.period_error_ns.size(), static_cast<std::size_t>(kCycles - 1));
  EXPECT_FALSE(record.fifo);
  EXPECT_EQ(record.fifo_refusal, "not requested");
  for (const auto latency : record.wake_latency_ns) EXPECT_GE(latency, 0);  // never before
  EXPECT_EQ(cycle.cycles(), kCycles);
  EXPECT_EQ(cycle.stale_states(), 0);
  EXPECT_EQ(robot.skipped_torques(), 0);
  EXPECT_GE(robot.steps(), kCycles - 1);

  // the same controller, plant and reference, one sample after the other on this thread
  Scenario direct = load("computed_torque");
  Plant& plant = direct.simulator.plant();
  Controller& controller = *direct.controllers.front().controller;
  const JointState& x0 = direct.simulator.initial_state();
  const Vector& tau_max = plant.model().torque_limit();
  plant.reset(x0);
  controller.reset(x0, 0.0);
  const Eigen::Index n = x0.dof();
  JointState x(n);
  Reference r(n);
  Vector tau(n), applied(n);
  double error_sq_sum = 0.0;
  const NoExternalInput none;
  for (long k = 0; k < kCycles; ++k) {
    const double t = static_cast<double>(k) * h;
    x = plant.state();
    direct.simulator.trajectory().evaluate(t, r);
    ASSERT_EQ(controller.update({t, x, r}, tau), Status::ok);
    error_sq_sum += (r.q - x.q).squaredNorm();
    applied = tau.cwiseMax(-tau_max).cwiseMin(tau_max);
    plant.advance(t, applied, none);
  }
  EXPECT_TRUE(same_bits(cycle.command(), tau))
      << cycle.command().transpose() << " vs " << tau.transpose();
  EXPECT_EQ(cycle.error_rms(), std::sqrt(error_sq_sum / kCycles));
  EXPECT_GT(cycle.error_rms(), 0.0);  // the arm moved off its reference at all: a real run
  EXPECT_EQ(cycle.worst_status(), Status::ok);
}

TEST(RealtimeLoop, ARefusedSchedFifoFallsBackWithOneWarning) {
  Scenario sc = load("pd");
  const double h = sc.simulator.params().sample_time;
  SimulatedRobot robot(sc.simulator.plant(), sc.simulator.initial_state(), h, true);
  ControlCycle cycle(robot, *sc.controllers.front().controller, sc.simulator.trajectory());
  RealtimeSettings settings;
  settings.cycles = 20;
  settings.sample_time = h;
  settings.request_fifo = true;
  settings.fifo_priority = 0;  // outside SCHED_FIFO's 1..99: refused for root and user alike
  settings.request_lock = false;
  std::ostringstream warnings;
  robot.start();
  const RealtimeRecord record = run_realtime_loop(cycle, settings, warnings);
  robot.stop();
  EXPECT_FALSE(record.fifo);
  EXPECT_FALSE(record.fifo_refusal.empty());
  const std::string text = warnings.str();
  EXPECT_EQ(text.rfind("robosmc: warning: SCHED_FIFO priority 0 refused (" + record.fifo_refusal +
                           "): the controller thread runs at normal priority\n",
                       0),
            0u)
      << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
  EXPECT_EQ(cycle.cycles(), 20);  // and the loop ran on without it
}

TEST(RealtimeLoop, ControlCycleRefusesMismatchedJoints) {
  Scenario planar = load("pd");
  SimulatedRobot robot(planar.simulator.plant(), planar.simulator.initial_state(), 1e-3);
  ConstantParams three;
  three.q = Vector::Zero(3);
  const ConstantTrajectory wrong(three);
  EXPECT_THROW(ControlCycle(robot, *planar.controllers.front().controller, wrong),
               std::invalid_argument);
}

// ---- the command ---------------------------------------------------------------------------

struct Outcome {
  int status;
  std::string out, err;
};

Outcome run(const RealtimeOptions& options) {
  std::ostringstream out, err;
  const int status = run_realtime(registry(), options, out, err);
  return {status, out.str(), err.str()};
}

RealtimeOptions options_into(const std::filesystem::path& dir) {
  RealtimeOptions o;
  o.scenario = kPlanar2;
  o.out_dir = dir.string();
  o.cycles = 50;
  o.overrides = kMoveAtOnce;
  o.request_fifo = false;
  o.request_lock = false;
  return o;
}

TEST(RunRealtime, WritesTheFiguresToSummaryJson) {
  test::ScratchDir scratch("realtime");
  RealtimeOptions o = options_into(scratch / "rt");
  o.controller = "pd_gravity";
  const Outcome r = run(o);
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_NE(r.out.find("controller pd_gravity (pd), 50 cycles at 1000 Hz"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("deadline misses: "), std::string::npos);
  const auto summary = nlohmann::json::parse(test::read_file(scratch / "rt" / "summary.json"));
  const auto& rt = summary.at("realtime");
  EXPECT_EQ(rt.at("controller"), "pd_gravity");
  EXPECT_EQ(rt.at("cycles"), 50);
  EXPECT_EQ(rt.at("rate_hz"), 1000.0);
  EXPECT_EQ(rt.at("update_ns").at("count"), 50);
  EXPECT_EQ(rt.at("wake_latency_ns").at("count"), 50);
  EXPECT_EQ(rt.at("period_error_abs_ns").at("count"), 49);
  EXPECT_EQ(rt.at("sched_fifo"), false);
  EXPECT_EQ(rt.at("mlockall"), false);
  // the controller's guard counts: the loop's sample times advance by h, so no time guard fires
  ASSERT_TRUE(rt.at("guards").is_object());
  for (const char* guard : {"sample_time_repeated", "sample_time_backwards", "late_sample"})
    EXPECT_FALSE(rt.at("guards").contains(guard)) << guard;
  for (const char* figures : {"update_ns", "wake_latency_ns", "period_error_abs_ns"}) {
    const auto& f = rt.at(figures);
    EXPECT_LE(f.at("median").get<long>(), f.at("p99").get<long>()) << figures;
    EXPECT_LE(f.at("p99").get<long>(), f.at("p99_9").get<long>()) << figures;
    EXPECT_LE(f.at("p99_9").get<long>(), f.at("worst").get<long>()) << figures;
  }
  EXPECT_GT(rt.at("error_rms_norm").get<double>(), 0.0);
  EXPECT_EQ(summary.at("scenario"), "planar2_pd_vs_computed_torque");
  EXPECT_TRUE(std::filesystem::exists(scratch / "rt" / "scenario.yaml"));
}

TEST(RunRealtime, BadInputExits2WithOneMessageAndNothingWritten) {
  test::ScratchDir scratch("realtime_bad");
  const auto target = scratch / "rt";
  struct Case {
    const char* what;
    std::function<void(RealtimeOptions&)> edit;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"no cycles", [](RealtimeOptions& o) { o.cycles = 0; },
       "--cycles 0: must be a whole number from 1 to 10000000"},
      {"negative cycles", [](RealtimeOptions& o) { o.cycles = -5; }, "--cycles -5: must be"},
      {"over the limit", [](RealtimeOptions& o) { o.cycles = kMaxRealtimeCycles + 1; },
       "--cycles 10000001: must be"},
      {"unknown controller", [](RealtimeOptions& o) { o.controller = "pdd"; },
       "--controller pdd: no controller of that name"},
      {"missing scenario", [](RealtimeOptions& o) { o.scenario = "no_such_file.yaml"; },
       "no_such_file.yaml"},
      {"bad scenario",
       [](RealtimeOptions& o) { o.scenario = ROBOSMC_TEST_DATA_DIR "/not_a_scenario.yaml"; },
       "missing key 'plant'"},
  };
  for (const auto& c : cases) {
    RealtimeOptions o = options_into(target);
    c.edit(o);
    const Outcome r = run(o);
    EXPECT_EQ(r.status, kExitBadInput) << c.what;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.what << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.what << ": " << r.err;
    EXPECT_EQ(r.out, "") << c.what;
    EXPECT_FALSE(std::filesystem::exists(target)) << c.what;
  }
  EXPECT_TRUE(std::filesystem::is_empty(scratch.path()));  // no staging folder left either
}

}  // namespace
}  // namespace robosmc::app
