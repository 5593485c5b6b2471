// The sampled-data loop: ZOH and RK4 against closed forms, delays, saturation, sensors,
// perturbations, determinism, divergence, MuJoCo against the analytic plant.
#include "robosmc/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "robosmc/control/pd.hpp"
#include "robosmc/control/zero_torque.hpp"
#include "robosmc/model/mujoco_model.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "support/alloc_counter.hpp"
#include "support/sim_fixtures.hpp"
#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::hold;
using test::make;
using test::near;
using test::rod;

/// Commands a fixed torque; records what it measured.
class Recorder final : public Controller {
 public:
  void configure(Eigen::Index n, Vector tau, bool ramp = false) {
    set_dof(n, {"measured_q_1"});
    tau_ = std::move(tau);
    ramp_ = ramp;
    seen_.reserve(100000);
  }
  std::string_view type() const noexcept override { return "recorder"; }
  void signals(Eigen::Ref<Vector> out) const noexcept override { out[0] = last_q_; }
  std::vector<JointState> seen_;

 protected:
  void do_reset(const JointState&, double) noexcept override { seen_.clear(); }
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override {
    seen_.push_back(in.measured);
    last_q_ = in.measured.q[0];
    tau = ramp_ ? Vector(tau_ * in.t) : tau_;
    return Status::ok;
  }

 private:
  Vector tau_;
  bool ramp_ = false;
  double last_q_ = 0.0;
};

TEST(Simulator, ZeroOrderHoldOfAConstantTorqueIsExact) {
  SimulationParams p;
  p.sample_time = 0.01;
  p.duration = 1.0;
  Simulator sim = make(p, rod());
  Recorder c;
  c.configure(1, Vector::Constant(1, 2.0));
  const RunResult r = sim.run(c);
  ASSERT_EQ(r.status, RunStatus::ok);
  ASSERT_EQ(r.log.data.rows(), 100);
  EXPECT_EQ(r.log.columns[1], "q_1");
  for (Eigen::Index k = 0; k < r.log.data.rows(); ++k) {
    const double t = r.log.data(k, 0);
    EXPECT_TRUE(near(r.log.data(k, 1), 0.5 * 2.0 * t * t, {1e-12}));  // q = ½ (τ/J) t²
  }
}

TEST(RunLog, ColumnIsTheIndexOfANameOrNone) {
  RunLog log;
  log.columns = {"t", "q_1", "qd_1", "e_1", "tau_1", "measured_q_1"};
  EXPECT_EQ(log.column("t"), Eigen::Index{0});
  EXPECT_EQ(log.column("tau_1"), Eigen::Index{4});
  EXPECT_EQ(log.column("measured_q_1"), Eigen::Index{5});
  EXPECT_EQ(log.column("tau_2"), std::nullopt);  // absent
  EXPECT_EQ(log.column("tau"), std::nullopt);    // a prefix is not a name
  EXPECT_EQ(log.column(""), std::nullopt);
  EXPECT_EQ(RunLog{}.column("t"), std::nullopt);

  // a run's log: the CSV contract's columns, then the controller's signals
  SimulationParams p;
  p.sample_time = 0.01;
  p.duration = 0.1;
  Simulator sim = make(p, rod());
  Recorder c;
  c.configure(1, Vector::Constant(1, 2.0));
  const RunResult r = sim.run(c);
  EXPECT_EQ(r.log.column("e_1"), Eigen::Index{3});
  ASSERT_TRUE(r.log.column("measured_q_1").has_value());
  EXPECT_EQ(r.log.columns[static_cast<std::size_t>(*r.log.column("measured_q_1"))], "measured_q_1");
  EXPECT_EQ(r.log.column("q_2"), std::nullopt);
  // the columns are known before the run (a caller checks the log's size with them)
  EXPECT_EQ(sim.log_columns(c), r.log.columns);
}

