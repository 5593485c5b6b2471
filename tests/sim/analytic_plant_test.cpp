// AnalyticPlant's integrators: dopri5 against closed forms of Coulomb friction (a stop, a
// breakaway inside a sample, a reversal), against its own solution at 1e-13 and RK4 at a tiny
// step, on the COMAU stand-in with friction under a tracking PD; and real-time safety.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <utility>
#include <vector>

#include "robosmc/model/comau_smart3.hpp"
#include "robosmc/model/edda.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "robosmc/model/siso_axis.hpp"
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
  EXPECT_EQ(plant->integrator_counts().events, 1);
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
  EXPECT_EQ(plant->integrator_counts().events, 1);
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
  EXPECT_EQ(plant->integrator_counts().events, 1);  // the stop, resolved at once into the reversal
}

// a plant under a gravity-compensated PD tracking a slow sine with rests (its positive half on the
// last joint): with Coulomb friction, sliding, stops, reversals and stuck spells on every joint
struct Tracking {
  std::function<std::unique_ptr<RobotModel>()> model;
  Vector q0, kp, kd;
  double amplitude = 0.3;
};

// the state after every sample: one row per sample
struct Path {
  Matrix q, qdot;
};

Path tracking_run(const Tracking& c, AnalyticIntegrator integrator, int substeps,
                  IntegratorCounts* counts = nullptr) {
  AnalyticPlant plant(c.model());
  EXPECT_FALSE(plant.set_timing(1e-3, substeps));
  EXPECT_FALSE(plant.set_integrator(integrator));
  JointState x0(c.q0.size());
  x0.q = c.q0;
  plant.reset(x0);
  const Eigen::Index n = c.q0.size();
  Vector tau(n), g(n), qd(n);
  const auto model = c.model();
  Path path{Matrix(3000, n), Matrix(3000, n)};
  for (long k = 0; k < 3000; ++k) {
    const double t = 1e-3 * double(k), s = std::sin(2.0 * t);
    for (Eigen::Index i = 0; i < n; ++i)
      qd[i] = c.q0[i] + c.amplitude * (i == n - 1 ? std::max(0.0, s) : (i % 2 ? -s : s));
    model->gravity(plant.state().q, g);
    tau = g + c.kp.cwiseProduct(qd - plant.state().q) - c.kd.cwiseProduct(plant.state().qdot);
    plant.advance(t, tau, kNone);
    path.q.row(k) = plant.state().q.transpose();
    path.qdot.row(k) = plant.state().qdot.transpose();
  }
  if (counts) *counts = plant.integrator_counts();
  return path;
}

const Tracking kComau{[] { return std::make_unique<PlanarArm>(comau_smart3_params()); },
                      Vector{{0.1, -0.2, 0.3}}, Vector{{400.0, 300.0, 40.0}},
                      Vector{{40.0, 30.0, 4.0}}};

Path comau_run(AnalyticIntegrator integrator, int substeps, IntegratorCounts* counts = nullptr) {
  return tracking_run(kComau, integrator, substeps, counts);
}

