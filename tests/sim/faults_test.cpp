// Fault injection: each kind's semantics seen from a controller that records what it receives,
// the windows in samples, the probability of a fault and its own generator, the counting, the
// validation messages, and a real controller holding a finite command on a non-finite reading.
#include "robosmc/sim/faults.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "robosmc/control/pd.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "robosmc/sim/simulator.hpp"
#include "support/alloc_counter.hpp"
#include "support/sim_fixtures.hpp"
#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::hold;
using test::make;
using test::near;
using test::rod;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Commands a fixed torque (or τ = c t with `ramp`); records the time and the measurement of
/// every update() that reaches the control law (a non-finite input does not: the base class holds
/// the command without calling it).
class Recorder final : public Controller {
 public:
  void configure(Eigen::Index n, Vector tau, bool ramp = false) {
    set_dof(n);
    tau_ = std::move(tau);
    ramp_ = ramp;
    times_.reserve(20000);
    seen_.reserve(20000);
  }
  std::string_view type() const noexcept override { return "recorder"; }
  std::vector<double> times_;
  std::vector<JointState> seen_;

 protected:
  void do_reset(const JointState&, double) noexcept override {
    times_.clear();
    seen_.clear();
  }
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override {
    times_.push_back(in.t);
    seen_.push_back(in.measured);
    tau = ramp_ ? Vector(tau_ * in.t) : tau_;
    return Status::ok;
  }

 private:
  Vector tau_;
  bool ramp_ = false;
};

/// Two horizontal rods (no gravity).
std::unique_ptr<RobotModel> arm2() {
  PlanarArmParams p = PlanarArmParams::uniform(2, 1.0, 3.0);
  p.gravity = 0.0;
  return std::make_unique<PlanarArm>(p);
}

SimulationParams timing(double h, double duration) {
  SimulationParams p;
  p.sample_time = h;
  p.duration = duration;
  return p;
}

FaultParams fault(FaultKind kind, double start, double duration = 0.0) {
  FaultParams f;
  f.kind = kind;
  f.start = start;
  f.duration = duration;
  return f;
}

// the logged torque of joint i (0-based) at sample k
double logged_tau(const RunResult& r, Eigen::Index k, Eigen::Index i = 0) {
  return r.log.data(k, 4 + 4 * i);
}

TEST(FaultKind, NamesRoundTrip) {
  for (FaultKind k : kFaultKinds) EXPECT_EQ(fault_kind(to_string(k)), k) << to_string(k);
  EXPECT_EQ(to_string(FaultKind::late_sample), "late_sample");
  EXPECT_EQ(fault_kind("sensor"), std::nullopt);
  EXPECT_EQ(fault_kind(""), std::nullopt);
}

TEST(Fault, WindowIsTheSamplesFromStartForTheDuration) {
  auto window = [](double start, double duration) {
    Fault f;
    EXPECT_FALSE(f.configure(fault(FaultKind::sensor_hold, start, duration), 1, 0.01));
    return std::pair{f.first_sample(), f.end_sample()};
  };
  using W = std::pair<Eigen::Index, Eigen::Index>;
  EXPECT_EQ(window(0.05, 0.0), (W{5, 6}));    // the one sample at start
  EXPECT_EQ(window(0.05, 0.03), (W{5, 8}));   // start <= t_k < start + duration
  EXPECT_EQ(window(0.055, 0.0), (W{6, 7}));   // the first sample at or after start
  EXPECT_EQ(window(0.055, 0.01), (W{6, 7}));  // t_6 = 0.06 < 0.065
  EXPECT_EQ(window(0.0, 0.001), (W{0, 1}));   // shorter than a sample: the sample at start
  EXPECT_EQ(window(0.3, 0.1), (W{30, 40}));   // 0.3 / 0.01 is 29.999...: still sample 30
  const auto [first, end] = window(0.02, kInf);
  EXPECT_EQ(first, 2);
  EXPECT_EQ(end, std::numeric_limits<Eigen::Index>::max());
}