TEST(Simulator, HeldRampTorqueGivesTheStaircaseSolution) {
  // τ_k = c t_k held over each sample: q̈ piecewise constant, so q(t_N) = Σ exact parabolas
  SimulationParams p;
  p.sample_time = 0.05;
  p.duration = 1.0;
  p.substeps = 1;  // RK4 is exact on polynomials of degree <= 4: one step per sample suffices
  Simulator sim = make(p, rod());
  Recorder c;
  c.configure(1, Vector::Constant(1, 3.0), true);
  const RunResult r = sim.run(c);
  double q = 0.0, v = 0.0;
  const double h = p.sample_time;
  for (Eigen::Index k = 0; k < r.log.data.rows(); ++k) {
    EXPECT_TRUE(near(r.log.data(k, 1), q, {1e-12})) << "k = " << k;
    const double a = 3.0 * static_cast<double>(k) * h;
    q += v * h + 0.5 * a * h * h;
    v += a * h;
  }
}

TEST(Simulator, SinusoidalDisturbanceMatchesTheClosedForm) {
  // q̈ = A sin ωt with J = 1: q = (A/ω²)(ωt − sin ωt)
  SimulationParams p;
  p.sample_time = 1e-3;
  p.duration = 2.0;
  PerturbationParams d;
  d.kind = PerturbationKind::sinusoid;
  d.amplitude = Vector::Constant(1, 10.0);
  d.frequency = Vector::Constant(1, 10.0);
  p.torque_disturbances.push_back(d);
  Simulator sim = make(p, rod());
  ZeroTorqueController z;
  ASSERT_FALSE(z.configure(1));
  const RunResult r = sim.run(z);
  for (Eigen::Index k = 0; k < r.log.data.rows(); k += 50) {
    const double t = r.log.data(k, 0);
    EXPECT_TRUE(near(r.log.data(k, 1), 0.1 * (10.0 * t - std::sin(10.0 * t)), {1e-10}));
  }
}

TEST(Simulator, SpringDamperDisturbanceGivesADampedOscillation) {
  // q̈ = −k (q − q0) − c q̇ with k = 4, c = 0 from q0 = 1 at rest stays at 1; with an initial
  // velocity v0 the motion is q0 + (v0/2) sin 2t
  SimulationParams p;
  p.sample_time = 1e-3;
  p.duration = 3.0;
  PerturbationParams d;
  d.kind = PerturbationKind::spring_damper;
  d.stiffness = Vector::Constant(1, 4.0);
  d.damping = Vector::Constant(1, 0.0);
  p.torque_disturbances.push_back(d);
  JointState x0(1);
  x0.q[0] = 1.0;
  x0.qdot[0] = 0.6;
  Simulator sim = make(p, rod(), hold(1), x0);
  ZeroTorqueController z;
  ASSERT_FALSE(z.configure(1));
  const RunResult r = sim.run(z);
  for (Eigen::Index k = 0; k < r.log.data.rows(); k += 100) {
    const double t = r.log.data(k, 0);
    EXPECT_TRUE(near(r.log.data(k, 1), 1.0 + 0.3 * std::sin(2.0 * t), {1e-10}));
  }
}

TEST(Simulator, AccelerationPerturbationActsOnQddotDirectly) {
  // a heavier rod (J = 5): a torque of 5 and an acceleration perturbation of 1 give the same motion
  SimulationParams p;
  p.sample_time = 1e-2;
  p.duration = 1.0;
  PerturbationParams a;
  a.kind = PerturbationKind::constant;
  a.amplitude = Vector::Constant(1, 1.0);
  p.acceleration_perturbations.push_back(a);
  PlanarArmParams heavy = PlanarArmParams::uniform(1, 1.0, 15.0);
  heavy.gravity = 0.0;
  Simulator sim = make(p, std::make_unique<PlanarArm>(heavy));
  ZeroTorqueController z;
  ASSERT_FALSE(z.configure(1));
  const RunResult r = sim.run(z);
  const double t = r.log.data(r.log.data.rows() - 1, 0);
  EXPECT_TRUE(near(r.log.data(r.log.data.rows() - 1, 1), 0.5 * t * t, {1e-12}));
}