TEST(AnalyticPlantDopri5, EveryAnalyticPlantIsWithinTheToleranceOfItsReferenceSolution) {
  // at 1e-10 with steps up to h against 1e-13 with steps up to h/50, at every sample of 3 s
  using T = AnalyticIntegrator::Type;
  EddaParams galicki2;  // Galicki's experiment 2: 5 sign(q̇) on both joints
  galicki2.coulomb_friction = Vector::Constant(2, 5.0);
  PlanarArmParams planar = PlanarArmParams::uniform(2, 0.5, 2.0);
  planar.viscous_friction = Vector::Constant(2, 0.5);
  planar.coulomb_friction = Vector::Constant(2, 1.0);
  const std::vector<std::pair<const char*, Tracking>> cases = {
      {"comau_smart3", kComau},
      {"edda (Coulomb 5)",
       {[galicki2] { return std::make_unique<EddaModel>(galicki2); }, Vector{{-0.7, 0.7}},
        Vector{{200.0, 100.0}}, Vector{{20.0, 10.0}}}},
      {"edda",
       {[] { return std::make_unique<EddaModel>(); }, Vector{{-0.7, 0.7}}, Vector{{200.0, 100.0}},
        Vector{{20.0, 10.0}}}},
      {"siso_axis",
       {[] { return std::make_unique<SisoAxis>(SisoAxisParams{}); }, Vector{{0.0}}, Vector{{5e4}},
        Vector{{0.0}}}},
      {"planar_arm(2) with friction",
       {[planar] { return std::make_unique<PlanarArm>(planar); }, Vector{{0.2, 0.4}},
        Vector{{100.0, 50.0}}, Vector{{10.0, 5.0}}}}};
  for (const auto& [name, c] : cases) {
    IntegratorCounts counts, reference_counts;
    const Path x = tracking_run(c, {T::dopri5, 1e-10}, 1, &counts);
    const Path ref = tracking_run(c, {T::dopri5, 1e-13}, 50, &reference_counts);
    // the plants with Coulomb friction stop and reverse, at the same events in both runs
    const bool friction = c.model()->coulomb_friction().maxCoeff() > 0.0;
    EXPECT_EQ(counts.events > 0, friction) << name;
    EXPECT_EQ(counts.events, reference_counts.events) << name;
    EXPECT_LE((x.q - ref.q).cwiseAbs().maxCoeff(), 1e-9) << name;
    EXPECT_LE((x.qdot - ref.qdot).cwiseAbs().maxCoeff(), 1e-8) << name;
    EXPECT_EQ(counts.forced, 0) << name;
    std::cout << name << ": max over the samples |q − q_ref| "
              << (x.q - ref.q).cwiseAbs().maxCoeff() << " rad, " << counts.events
              << " friction events\n";
  }
}

TEST(AnalyticPlantDopri5, ComauWithFrictionIsWithinTheToleranceOfItsReferenceSolution) {
  using T = AnalyticIntegrator::Type;
  IntegratorCounts counts, reference_counts;
  const Path x = comau_run({T::dopri5, 1e-10}, 1, &counts);
  // the reference: 1e-13 and steps of at most 20 µs (50 per sample)
  const Path ref = comau_run({T::dopri5, 1e-13}, 50, &reference_counts);
  EXPECT_LE((x.q - ref.q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE((x.qdot - ref.qdot).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_GT(counts.events, 6);  // the run has its stops and reversals
  EXPECT_EQ(counts.events, reference_counts.events);
  EXPECT_EQ(counts.forced, 0);
  // RK4, which steps through sign(q̇) as it falls, is far off and converges only to first
  // order: ten times the substeps, about a tenth of the error. That it converges towards the
  // dopri5 solution is the check independent of dopri5 (the 1e-13 run shares its event logic)
  const double rk4_10 = (comau_run({T::rk4, 1e-10}, 10).q - ref.q).cwiseAbs().maxCoeff();
  const double rk4_100 = (comau_run({T::rk4, 1e-10}, 100).q - ref.q).cwiseAbs().maxCoeff();
  EXPECT_GT(rk4_10, 1e-6);
  EXPECT_GT(rk4_100, rk4_10 / 30.0);  // fourth order would be 1e4 times smaller
  EXPECT_LT(rk4_100, rk4_10);
  std::cout << "COMAU with friction, 3 s, max over the samples |q − q_ref| [rad]: dopri5 1e-10 "
            << (x.q - ref.q).cwiseAbs().maxCoeff() << " (" << double(counts.evaluations) / 3000.0
            << " evaluations per sample, " << counts.events << " friction events); RK4 x10 "
            << rk4_10 << ", x100 " << rk4_100 << "\n";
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
  std::cout << "3-link arm without friction, 1 s, max |q_dopri5(1e-12) − q_RK4(h/400)| [rad]: "
            << (x.q - rk4.q).cwiseAbs().maxCoeff() << "\n";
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
  const long evaluations = plant.integrator_counts().evaluations;
  plant.acceleration(0.2, tau, kNone, qdd);
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_EQ(plant.integrator_counts().evaluations, evaluations);  // a query, not a step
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