TEST(Faults, SensorValueReachesTheControllerAtItsSampleForItsJointsOnly) {
  SimulationParams p = timing(0.01, 0.2);
  FaultParams f = fault(FaultKind::sensor_value, 0.05);
  f.joints = {2};
  f.value = 1e30;
  p.faults.push_back(f);
  Simulator sim = make(p, arm2());
  Recorder c;
  c.configure(2, Vector::Constant(2, 1.0));
  const RunResult r = sim.run(c);
  ASSERT_EQ(c.seen_.size(), 20u);
  for (std::size_t k = 0; k < c.seen_.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    EXPECT_EQ(c.seen_[k].q[0], r.log.data(row, 1)) << "k = " << k;  // joint 1: the true q
    if (k == 5) {
      EXPECT_EQ(c.seen_[k].q[1], 1e30);
      EXPECT_EQ(c.seen_[k].qdot[1], 1e30);
    } else {
      EXPECT_EQ(c.seen_[k].q[1], r.log.data(row, 5)) << "k = " << k;
    }
  }
  EXPECT_EQ(r.faults_injected, 1);
  EXPECT_EQ(r.input_not_finite, 0);
}

TEST(Faults, NonFiniteValueIsHeldByTheControllerAtExactlyItsSample) {
  for (const double v : {kNaN, kInf, -kInf}) {
    SimulationParams p = timing(0.01, 0.2);
    FaultParams f = fault(FaultKind::sensor_value, 0.05);
    f.joints = {2};
    f.value = v;
    p.faults.push_back(f);
    Simulator sim = make(p, arm2());
    Recorder c;
    c.configure(2, Vector::Constant(2, 1.0));
    const RunResult r = sim.run(c);
    // the law is not called at sample 5 alone; the command is held there
    ASSERT_EQ(c.times_.size(), 19u) << v;
    for (std::size_t j = 0; j < c.times_.size(); ++j)
      EXPECT_EQ(c.times_[j], static_cast<double>(j < 5 ? j : j + 1) * 0.01) << v;
    EXPECT_EQ(r.input_not_finite, 1) << v;
    EXPECT_EQ(r.faults_injected, 1) << v;
    EXPECT_TRUE(r.log.data.allFinite()) << v;
  }
}

TEST(Faults, SensorHoldRepeatsThePreviousReading) {
  // q = t² under τ = 2 on the rod: every sample reads a new value, unless held
  SimulationParams p = timing(0.01, 0.2);
  p.faults.push_back(fault(FaultKind::sensor_hold, 0.05, 0.03));  // samples 5, 6, 7
  Simulator sim = make(p, rod());
  Recorder c;
  c.configure(1, Vector::Constant(1, 2.0));
  const RunResult r = sim.run(c);
  ASSERT_EQ(c.seen_.size(), 20u);
  for (std::size_t k = 0; k < c.seen_.size(); ++k) {
    const auto source = static_cast<Eigen::Index>(k >= 5 && k <= 7 ? 4 : k);
    EXPECT_EQ(c.seen_[k].q[0], r.log.data(source, 1)) << "k = " << k;
    EXPECT_EQ(c.seen_[k].qdot[0], c.seen_[static_cast<std::size_t>(source)].qdot[0]);
  }
  EXPECT_NE(c.seen_[4].q[0], r.log.data(5, 1));
  EXPECT_EQ(r.faults_injected, 3);

  // at the first sample, the previous reading is the initial state
  SimulationParams first = timing(0.01, 0.05);
  first.faults.push_back(fault(FaultKind::sensor_hold, 0.0));
  first.sensors.position_noise_bound = Vector::Constant(1, 0.1);
  JointState x0(1);
  x0.q[0] = 0.25;
  Simulator sim0 = make(first, rod(), hold(1), x0);
  sim0.run(c);
  EXPECT_EQ(c.seen_[0].q[0], 0.25);  // not the noisy reading
  EXPECT_NE(c.seen_[1].q[0], 0.25);
}

TEST(Faults, SensorMissingSkipsTheUpdatesAndHoldsTheCommand) {
  for (const int delay : {0, 1}) {
    SimulationParams p = timing(0.01, 0.2);
    p.actuation_delay = delay;
    p.faults.push_back(fault(FaultKind::sensor_missing, 0.05, 0.03));  // samples 5, 6, 7
    Simulator sim = make(p, rod());
    Recorder c;
    c.configure(1, Vector::Constant(1, 1.0), true);  // τ_k = t_k
    const RunResult r = sim.run(c);
    ASSERT_EQ(c.times_.size(), 17u);  // three update() calls fewer
    for (std::size_t j = 0; j < c.times_.size(); ++j)
      EXPECT_EQ(c.times_[j], static_cast<double>(j < 5 ? j : j + 3) * 0.01);
    // the command entering the actuation line: t_k, held at t_4 over samples 5..7
    for (Eigen::Index k = 0; k < r.log.data.rows(); ++k) {
      const Eigen::Index issued_at = k - delay;
      const double expected =
          issued_at < 0 ? 0.0 : r.log.data(issued_at >= 5 && issued_at <= 7 ? 4 : issued_at, 0);
      EXPECT_TRUE(near(logged_tau(r, k), expected, {1e-15})) << "delay " << delay << ", k " << k;
    }
    EXPECT_EQ(r.faults_injected, 3);
  }
}