TEST(Simulator, MeasurementDelayShowsTheStateOfEarlierSamples) {
  SimulationParams p;
  p.sample_time = 0.01;
  p.duration = 0.5;
  p.sensors.delay = 3;
  Simulator sim = make(p, rod());
  Recorder c;
  c.configure(1, Vector::Constant(1, 1.0));
  const RunResult r = sim.run(c);
  ASSERT_EQ(c.seen_.size(), 50u);
  for (std::size_t k = 0; k < c.seen_.size(); ++k) {
    const double expected = k < 3 ? 0.0 : r.log.data(static_cast<Eigen::Index>(k - 3), 1);
    EXPECT_EQ(c.seen_[k].q[0], expected) << "k = " << k;
  }
}

TEST(Simulator, ActuationDelayAppliesEarlierCommands) {
  SimulationParams p;
  p.sample_time = 0.01;
  p.duration = 0.2;
  p.actuation_delay = 2;
  Simulator sim = make(p, rod());
  Recorder c;
  c.configure(1, Vector::Constant(1, 1.0), true);  // τ_k = t_k
  const RunResult r = sim.run(c);
  for (Eigen::Index k = 0; k < r.log.data.rows(); ++k) {
    const double expected = k < 2 ? 0.0 : r.log.data(k - 2, 0);
    EXPECT_TRUE(near(r.log.data(k, 4), expected, {1e-15})) << "k = " << k;
  }
}

TEST(Simulator, TorqueIsSaturatedAndCounted) {
  SimulationParams p;
  p.sample_time = 0.01;
  p.duration = 0.5;
  Simulator sim = make(p, rod(1.5));
  Recorder c;
  c.configure(1, Vector::Constant(1, -4.0));
  const RunResult r = sim.run(c);
  EXPECT_EQ(r.saturated_samples[0], 50);
  EXPECT_EQ(r.log.data.col(4).maxCoeff(), -1.5);
  EXPECT_EQ(r.log.data.col(4).minCoeff(), -1.5);
}

TEST(Simulator, QuantizedNoisySensorsAndSeeds) {
  SimulationParams p;
  p.sample_time = 1e-3;
  p.duration = 2.0;
  p.sensors.position_noise_std = Vector::Constant(1, 0.01);
  p.sensors.position_quantum = 1e-3;
  p.seed = 7;
  Simulator sim = make(p, rod());
  Recorder c;
  c.configure(1, Vector::Zero(1));  // the rod stays at 0: the measurement is pure noise
  sim.run(c);
  double sum = 0.0, sum2 = 0.0;
  for (const auto& y : c.seen_) {
    const double steps = y.q[0] / 1e-3;
    EXPECT_TRUE(near(steps, std::round(steps), {1e-9}));  // on the quantization grid
    sum += y.q[0];
    sum2 += y.q[0] * y.q[0];
  }
  const double n = static_cast<double>(c.seen_.size());
  EXPECT_TRUE(near(sum / n, 0.0, {0.001}));
  EXPECT_TRUE(near(std::sqrt(sum2 / n), 0.01, {0.0, 0.05}));  // σ within 5 % over 2000 draws
  // the same seed gives the same run; another seed another one
  const auto first = c.seen_;
  sim.run(c);
  for (std::size_t k = 0; k < first.size(); ++k) ASSERT_EQ(first[k].q[0], c.seen_[k].q[0]);
  SimulationParams other = p;
  other.seed = 8;
  Simulator sim2 = make(other, rod());
  sim2.run(c);
  std::size_t same = 0;
  for (std::size_t k = 0; k < first.size(); ++k) same += first[k].q[0] == c.seen_[k].q[0];
  EXPECT_LT(same, first.size() / 5);  // only chance coincidences on the 1e-3 grid
}

TEST(Simulator, UniformNoiseStaysWithinItsBound) {
  SimulationParams p;
  p.sample_time = 1e-3;
  p.duration = 1.0;
  p.sensors.velocity_noise_bound = Vector::Constant(1, 0.2);
  Simulator sim = make(p, rod());
  Recorder c;
  c.configure(1, Vector::Zero(1));
  sim.run(c);
  double lo = 1.0, hi = -1.0;
  for (const auto& y : c.seen_) {
    lo = std::min(lo, y.qdot[0]);
    hi = std::max(hi, y.qdot[0]);
  }
  EXPECT_GE(lo, -0.2);
  EXPECT_LE(hi, 0.2);
  EXPECT_LT(lo, -0.19);  // and fills it
  EXPECT_GT(hi, 0.19);
}

