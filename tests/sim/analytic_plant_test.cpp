// AnalyticPlant's integrators: dopri5 against closed forms of Coulomb friction (a stop, a
// breakaway inside a sample, a reversal), against its own solution at 1e-13 and RK4 at a tiny
// step, on the COMAU stand-in with friction under a tracking PD; and real-time safety.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "robosmc/model/comau_smart3.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "robosmc/sim/plant.hpp"
#include "support/alloc_counter.hpp"

namespace robosmc {
namespace {

// a torque disturbance d(t) = slope · t on every joint
class Ramp final : public ExternalInput {
 public:
  explicit Ramp(double slope) : slope_(slope) {}
  void evaluate(double t, const JointState&, Eigen::Ref<Vector> torque,
                Eigen::Ref<Vector>) const noexcept override {
    torque.array() += slope_ * t;
  }

 private:
  double slope_;
};
const Ramp kNone(0.0);

// one horizontal link (no gravity): J q̈ = τ + d − F_v q̇ − F_c sign(q̇), J = m l²/3 = 2/3
constexpr double kJ = 2.0 / 3.0;
std::unique_ptr<AnalyticPlant> rod(double fv, double fc, double tol = 1e-12) {
  PlanarArmParams p = PlanarArmParams::uniform(1, 1.0, 2.0);
  p.gravity = 0.0;
  p.viscous_friction = Vector::Constant(1, fv);
  p.coulomb_friction = Vector::Constant(1, fc);
  auto plant = std::make_unique<AnalyticPlant>(std::make_unique<PlanarArm>(p));
  EXPECT_FALSE(plant->set_timing(1e-3, 1));
  EXPECT_FALSE(plant->set_integrator({AnalyticIntegrator::Type::dopri5, tol}));
  return plant;
}

JointState state(double q, double v) {
  JointState x(1);
  x.q[0] = q;
  x.qdot[0] = v;
  return x;
}

// runs `samples` samples of h = 1 ms with the torque `tau`
void run(AnalyticPlant& plant, long samples, double tau, const ExternalInput& external = kNone,
         long first = 0) {
  const Vector u = Vector::Constant(plant.dof(), tau);
  for (long k = first; k < first + samples; ++k) plant.advance(1e-3 * double(k), u, external);
}

TEST(AnalyticPlantDopri5, ACoastingJointStopsWhereTheClosedFormSaysAndStaysStuckExactly) {
  // v(t) = (v0 + Fc/Fv) e^{−Fv t/J} − Fc/Fv until it stops at t_s = (J/Fv) ln(1 + Fv v0/Fc)
  const double fv = 0.8, fc = 1.5, v0 = 2.0;
  auto plant = rod(fv, fc);
  plant->reset(state(0.3, v0));
  run(*plant, 2000, 0.0);  // 2 s; it stops at 0.50 s
  const double ts = kJ / fv * std::log1p(fv * v0 / fc);
  const double qs = 0.3 + kJ / fv * (v0 + fc / fv) * (1.0 - std::exp(-fv * ts / kJ)) - fc / fv * ts;
  EXPECT_NEAR(plant->state().q[0], qs, 1e-10);
  EXPECT_EQ(plant->state().qdot[0], 0.0);  // held at rest, not chattering about it
  EXPECT_EQ(plant->friction_mode(0), 0.0);
  EXPECT_EQ(plant->counts().events, 1);
  const double q_stopped = plant->state().q[0];
  run(*plant, 500, 0.9 * fc, kNone, 2000);  // below the static friction: still stuck
  EXPECT_EQ(plant->state().q[0], q_stopped);
  EXPECT_EQ(plant->state().qdot[0], 0.0);
}

TEST(AnalyticPlantDopri5, ABreakawayInsideASampleIsLocatedAndTheSlideFollowsTheClosedForm) {
  // at rest, d(t) = A t: stuck until A t_b = F_c, then J v̇ = A t − F_c (no viscous friction):
  // v = (A/2J)(t − t_b)², q = q0 + (A/6J)(t − t_b)³
  const double fc = 1.0, slope = 3.0;
  const Ramp ramp(slope);
  auto plant = rod(0.0, fc);
  plant->reset(state(-0.2, 0.0));
  run(*plant, 1000, 0.0, ramp);  // t_b = 1/3 s lies inside sample 333
  const double tb = fc / slope, t = 1.0;
  EXPECT_NEAR(plant->state().q[0], -0.2 + slope / (6.0 * kJ) * std::pow(t - tb, 3), 1e-10);
  EXPECT_NEAR(plant->state().qdot[0], slope / (2.0 * kJ) * std::pow(t - tb, 2), 1e-10);
  EXPECT_EQ(plant->friction_mode(0), 1.0);
  EXPECT_EQ(plant->counts().events, 1);
}

TEST(AnalyticPlantDopri5, ADrivenJointReversesAtRestWhenTheTorqueExceedsTheFriction) {
  // τ = −3 F_c against v0 > 0: J v̇ = −4 F_c until it stops at t1 = J v0 / 4F_c, then it slides
  // back with J v̇ = −2 F_c
  const double fc = 0.5, v0 = 1.2, tau = -3.0 * fc;
  auto plant = rod(0.0, fc);
  plant->reset(state(0.0, v0));
  run(*plant, 1000, tau);
  const double t1 = kJ * v0 / (4.0 * fc), q1 = v0 * t1 / 2.0, dt = 1.0 - t1;
  EXPECT_NEAR(plant->state().q[0], q1 - fc / kJ * dt * dt, 1e-10);
  EXPECT_NEAR(plant->state().qdot[0], -2.0 * fc / kJ * dt, 1e-10);
  EXPECT_EQ(plant->friction_mode(0), -1.0);
  EXPECT_EQ(plant->counts().events, 1);  // the stop, resolved at once into the reversal
}

// the COMAU stand-in (Coulomb F_s = 10, 10, 3 N·m) under a PD tracking a slow sine with rests:
// sliding, stops, reversals and stuck spells on every joint
JointState comau_run(AnalyticIntegrator integrator, int substeps,
                     IntegratorCounts* counts = nullptr) {
  AnalyticPlant plant(std::make_unique<PlanarArm>(comau_smart3_params()));
  EXPECT_FALSE(plant.set_timing(1e-3, substeps));
  EXPECT_FALSE(plant.set_integrator(integrator));
  JointState x0(3);
  x0.q << 0.1, -0.2, 0.3;
  plant.reset(x0);
  Vector tau(3), g(3);
  PlanarArm model(comau_smart3_params());
  for (long k = 0; k < 3000; ++k) {
    const double t = 1e-3 * double(k);
    const double s = std::sin(2.0 * t);
    const Vector qd = x0.q + 0.3 * Vector{{s, -s, std::max(0.0, s)}};
    model.gravity(plant.state().q, g);
    tau = g + Vector{{400.0, 300.0, 40.0}}.cwiseProduct(qd - plant.state().q) -
          Vector{{40.0, 30.0, 4.0}}.cwiseProduct(plant.state().qdot);
    plant.advance(t, tau, kNone);
  }
  if (counts) *counts = plant.counts();
  return plant.state();
}

TEST(AnalyticPlantDopri5, ComauWithFrictionIsWithinTheToleranceOfItsReferenceSolution) {
  using T = AnalyticIntegrator::Type;
  IntegratorCounts counts, reference_counts;
  const JointState x = comau_run({T::dopri5, 1e-10}, 1, &counts);
  // the reference: 1e-13 and steps of at most 20 µs (50 per sample)
  const JointState ref = comau_run({T::dopri5, 1e-13}, 50, &reference_counts);
  EXPECT_LE((x.q - ref.q).cwiseAbs().maxCoeff(), 1e-9) << (x.q - ref.q).transpose();
  EXPECT_LE((x.qdot - ref.qdot).cwiseAbs().maxCoeff(), 1e-8) << (x.qdot - ref.qdot).transpose();
  EXPECT_GT(counts.events, 6);  // the run has its stops and reversals
  EXPECT_EQ(counts.events, reference_counts.events);
  EXPECT_EQ(counts.forced, 0);
  // RK4 at 10 substeps, which steps through sign(q̇) as it falls, is far off
  const JointState rk4 = comau_run({T::rk4, 1e-10}, 10);
  EXPECT_GT((rk4.q - ref.q).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(AnalyticPlantDopri5, WithoutFrictionItAgreesWithRk4AtATinyStep) {
  using T = AnalyticIntegrator::Type;
  PlanarArmParams p = PlanarArmParams::uniform(3, 0.5, 2.0);
  auto solve = [&p](AnalyticIntegrator integrator, int substeps) {
    AnalyticPlant plant(std::make_unique<PlanarArm>(p));
    EXPECT_FALSE(plant.set_timing(1e-3, substeps));
    EXPECT_FALSE(plant.set_integrator(integrator));
    JointState x0(3);
    x0.q << 0.5, -0.3, 0.8;
    x0.qdot << 1.0, 0.0, -2.0;
    plant.reset(x0);
    run(plant, 1000, 0.5);  // 1 s of swinging under gravity
    return plant.state();
  };
  const JointState x = solve({T::dopri5, 1e-12}, 1), rk4 = solve({T::rk4, 1e-12}, 400);
  EXPECT_LE((x.q - rk4.q).cwiseAbs().maxCoeff(), 1e-10) << (x.q - rk4.q).transpose();
  EXPECT_LE((x.qdot - rk4.qdot).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(AnalyticPlantDopri5, AdvanceDoesNotAllocateWithStuckAndSlidingJoints) {
  AnalyticPlant plant(std::make_unique<PlanarArm>(comau_smart3_params()));
  ASSERT_FALSE(plant.set_timing(1e-3, 1));
  ASSERT_FALSE(plant.set_integrator({AnalyticIntegrator::Type::dopri5, 1e-10}));
  plant.reset(JointState(3));
  // gravity compensated and 20 N·m more on joint 3: joints 1 and 2 stay stuck, joint 3 slides
  Vector tau(3), qdd(3);
  PlanarArm(comau_smart3_params()).gravity(Vector::Zero(3), tau);
  tau[2] += 20.0;
  test::AllocationScope scope;
  for (long k = 0; k < 200; ++k) plant.advance(1e-3 * double(k), tau, kNone);
  plant.acceleration(0.2, tau, kNone, qdd);
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_EQ(plant.friction_mode(0), 0.0);
  EXPECT_EQ(plant.friction_mode(1), 0.0);
  EXPECT_EQ(plant.friction_mode(2), 1.0);
  EXPECT_EQ(plant.state().q[0], 0.0);
  EXPECT_EQ(plant.state().q[1], 0.0);
  EXPECT_EQ(qdd[0], 0.0);
  EXPECT_GT(plant.state().qdot[2], 0.0);
  EXPECT_TRUE(plant.state().q.allFinite());
}

TEST(AnalyticPlantDopri5, AToleranceOutOfRangeIsRejectedNamingTheRule) {
  AnalyticPlant plant(std::make_unique<PlanarArm>(PlanarArmParams::uniform(1, 1.0, 1.0)));
  for (double tol : {0.0, -1e-9, 1e-2, std::nan("")}) {
    const MaybeError err = plant.set_integrator({AnalyticIntegrator::Type::dopri5, tol});
    ASSERT_TRUE(err) << tol;
    EXPECT_NE(err->message.find("must be in (0, 1e-3]"), std::string::npos) << err->message;
  }
  EXPECT_EQ(plant.integrator(), "rk4");
  EXPECT_FALSE(plant.set_integrator({AnalyticIntegrator::Type::dopri5, 1e-10}));
  EXPECT_EQ(plant.integrator(), "dopri5 (tolerance 1e-10)");
}

}  // namespace
}  // namespace robosmc