TEST(Faults, SensorStuckFreezesTheReadingOverTheWindow) {
  SimulationParams p = timing(0.01, 0.2);
  p.faults.push_back(fault(FaultKind::sensor_stuck, 0.05, 0.05));  // samples 5..9
  Simulator sim = make(p, rod());
  Recorder c;
  c.configure(1, Vector::Constant(1, 2.0));
  const RunResult r = sim.run(c);
  ASSERT_EQ(c.seen_.size(), 20u);
  for (std::size_t k = 0; k < c.seen_.size(); ++k) {
    const auto source = static_cast<Eigen::Index>(k >= 5 && k <= 9 ? 5 : k);
    EXPECT_EQ(c.seen_[k].q[0], r.log.data(source, 1)) << "k = " << k;
    EXPECT_EQ(c.seen_[k].qdot[0], c.seen_[static_cast<std::size_t>(source)].qdot[0]);
  }
  EXPECT_GT(c.seen_[10].q[0], c.seen_[9].q[0]);  // free again after the window
  EXPECT_EQ(r.faults_injected, 5);
  // the next run freezes again at its own sample 5
  const auto first = c.seen_;
  sim.run(c);
  for (std::size_t k = 0; k < first.size(); ++k) EXPECT_EQ(c.seen_[k].q[0], first[k].q[0]);
}

TEST(Faults, ActuatorLossScalesTheAppliedTorqueAfterSaturation) {
  SimulationParams p = timing(0.01, 0.2);
  FaultParams f = fault(FaultKind::actuator_loss, 0.1, kInf);  // samples 10..19
  f.joints = {1};
  f.fraction = 0.5;
  p.faults.push_back(f);
  Simulator sim = make(p, arm2());
  Recorder c;
  c.configure(2, (Vector(2) << 2.0, 3.0).finished());
  const RunResult r = sim.run(c);
  for (Eigen::Index k = 0; k < r.log.data.rows(); ++k) {
    EXPECT_EQ(logged_tau(r, k, 0), k < 10 ? 2.0 : 1.0) << "k = " << k;
    EXPECT_EQ(logged_tau(r, k, 1), 3.0) << "k = " << k;  // the other joint keeps its torque
  }
  EXPECT_EQ(r.faults_injected, 10);

  // saturated first (and counted), then halved
  SimulationParams s = timing(0.01, 0.2);
  FaultParams all = fault(FaultKind::actuator_loss, 0.0, kInf);
  all.fraction = 0.5;
  s.faults.push_back(all);
  Simulator limited = make(s, rod(1.5));
  Recorder big;
  big.configure(1, Vector::Constant(1, -4.0));
  const RunResult rs = limited.run(big);
  EXPECT_EQ(rs.saturated_samples[0], 20);
  EXPECT_EQ(rs.log.data.col(4).maxCoeff(), -0.75);
  EXPECT_EQ(rs.log.data.col(4).minCoeff(), -0.75);
  EXPECT_EQ(rs.faults_injected, 20);
}