TEST(Simulator, BandLimitedNoiseIsContinuousWithABoundedSlope) {
  SimulationParams p;
  p.sample_time = 1e-3;
  p.duration = 2.0;
  p.substeps = 1;
  PerturbationParams a;
  a.kind = PerturbationKind::uniform;
  a.amplitude = Vector::Constant(1, 100.0);
  a.bandwidth = 50.0;  // rad/s: |ẏ| <= 2 ω_c bound = 10⁴
  Perturbation pert;
  ASSERT_FALSE(pert.configure(a, 1));
  JointState x(1);
  pert.reset(x);
  std::mt19937_64 rng(3);
  double previous = 0.0, max_slope = 0.0, max_value = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * 1e-3;
    pert.on_sample(t, rng);
    for (int j = 0; j < 10; ++j) {
      Vector out = Vector::Zero(1);
      pert.add_to(t + j * 1e-4, x, out);
      if (k || j) max_slope = std::max(max_slope, std::abs(out[0] - previous) / 1e-4);
      previous = out[0];
      max_value = std::max(max_value, std::abs(out[0]));
    }
  }
  EXPECT_LE(max_slope, 2.0 * 50.0 * 100.0);
  EXPECT_LE(max_value, 100.0);
  EXPECT_GT(max_value, 5.0);  // not trivially zero
}

TEST(Simulator, RunawayStateEndsTheRunAsDiverged) {
  SimulationParams p;
  p.sample_time = 1e-3;
  p.duration = 10.0;
  p.runaway_velocity = 50.0;
  Simulator sim = make(p, rod());
  Recorder c;
  c.configure(1, Vector::Constant(1, 100.0));  // q̇ = 100 t passes 50 at t = 0.5 s
  const RunResult r = sim.run(c);
  EXPECT_EQ(r.status, RunStatus::diverged);
  EXPECT_NE(r.message.find("runaway"), std::string::npos);
  EXPECT_NEAR(r.log.data(r.log.data.rows() - 1, 0), 0.5, 2e-3);
}

TEST(Simulator, NonFiniteStateEndsTheRunAsDiverged) {
  SimulationParams p;
  p.sample_time = 1e-3;
  p.duration = 1.0;
  PerturbationParams d;
  d.kind = PerturbationKind::constant;
  d.amplitude = Vector::Constant(1, INFINITY);
  d.start_time = 0.1;
  p.torque_disturbances.push_back(d);
  Simulator sim;
  // a non-finite constant is rejected at configure time...
  EXPECT_TRUE(sim.configure(p, std::make_unique<AnalyticPlant>(rod()), hold(1), JointState(1)));
  // ...but a diverging law is caught at run time
  p.torque_disturbances.clear();
  PdParams pd;
  pd.kp = Vector::Constant(1, 1e6);
  pd.kd = Vector::Constant(1, 0.0);
  PdController c;
  ASSERT_FALSE(c.configure(pd));
  SimulationParams coarse = p;
  coarse.sample_time = 0.1;  // h √kp = 100: the sampled loop is wildly unstable
  coarse.duration = 100.0;
  Simulator unstable = make(coarse, rod(), hold(1, 0.5));
  const RunResult r = unstable.run(c);
  EXPECT_EQ(r.status, RunStatus::diverged);
}

TEST(Simulator, ValidationRejectsBadTiming) {
  SimulationParams p;
  p.sample_time = 0.0;
  Simulator sim;
  auto err = sim.configure(p, std::make_unique<AnalyticPlant>(rod()), hold(1), JointState(1));
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "sample_time = 0 must be > 0 and finite");
  p.sample_time = -1e-3;
  EXPECT_TRUE(sim.configure(p, std::make_unique<AnalyticPlant>(rod()), hold(1), JointState(1)));
  p.sample_time = 1e-3;
  p.sensors.delay = -1;
  err = sim.configure(p, std::make_unique<AnalyticPlant>(rod()), hold(1), JointState(1));
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("sensors.delay"), std::string::npos);
}

