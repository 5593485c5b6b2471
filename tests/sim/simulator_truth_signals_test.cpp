// The simulator's simulation-only truth signals (control/truth_signals.hpp): they see the true
// acceleration of the sample, and only a TruthSignalSource logs them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "robosmc/control/truth_signals.hpp"
#include "robosmc/control/zero_torque.hpp"
#include "robosmc/model/mujoco_model.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "robosmc/sim/simulator.hpp"
#include "support/sim_fixtures.hpp"
#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::hold;
using test::make;
using test::near;
using test::rod;

/// Logs the true acceleration as its truth signal.
class AccelerationProbe final : public Controller, public TruthSignalSource {
 public:
  void configure(Eigen::Index n) {
    set_dof(n);
    std::vector<std::string> names;
    for (Eigen::Index i = 1; i <= n; ++i) names.push_back("qdd_" + std::to_string(i));
    set_truth_signal_names(names);
  }
  std::string_view type() const noexcept override { return "probe"; }
  void truth_signals(const JointState&, const Vector& qddot, const Vector&,
                     Eigen::Ref<Vector> out) const noexcept override {
    out = qddot;
  }

 protected:
  void do_reset(const JointState&, double) noexcept override {}
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override {
    tau = Vector::Constant(in.measured.dof(), 2.0 * std::cos(3.0 * in.t));
    return Status::ok;
  }
};

TEST(Simulator, TruthSignalsSeeTheTrueAccelerationOfTheSample) {
  // rod (J = 1) with τ_k = 2 cos 3t_k held and a held uniform torque noise: q̈_k = τ_k + d_k
  SimulationParams p;
  p.sample_time = 1e-2;
  p.duration = 1.0;
  PerturbationParams d;
  d.kind = PerturbationKind::uniform;
  d.amplitude = Vector::Constant(1, 0.5);
  p.torque_disturbances.push_back(d);
  Simulator sim = make(p, rod());
  AccelerationProbe c;
  c.configure(1);
  const RunResult r = sim.run(c);
  const Eigen::Index qdd_1 = test::log_column(r.log, "qdd_1");
  // the held noise is recovered from the motion: q_{k+1} − q_k − v_k h = ½ q̈_k h²
  for (Eigen::Index k = 1; k + 1 < r.log.data.rows(); ++k) {
    const double h = p.sample_time;
    const double qdd = r.log.data(k, qdd_1);
    const double v =
        (r.log.data(k, 1) - r.log.data(k - 1, 1)) / h + 0.5 * r.log.data(k - 1, qdd_1) * h;
    EXPECT_TRUE(near(r.log.data(k + 1, 1) - r.log.data(k, 1) - v * h, 0.5 * qdd * h * h, {1e-12}));
    EXPECT_GT(std::abs(qdd - r.log.data(k, 4)), 0.0);  // the noise is in it, not just τ
  }
  // MuJoCo's qacc agrees with the analytic plant's on the same arm
  PlanarArmParams arm;
  arm.lengths = Eigen::Vector2d(1.0, 0.8);
  arm.masses = Eigen::Vector2d(2.0, 1.5);
  SimulationParams q = p;
  q.torque_disturbances.clear();
  JointState x0(2);
  x0.q << -1.0, 0.5;
  Simulator analytic, mujoco;
  ASSERT_FALSE(analytic.configure(q, std::make_unique<AnalyticPlant>(std::make_unique<PlanarArm>(arm)),
                                  hold(2), x0));
  ASSERT_FALSE(mujoco.configure(
      q, std::make_unique<MujocoPlant>(MujocoModel::load(ROBOSMC_SOURCE_DIR "/robots/planar2.xml")),
      hold(2), x0));
  AccelerationProbe c2;
  c2.configure(2);
  const RunResult ra = analytic.run(c2), rm = mujoco.run(c2);
  for (Eigen::Index k = 0; k < ra.log.data.rows(); ++k)
    for (const char* name : {"qdd_1", "qdd_2"}) {
      const Eigen::Index j = test::log_column(ra.log, name);
      EXPECT_TRUE(near(rm.log.data(k, j), ra.log.data(k, j), {1e-6, 1e-6})) << name << " k = " << k;
    }
}

// Truth columns come from a TruthSignalSource only, after the controller's own signals; a
// controller without the interface logs none.
TEST(Simulator, OnlyATruthSignalSourceLogsTruthColumns) {
  SimulationParams p;
  p.sample_time = 1e-2;
  p.duration = 0.1;
  Simulator sim = make(p, rod());
  AccelerationProbe probe;
  probe.configure(1);
  const RunResult with = sim.run(probe);
  EXPECT_EQ(with.log.columns, (std::vector<std::string>{"t", "q_1", "qd_1", "e_1", "tau_1", "qdd_1",
                                                        "ee_err_x", "ee_err_y", "ee_err_z"}));
  EXPECT_EQ(with.log.data.cols(), 9);
  ZeroTorqueController zero;
  ASSERT_FALSE(zero.configure(1));
  const RunResult without = sim.run(zero);
  EXPECT_EQ(without.log.columns, (std::vector<std::string>{"t", "q_1", "qd_1", "e_1", "tau_1",
                                                           "ee_err_x", "ee_err_y", "ee_err_z"}));
  EXPECT_EQ(without.log.data.cols(), 8);
  EXPECT_EQ(without.log.data.rows(), 10);
}

}  // namespace
}  // namespace robosmc