TEST(Faults, LateSampleAppliesOneCommandOneSampleLate) {
  // τ_k = t_k; with actuation delay a the torque at k is the command issued at k − a
  struct Case {
    int delay;
    double duration;                 // of the late window from sample 5
    std::vector<Eigen::Index> from;  // per issuing sample 0..12: the sample whose command it is
    long injected;
  };
  const std::vector<Case> cases = {
      // one late sample: τ_5 is applied at 6 (τ_4 held at 5), τ_6 is never applied
      {0, 0.0, {0, 1, 2, 3, 4, 4, 5, 7, 8, 9, 10, 11, 12}, 1},
      {2, 0.0, {0, 1, 2, 3, 4, 4, 5, 7, 8, 9, 10, 11, 12}, 1},
      // two late samples in a row: both shift by one sample
      {0, 0.02, {0, 1, 2, 3, 4, 4, 5, 6, 8, 9, 10, 11, 12}, 2},
  };
  for (const Case& c : cases) {
    SimulationParams p = timing(0.01, 0.13);
    p.actuation_delay = c.delay;
    p.faults.push_back(fault(FaultKind::late_sample, 0.05, c.duration));
    Simulator sim = make(p, rod());
    Recorder ramp;
    ramp.configure(1, Vector::Constant(1, 1.0), true);
    const RunResult r = sim.run(ramp);
    ASSERT_EQ(r.log.data.rows(), 13);
    for (Eigen::Index k = 0; k < 13; ++k) {
      const Eigen::Index issued_at = k - c.delay;
      const double expected =
          issued_at < 0 ? 0.0
                        : 0.01 * static_cast<double>(c.from[static_cast<std::size_t>(issued_at)]);
      EXPECT_TRUE(near(logged_tau(r, k), expected, {1e-15}))
          << "delay " << c.delay << ", window " << c.duration << ", k " << k;
    }
    EXPECT_EQ(ramp.times_.size(), 13u);  // the controller runs at every sample
    EXPECT_EQ(r.faults_injected, c.injected);
  }
}

TEST(Faults, MissingSampleHasNoCommandToDelayAndNoReadingToCorrupt) {
  SimulationParams p = timing(0.01, 0.1);
  p.faults.push_back(fault(FaultKind::sensor_missing, 0.05));
  p.faults.push_back(fault(FaultKind::sensor_missing, 0.05));  // overlapping: still one sample
  p.faults.push_back(fault(FaultKind::late_sample, 0.05));
  FaultParams value = fault(FaultKind::sensor_value, 0.04, 0.02);  // samples 4, 5
  value.value = 7.0;
  p.faults.push_back(value);
  Simulator sim = make(p, rod());
  Recorder c;
  c.configure(1, Vector::Constant(1, 1.0), true);
  const RunResult r = sim.run(c);
  ASSERT_EQ(c.times_.size(), 9u);
  EXPECT_EQ(c.seen_[4].q[0], 7.0);
  EXPECT_NE(c.seen_[5].q[0], 7.0);                     // sample 6's reading, unfaulted
  EXPECT_TRUE(near(logged_tau(r, 5), 0.04, {1e-15}));  // τ_4 held, no late command
  EXPECT_TRUE(near(logged_tau(r, 6), 0.06, {1e-15}));
  EXPECT_EQ(r.faults_injected, 2);  // the value at sample 4, the missing sample 5
}

TEST(Faults, ProbabilityFaultsTheExpectedShareOfSamplesWithItsOwnGenerator) {
  SimulationParams p = timing(1e-3, 10.0);  // 10 000 samples
  FaultParams f = fault(FaultKind::sensor_value, 0.0, kInf);
  f.value = 1e30;
  f.probability = 0.3;
  p.faults.push_back(f);
  p.seed = 3;
  Simulator sim = make(p, rod());
  Recorder c;
  c.configure(1, Vector::Zero(1));
  auto pattern = [&](Simulator& s) {
    const RunResult r = s.run(c);
    std::vector<std::size_t> faulted;
    for (std::size_t k = 0; k < c.seen_.size(); ++k)
      if (c.seen_[k].q[0] == 1e30) faulted.push_back(k);
    EXPECT_EQ(r.faults_injected, static_cast<long>(faulted.size()));
    return faulted;
  };
  const auto first = pattern(sim);
  const double sigma = std::sqrt(10000 * 0.3 * 0.7);  // binomial: 45.8
  EXPECT_NEAR(static_cast<double>(first.size()), 3000.0, 4.0 * sigma);
  // the same seed gives the same pattern; another seed another one
  EXPECT_EQ(pattern(sim), first);
  SimulationParams other = p;
  other.seed = 4;
  Simulator sim4 = make(other, rod());
  const auto fourth = pattern(sim4);
  EXPECT_NE(fourth, first);
  EXPECT_NEAR(static_cast<double>(fourth.size()), 3000.0, 4.0 * sigma);
}