TEST(Simulator, ValidationRejectsASampleCountItCannotHoldAndABadSettlingBand) {
  SimulationParams p;
  p.duration = 1e16;  // 1e19 samples at 1 ms: llround would overflow
  auto err = p.validate(1);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message,
            "duration = 1e+16 s at sample_time = 0.001 s is 1e+19 samples, more than 2^53");
  p.duration = 1e12;  // 1e15 samples: countable (the app's limits refuse it, not the library)
  EXPECT_FALSE(p.validate(1));
  p.duration = 1.0;
  p.metrics.settling_band = -1e-3;  // would mark every run diverged
  err = p.validate(1);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "metrics.settling_band = -0.001 must be > 0 and finite");
}

/// Largest |q_analytic − q_mujoco| over a PD run on the two-link arm (RK4 at 0.1 ms in both).
double analytic_vs_mujoco(bool perturbed, double* tracking_error = nullptr) {
  PlanarArmParams arm;
  arm.lengths = Eigen::Vector2d(1.0, 0.8);
  arm.masses = Eigen::Vector2d(2.0, 1.5);
  SimulationParams p;
  p.sample_time = 1e-3;
  p.duration = 2.0;
  p.substeps = 10;
  if (perturbed) {  // an acceleration perturbation, mapped through M(q) in MuJoCo
    PerturbationParams a;
    a.kind = PerturbationKind::sinusoid;
    a.amplitude = Eigen::Vector2d(2.0, -3.0);
    a.frequency = Eigen::Vector2d(3.0, 5.0);
    p.acceleration_perturbations.push_back(a);
  }
  JointState x0(2);
  x0.q << -1.2, 0.4;
  PointToPointParams move;
  move.q0 = x0.q;
  move.q1 = Eigen::Vector2d(0.3, 1.0);
  move.duration = 1.5;
  PdParams gains;
  gains.kp = Eigen::Vector2d(300.0, 150.0);
  gains.kd = Eigen::Vector2d(30.0, 15.0);
  PdController c;
  EXPECT_FALSE(c.configure(gains));
  Simulator analytic, mujoco;
  EXPECT_FALSE(analytic.configure(
      p, std::make_unique<AnalyticPlant>(std::make_unique<PlanarArm>(arm)),
      std::make_unique<QuinticTrajectory>(move), x0));
  EXPECT_FALSE(mujoco.configure(
      p, std::make_unique<MujocoPlant>(MujocoModel::load(ROBOSMC_SOURCE_DIR "/robots/planar2.xml")),
      std::make_unique<QuinticTrajectory>(move), x0));
  const RunResult ra = analytic.run(c);
  const RunResult rm = mujoco.run(c);
  EXPECT_EQ(ra.log.data.rows(), rm.log.data.rows());
  if (tracking_error) *tracking_error = ra.metrics.max_abs.maxCoeff();
  double worst = 0.0;
  for (Eigen::Index k = 0; k < ra.log.data.rows(); ++k)
    for (int j : {1, 5}) worst = std::max(worst, std::abs(ra.log.data(k, j) - rm.log.data(k, j)));
  return worst;
}

TEST(Simulator, MujocoPlantAgreesWithTheAnalyticPlant) {
  double tracking = 0.0;
  // the same arm and law: both RK4, so they agree to integration round-off
  EXPECT_LT(analytic_vs_mujoco(false, &tracking), 1e-9);
  EXPECT_GT(tracking, 1e-3);  // the comparison is not of two motionless arms
  // with a time-varying perturbation MuJoCo holds qfrc_applied over each 0.1 ms step while the
  // analytic RK4 samples it at every stage: an O(h) difference, still far below the error
  EXPECT_LT(analytic_vs_mujoco(true), 1e-5);
}