/// A run with sensor noise on both kinds of velocity, random torque and acceleration
/// perturbations and delays: every source of the main generator.
SimulationParams noisy() {
  SimulationParams p = timing(1e-3, 1.0);
  p.seed = 42;
  p.sensors.position_noise_std = Vector::Constant(2, 1e-3);
  p.sensors.velocity_noise_bound = Vector::Constant(2, 1e-2);
  p.sensors.delay = 1;
  p.actuation_delay = 1;
  PerturbationParams d;
  d.kind = PerturbationKind::uniform;
  d.amplitude = Vector::Constant(2, 2.0);
  d.bandwidth = 20.0;
  p.torque_disturbances.push_back(d);
  PerturbationParams a;
  a.kind = PerturbationKind::gaussian;
  a.amplitude = Vector::Constant(2, 0.5);
  p.acceleration_perturbations.push_back(a);
  return p;
}

TEST(Faults, WithoutFaultsOrWithDrawsThatChangeNothingTheRunIsBitForBitTheSame) {
  PdController pd;
  ASSERT_FALSE(pd.configure(PdParams::defaults(2)));
  Simulator plain = make(noisy(), arm2(), hold(2, 0.3));
  const RunResult base = plain.run(pd);
  EXPECT_EQ(base.faults_injected, 0);
  // a fault drawing at every sample from its own generator, acting as no change (fraction 0)
  SimulationParams p = noisy();
  FaultParams idle = fault(FaultKind::actuator_loss, 0.0, kInf);
  idle.fraction = 0.0;
  idle.probability = 0.5;
  p.faults.push_back(idle);
  Simulator drawn = make(p, arm2(), hold(2, 0.3));
  const RunResult r = drawn.run(pd);
  EXPECT_GT(r.faults_injected, 0);
  ASSERT_EQ(r.log.data.rows(), base.log.data.rows());
  EXPECT_TRUE((r.log.data.array() == base.log.data.array()).all());
  EXPECT_EQ(r.saturated_samples, base.saturated_samples);
}

TEST(Faults, FaultsLeaveTheNoiseSequenceOfTheOtherSamplesUnchanged) {
  // constant torques: the plant's motion does not depend on what the controller reads, so every
  // unfaulted reading must be the fault-free run's reading, bit for bit
  Recorder c;
  c.configure(2, Vector::Constant(2, 1.0));
  Simulator plain = make(noisy(), arm2());
  plain.run(c);
  const auto clean = c.seen_;
  SimulationParams p = noisy();
  FaultParams f = fault(FaultKind::sensor_value, 0.0, kInf);
  f.value = 1e30;
  f.probability = 0.4;
  p.faults.push_back(f);
  Simulator faulted = make(p, arm2());
  const RunResult r = faulted.run(c);
  ASSERT_EQ(c.seen_.size(), clean.size());
  long corrupted = 0;
  for (std::size_t k = 0; k < clean.size(); ++k) {
    if (c.seen_[k].q[0] == 1e30) {
      ++corrupted;
      continue;
    }
    ASSERT_EQ(c.seen_[k].q, clean[k].q) << "k = " << k;
    ASSERT_EQ(c.seen_[k].qdot, clean[k].qdot) << "k = " << k;
  }
  EXPECT_EQ(r.faults_injected, 2 * corrupted);  // two joints per faulted sample
  EXPECT_GT(corrupted, 300);
}