// Runs a PD (gains kp, kp/10; `gravity` compensated by `gravity_model` when given) on `plant`
// along a sinusoid about `offset`, twice, and checks that the task-space error of every sample is
// p(q_d) − p(q) of the logged q_d and q by `kinematics`, bit for bit: in a first run and in a
// second one that reuses the reference's end-effector positions.
void expect_task_error_is_the_kinematics(std::unique_ptr<Plant> plant, RobotModel& kinematics,
                                         const Vector& offset, double kp,
                                         std::unique_ptr<RobotModel> gravity_model = nullptr) {
  const Eigen::Index n = offset.size();
  SinusoidParams sp;
  sp.offset = offset;
  sp.amplitude = Vector::Constant(n, 0.3);
  sp.omega = Vector::Constant(n, 2.0);
  sp.phase = Vector::Zero(n);
  SimulationParams p;
  p.sample_time = 1e-3;
  p.duration = 0.5;
  JointState x0(n);
  x0.q = offset;
  Simulator sim;
  ASSERT_FALSE(sim.configure(p, std::move(plant), std::make_unique<SinusoidTrajectory>(sp), x0));
  PdParams g;
  g.kp = Vector::Constant(n, kp);
  g.kd = Vector::Constant(n, kp / 10.0);
  g.gravity_compensation = gravity_model != nullptr;
  PdController pd;
  ASSERT_FALSE(pd.configure(g, std::move(gravity_model)));
  double largest = 0.0;
  for (int run = 0; run < 2; ++run) {
    const RunResult r = sim.run(pd);
    ASSERT_EQ(r.log.data.rows(), p.samples());
    const Eigen::Index ex = r.log.data.cols() - 3;
    ASSERT_EQ(r.log.columns[static_cast<std::size_t>(ex)], "ee_err_x");
    for (Eigen::Index k = 0; k < r.log.data.rows(); ++k) {
      Vector q(n), qd(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        q[i] = r.log.data(k, 1 + 4 * i);
        qd[i] = r.log.data(k, 2 + 4 * i);
      }
      const Eigen::Vector3d expected =
          kinematics.end_effector_position(qd) - kinematics.end_effector_position(q);
      for (Eigen::Index j = 0; j < 3; ++j)
        ASSERT_EQ(r.log.data(k, ex + j), expected[j]) << "run " << run << ", sample " << k;
      largest = std::max(largest, expected.norm());
    }
  }
  EXPECT_GT(largest, 1e-4);  // the arm tracks with an error: the check is not of zeros
}

TEST(Simulator, TaskErrorIsTheKinematicsOfTheLoggedJointsInEveryRun) {
  const PlanarArmParams arm = PlanarArmParams::uniform(3, 0.5, 2.0);
  PlanarArm kinematics(arm);
  expect_task_error_is_the_kinematics(
      std::make_unique<AnalyticPlant>(std::make_unique<PlanarArm>(arm)), kinematics,
      Vector::Constant(3, 0.2), 200.0);
}

// MuJoCo's plant reads the end effector off its own step (MujocoPlant::end_effector_from_step):
// the same numbers as the model's kinematics of the logged joints
TEST(Simulator, TaskErrorOfTheMujocoPlantIsTheKinematicsOfTheLoggedJoints) {
  const std::string panda = ROBOSMC_SOURCE_DIR "/robots/panda_arm_torque.xml";
  auto plant = std::make_unique<MujocoPlant>(MujocoModel::load(panda));
  ASSERT_TRUE(plant->end_effector_from_step());
  auto kinematics = MujocoModel::load(panda);
  expect_task_error_is_the_kinematics(std::move(plant), *kinematics,
                                      Vector{{0.0, -0.3, 0.0, -1.8, 0.0, 1.6, -0.8}}, 400.0,
                                      MujocoModel::load(panda));
}

TEST(Simulator, TheLoopDoesNotAllocatePerSample) {
  // a run allocates its log and buffers up front: the count must not grow with the duration
  auto count = [](double duration) {
    SimulationParams p;
    p.sample_time = 1e-3;
    p.duration = duration;
    p.sensors.position_noise_std = Vector::Constant(1, 1e-3);
    PerturbationParams d;
    d.kind = PerturbationKind::uniform;
    d.amplitude = Vector::Constant(1, 1.0);
    p.torque_disturbances.push_back(d);
    Simulator sim = make(p, rod());
    PdParams g;
    g.kp = Vector::Constant(1, 10.0);
    g.kd = Vector::Constant(1, 1.0);
    PdController c;
    (void)c.configure(g);
    test::AllocationScope scope(test::Uncounted::ignored);  // the log, up front
    sim.run(c);
    return scope.count();
  };
  EXPECT_EQ(count(0.5), count(2.0));
}

}  // namespace
}  // namespace robosmc