TEST(Faults, ValidationNamesTheFieldTheValueAndTheRule) {
  auto message = [](FaultParams f, Eigen::Index dof = 2) {
    auto err = f.validate(dof);
    return err ? err->message : std::string("(no error)");
  };
  FaultParams ok;
  EXPECT_FALSE(ok.validate(2));
  FaultParams f = ok;
  f.joints = {1, 3};
  EXPECT_EQ(message(f), "joints[1] = 3 must be in [1, 2] (joint numbers are 1-based)");
  f.joints = {0};
  EXPECT_EQ(message(f), "joints[0] = 0 must be in [1, 2] (joint numbers are 1-based)");
  f.joints = {2, 2};
  EXPECT_EQ(message(f), "joints[1] = 2 repeats joints[0]");
  f = ok;
  f.probability = 0.0;
  EXPECT_EQ(message(f), "probability = 0 must be in (0, 1]");
  f.probability = 1.5;
  EXPECT_EQ(message(f), "probability = 1.5 must be in (0, 1]");
  f.probability = kNaN;
  EXPECT_EQ(message(f), "probability = nan must be in (0, 1]");
  f = ok;
  f.fraction = -0.1;
  EXPECT_EQ(message(f), "fraction = -0.1 must be in [0, 1]");
  f.fraction = 1.1;
  EXPECT_EQ(message(f), "fraction = 1.1 must be in [0, 1]");
  f = ok;
  f.duration = -1.0;
  EXPECT_EQ(message(f), "duration = -1 must be >= 0 (inf = to the end)");
  f.duration = kNaN;
  EXPECT_EQ(message(f), "duration = nan must be >= 0 (inf = to the end)");
  f = ok;
  f.start = -0.5;
  EXPECT_EQ(message(f), "start = -0.5 must be >= 0 and finite");
  f = ok;
  f.kind = FaultKind::sensor_stuck;
  f.probability = 0.5;
  EXPECT_EQ(message(f),
            "probability = 0.5 must be 1 for sensor_stuck (the reading freezes over the whole "
            "window)");
  f = ok;
  f.kind = FaultKind::sensor_missing;
  f.joints = {1};
  EXPECT_EQ(message(f), "joints must be empty for sensor_missing (it acts on every joint)");
  f.kind = FaultKind::late_sample;
  EXPECT_EQ(message(f), "joints must be empty for late_sample (it acts on every joint)");
  // any value is a reading, NaN and inf included
  f = ok;
  for (double v : {kNaN, kInf, -kInf, 1e30}) {
    f.value = v;
    EXPECT_FALSE(f.validate(2));
  }

  // in the simulation parameters: with the fault's index, and configure refuses it
  SimulationParams p = timing(0.01, 1.0);
  p.faults.push_back(ok);
  FaultParams bad = ok;
  bad.probability = 0.0;
  p.faults.push_back(bad);
  auto err = p.validate(2);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "faults[1]: probability = 0 must be in (0, 1]");
  Simulator sim;
  err = sim.configure(p, std::make_unique<AnalyticPlant>(arm2()), hold(2), JointState(2));
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "faults[1]: probability = 0 must be in (0, 1]");
}

TEST(Faults, PdHoldsAFiniteCommandOnANonFiniteReading) {
  for (const double v : {kNaN, kInf, -kInf}) {
    SimulationParams p = timing(1e-3, 1.0);
    p.faults.push_back(fault(FaultKind::sensor_value, 0.1, 0.02));  // samples 100..119
    p.faults.back().value = v;
    Simulator sim = make(p, rod(), hold(1, 0.5));
    PdController pd;
    ASSERT_FALSE(pd.configure(PdParams::defaults(1)));
    const RunResult r = sim.run(pd);
    ASSERT_EQ(r.status, RunStatus::ok) << v;
    EXPECT_TRUE(r.log.data.allFinite()) << v;
    EXPECT_EQ(r.input_not_finite, 20) << v;
    EXPECT_EQ(r.faults_injected, 20) << v;
    for (Eigen::Index k = 100; k < 120; ++k)
      EXPECT_EQ(logged_tau(r, k), logged_tau(r, 99)) << v << ", k = " << k;  // held
    EXPECT_NE(logged_tau(r, 120), logged_tau(r, 99)) << v;  // computed again after the window
    EXPECT_LT(std::abs(r.log.data(r.log.data.rows() - 1, 3)), 1e-3) << v;  // and it still tracks
  }
}

TEST(Faults, TheLoopDoesNotAllocatePerSampleWithFaults) {
  auto count = [](double duration) {
    SimulationParams p = timing(1e-3, duration);
    p.sensors.position_noise_std = Vector::Constant(1, 1e-3);
    for (FaultKind kind : kFaultKinds) {
      FaultParams f = fault(kind, 0.1, kInf);
      f.probability = kind == FaultKind::sensor_stuck ? 1.0 : 0.2;
      f.value = 0.01;  // finite and small: the run goes on to its end
      f.fraction = 0.5;
      p.faults.push_back(f);
    }
    Simulator sim = make(p, rod());
    PdController c;
    (void)c.configure(PdParams::defaults(1));
    test::AllocationScope scope(test::Uncounted::ignored);  // the log, up front
    const RunResult r = sim.run(c);
    EXPECT_EQ(r.status, RunStatus::ok);
    EXPECT_GT(r.faults_injected, 0);
    return scope.count();
  };
  EXPECT_EQ(count(0.5), count(2.0));
}

}  // namespace
}  // namespace robosmc
