// Bumpless changes (controller.hpp: blend_from_last_command(), take_over(); live_gains.hpp):
// the blend in closed form on PD, refused gains, no allocation on the control thread, and the
// switch from a homing PD to each paper's law on its plant (Wang's SISO axis, Galicki's EDDA,
// Ferrara's COMAU): the command at the switch moves by no more than one sample of the PD's own
// change, where a cold start of the same law jumps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "robosmc/control/ffotsmc_spo.hpp"
#include "robosmc/control/galicki_tsm.hpp"
#include "robosmc/control/live_gains.hpp"
#include "robosmc/control/pd.hpp"
#include "robosmc/control/suboptimal.hpp"
#include "robosmc/model/comau_smart3.hpp"
#include "robosmc/model/edda.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "robosmc/model/siso_axis.hpp"
#include "support/alloc_counter.hpp"
#include "support/float_build.hpp"

namespace robosmc {
namespace {

std::unique_ptr<PdController> pd(const Vector& kp, const Vector& kd,
                                 std::unique_ptr<RobotModel> gravity_model = nullptr) {
  auto c = std::make_unique<PdController>();
  const bool g = gravity_model != nullptr;
  EXPECT_FALSE(c->configure({kp, kd, g}, std::move(gravity_model)));
  return c;
}

// ---- the blend, in closed form ----------------------------------------------------------------

TEST(Bumpless, BlendKeepsTheLastCommandThenFadesTheOffsetLinearly) {
  // a fixed error e = 0.01 rad: PD's command is kp e, so every sample is known. The blend is
  // double arithmetic; the law's kp e is Real (float build: kp, e rounded, one product: 3 u
  // relative, on each of the two commands the blend combines)
  const double h = 1e-3, e = 0.01, T = 0.01;
  const double tol = 1e-12 + 6.0 * test::kRealRoundoff * 400.0 * e;
  JointState x(1);
  Reference r(1);
  r.q[0] = e;
  auto c = pd(Vector::Constant(1, 100.0), Vector::Zero(1));
  c->reset(x, 0.0);
  Vector tau(1);
  for (int k = 0; k < 5; ++k) ASSERT_EQ(c->update({k * h, x, r}, tau), Status::ok);
  EXPECT_NEAR(tau[0], 100.0 * e, tol);
  c->set_gains({Vector::Constant(1, 400.0), Vector::Zero(1)});
  c->blend_from_last_command(T);
  // t_s = 5 h: the offset 100 e − 400 e fades as 1 − (t − t_s)/T, gone from t_s + T on
  for (int k = 5; k < 25; ++k) {
    ASSERT_EQ(c->update({k * h, x, r}, tau), Status::ok);
    const double w = std::max(0.0, 1.0 - (k - 5) * h / T);
    EXPECT_NEAR(tau[0], 400.0 * e + w * (100.0 - 400.0) * e, tol) << "sample " << k;
  }
  EXPECT_NEAR(tau[0], 400.0 * e, tol);
  // without a blend (0, or not finite) the new gains act at once
  for (double none : {0.0, std::nan("")}) {
    c->set_gains({Vector::Constant(1, 50.0), Vector::Zero(1)});
    c->blend_from_last_command(none);
    static int k = 25;
    ASSERT_EQ(c->update({k++ * h, x, r}, tau), Status::ok);
    EXPECT_NEAR(tau[0], 50.0 * e, tol);
  }
  // reset() ends a blend
  c->blend_from_last_command(T);
  c->reset(x, 1.0);
  ASSERT_EQ(c->update({1.0, x, r}, tau), Status::ok);
  EXPECT_NEAR(tau[0], 50.0 * e, tol);
}

TEST(LiveGains, RefusedRequestsNameTheRuleAndChangeNothing) {
  auto c = pd(Vector::Constant(2, 100.0), Vector::Constant(2, 20.0));
  LiveGains<PdController> live(*c);
  auto err = live.request({Vector{{100.0, -1.0}}, Vector::Constant(2, 20.0)});
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("kp[1]"), std::string::npos) << err->message;
  err = live.request({Vector::Constant(3, 100.0), Vector::Constant(2, 20.0)});
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("kp"), std::string::npos) << err->message;
  EXPECT_TRUE(live.set_blend_time(-1.0));
  EXPECT_FALSE(live.apply());
  EXPECT_EQ(c->params().kp, Vector::Constant(2, 100.0));
  // and the papers' gains: Galicki's κ > 1 (Theorem 1), Wang's k3 > 0
  GalickiTsmGains g{1.0, 21.0, 16.0, 13.0, 1.0};
  err = g.validate(2);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("kappa"), std::string::npos) << err->message;
  FfotsmcSpoGains w{Vector::Constant(1, 10.0), Vector::Constant(1, 20.0), Vector::Constant(1, 0.35),
                    Vector::Zero(1)};
  err = w.validate(1);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("k3"), std::string::npos) << err->message;
}

TEST(LiveGains, ApplyAndUpdateAllocateNothing) {
  auto c = pd(Vector::Constant(7, 100.0), Vector::Constant(7, 20.0));
  LiveGains<PdController> live(*c);
  const JointState x(7);
  Reference r(7);
  r.q.setConstant(0.1);
  Vector tau(7);
  c->reset(x, 0.0);
  int applied = 0;
  for (int k = 0; k < 200; ++k) {
    if (k % 10 == 0) {  // the requesting side may allocate: outside the scope
      ASSERT_FALSE(live.request({Vector::Constant(7, 100.0 + k), Vector::Constant(7, 20.0)}));
    }
    test::AllocationScope scope;
    applied += live.apply();
    ASSERT_EQ(c->update({k * 1e-3, x, r}, tau), Status::ok);
    ASSERT_EQ(scope.count(), 0u) << "sample " << k;
  }
  EXPECT_EQ(applied, 20);
  EXPECT_EQ(live.applied(), 20);
  EXPECT_EQ(c->params().kp[0], 290.0);
}

// ---- the switch from a homing PD, on each paper's plant -------------------------------------

// The plant integrated at h/10 (semi-implicit Euler), `first` until sample k_switch, `second`
// from there: taking over (take_over()) or, for the comparison, started cold (reset()).
struct SwitchRun {
  std::vector<Vector> tau;  // the command per sample
  std::vector<double> error;  // max_i |q_i − q_d,i| per sample
  bool seeded = false;
};

SwitchRun run_switch(RobotModel& plant, double h, int steps, int k_switch, Controller& first,
                     Controller& second, bool take_over, double blend_time,
                     const std::function<void(double, Reference&)>& reference,
                     const JointState& x0, const std::function<void(int)>& each = {}) {
  const Eigen::Index n = plant.dof();
  JointState x = x0;
  Reference r(n);
  Vector tau = Vector::Zero(n), qdd(n);
  SwitchRun out;
  first.reset(x, 0.0);
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    reference(t, r);
    Controller* c = k < k_switch ? &first : &second;
    if (k == k_switch) {
      if (take_over)
        out.seeded = second.take_over(x, t, tau, blend_time);
      else
        second.reset(x, t);
    }
    const Status st = c->update({t, x, r}, tau);
    EXPECT_TRUE(st == Status::ok || st == Status::saturated) << to_string(st) << " at " << t;
    if (each) each(k);
    out.tau.push_back(tau);
    out.error.push_back((x.q - r.q).cwiseAbs().maxCoeff());
    for (int i = 0; i < 10; ++i) {
      plant.forward_dynamics(x.q, x.qdot, tau, qdd);
      x.qdot += 0.1 * h * qdd;
      x.q += 0.1 * h * x.qdot;
    }
  }
  return out;
}

// the largest per-joint |Δτ| between samples k−1 and k
double step_change(const SwitchRun& run, int k) {
  return (run.tau[k] - run.tau[k - 1]).cwiseAbs().maxCoeff();
}

// a law's normal change: the largest |Δτ| of a sample over the 100 before sample `end`
double normal_change(const SwitchRun& run, int end) {
  double m = 0.0;
  for (int k = end - 100; k < end; ++k) m = std::max(m, step_change(run, k));
  return m;
}

struct SwitchCase {
  std::string name;
  RobotModel& plant;
  double h;
  std::function<std::unique_ptr<Controller>()> make_pd, make_law;
  std::function<void(double, Reference&)> reference;
  JointState x0;
  bool seeds;  // the law has a command integrator take_over() seeds
};

void check_switch(const SwitchCase& sc) {
  const int k_switch = static_cast<int>(std::lround(1.0 / sc.h));  // at t = 1 s
  const int steps = k_switch + static_cast<int>(std::lround(0.5 / sc.h));
  const double blend = 0.1;
  auto pd_a = sc.make_pd(), law_a = sc.make_law();
  auto pd_b = sc.make_pd(), law_b = sc.make_law();
  auto pd_c = sc.make_pd(), law_c = sc.make_law();
  const SwitchRun over = run_switch(sc.plant, sc.h, steps, k_switch, *pd_a, *law_a, true, blend,
                                    sc.reference, sc.x0);
  const SwitchRun unblended = run_switch(sc.plant, sc.h, steps, k_switch, *pd_b, *law_b, true,
                                         0.0, sc.reference, sc.x0);
  const SwitchRun cold = run_switch(sc.plant, sc.h, steps, k_switch, *pd_c, *law_c, false, 0.0,
                                    sc.reference, sc.x0);
  const double normal = normal_change(over, k_switch);  // the PD's
  const double law_normal = normal_change(over, steps);  // the new law's, after the blend
  const double jump = step_change(over, k_switch);
  double during = 0.0;  // the largest change of a sample while the blend fades
  for (int k = k_switch + 1; k < k_switch + static_cast<int>(blend / sc.h); ++k)
    during = std::max(during, step_change(over, k));
  std::printf("%s: largest change per sample: PD %.3g N·m, the law %.3g N·m; at the switch: "
              "taken over %.3g (seeded: %s; without the blend %.3g), cold start %.3g; largest per "
              "sample while blending %.3g; |e| at the switch %.3g rad, at the end %.3g rad\n",
              sc.name.c_str(), normal, law_normal, jump, over.seeded ? "yes" : "no",
              step_change(unblended, k_switch), step_change(cold, k_switch), during,
              over.error[k_switch], over.error.back());
  EXPECT_EQ(over.seeded, sc.seeds);
  EXPECT_EQ(unblended.seeded, sc.seeds);
  // the contract: the switch moves the command by at most one sample's normal change
  EXPECT_LE(jump, normal) << sc.name;
  // and what it prevents: the same law started cold jumps by more than that
  EXPECT_GT(step_change(cold, k_switch), 10.0 * normal) << sc.name;
  // a seeded law continues the command on its own, without a blend too: its first step is
  // one of its normal ones (SSOSM's bang-bang w moves u by h U_max every sample)
  if (sc.seeds) {
    EXPECT_LE(step_change(unblended, k_switch), 2.0 * std::max(normal, law_normal)) << sc.name;
  }
  // the law tracks after the switch: at most its error at the switch, and finite
  EXPECT_TRUE(std::isfinite(over.error.back()));
  EXPECT_LE(over.error.back(), std::max(over.error[k_switch], 1e-3)) << sc.name;
}

std::unique_ptr<FfotsmcSpoController> ffotsmcspo_for_the_axis() {
  FfotsmcSpoParams p;
  EXPECT_FALSE(FfotsmcSpoParams::preset("FFOTSMCSPO", 1, p));
  p.m_o = Vector::Constant(1, 6.7);  // the axis's own m and c: the SPO's model is exact
  p.c_o = Vector::Constant(1, 2400.0);
  auto c = std::make_unique<FfotsmcSpoController>();
  EXPECT_FALSE(c->configure(p));
  return c;
}

void sine_reference(double t, Reference& r) {
  r.q[0] = 0.1 * std::sin(2.0 * t);
  r.qdot[0] = 0.2 * std::cos(2.0 * t);
  r.qddot[0] = -0.4 * std::sin(2.0 * t);
  r.qdddot[0] = -0.8 * std::cos(2.0 * t);
}

TEST(Bumpless, PdToFfotsmcSpoOnTheSisoAxis) {
  SisoAxis axis(SisoAxisParams{});
  SwitchCase sc{"pd -> ffotsmc_spo (SISO axis)",
                axis,
                1e-3,
                [] { return pd(Vector::Constant(1, 2e5), Vector::Constant(1, 2e3)); },
                [] { return std::unique_ptr<Controller>(ffotsmcspo_for_the_axis()); },
                sine_reference,
                JointState(1),
                false};
  check_switch(sc);
}

TEST(Bumpless, TheSpoIsToldTheBlendedCommand) {
  // the axis has no perturbation and the SPO its exact model: Ψ = 0. Were the SPO told the
  // law's own command while the plant gets the blended one, it would see the offset (40 N·m
  // here) as a perturbation (Ψ̂ reached 5 rad/s² in the blend before command_applied())
  SisoAxis axis(SisoAxisParams{});
  auto first = pd(Vector::Constant(1, 2e5), Vector::Constant(1, 2e3));
  auto law = ffotsmcspo_for_the_axis();
  Vector sig(2);  // s, Ψ̂
  double psi_max = 0.0;
  (void)run_switch(axis, 1e-3, 1200, 1000, *first, *law, true, 0.1, sine_reference,
                   JointState(1), [&](int k) {
                     if (k < 1000) return;
                     law->signals(sig);
                     psi_max = std::max(psi_max, std::abs(sig[1]));
                   });
  std::printf("max |psi_hat| over the blend and after it: %.3g rad/s^2\n", psi_max);
  EXPECT_LT(psi_max, 0.5);
}

TEST(Bumpless, PdToGalickiTsmOnEdda) {
  EddaModel edda;
  SwitchCase sc{"pd -> galicki_tsm (EDDA)",
                edda,
                1e-4,
                [] {
                  return pd(Vector::Constant(2, 400.0), Vector::Constant(2, 40.0),
                            std::make_unique<EddaModel>());
                },
                [] {
                  GalickiTsmParams p;
                  p.sample_time = 1e-4;
                  auto c = std::make_unique<GalickiTsmController>();
                  EXPECT_FALSE(c->configure(p, std::make_unique<EddaModel>()));
                  return std::unique_ptr<Controller>(std::move(c));
                },
                [](double t, Reference& r) {  // Galicki's experiments: (cos t, sin t)
                  r.q = Vector{{std::cos(t), std::sin(t)}};
                  r.qdot = Vector{{-std::sin(t), std::cos(t)}};
                  r.qddot = Vector{{-std::cos(t), -std::sin(t)}};
                  r.qdddot = Vector{{std::sin(t), -std::cos(t)}};
                },
                [] {
                  JointState x(2);
                  x.q = Vector{{1.0, 0.0}};
                  return x;
                }(),
                true};
  check_switch(sc);
}

TEST(Bumpless, PdToSsosmOnComau) {
  PlanarArm arm(comau_smart3_params());
  SwitchCase sc{"pd -> ssosm (COMAU)",
                arm,
                1e-3,
                [] {
                  return pd(Vector{{4000.0, 4000.0, 400.0}}, Vector{{400.0, 400.0, 40.0}},
                            std::make_unique<PlanarArm>(comau_smart3_params()));
                },
                [] {
                  auto c = std::make_unique<SuboptimalController>(SuboptimalVariant::plain);
                  EXPECT_FALSE(c->configure(SuboptimalParams::table_one(),
                                            std::make_unique<PlanarArm>(comau_smart3_params()),
                                            1e-3));
                  return std::unique_ptr<Controller>(std::move(c));
                },
                [](double t, Reference& r) {
                  const Vector a{{0.3, 0.2, -0.2}};
                  r.q = a * std::sin(t);
                  r.qdot = a * std::cos(t);
                  r.qddot = -a * std::sin(t);
                  r.qdddot = -a * std::cos(t);
                },
                JointState(3),
                true};
  check_switch(sc);
}

TEST(Bumpless, TakeOverIgnoresACommandOfTheWrongSize) {
  auto c = pd(Vector::Constant(2, 100.0), Vector::Constant(2, 20.0));
  const JointState x(2);
  Reference r(2);
  r.q.setConstant(0.1);
  EXPECT_FALSE(c->take_over(x, 0.0, Vector::Constant(3, 1.0), 0.1));
  Vector tau(2);
  ASSERT_EQ(c->update({0.0, x, r}, tau), Status::ok);
  // no blend from a command it could not take: PD's own 100 × 0.1 (to Real's rounding)
  EXPECT_LT((tau - Vector::Constant(2, 10.0)).cwiseAbs().maxCoeff(),
            1e-12 + 6.0 * test::kRealRoundoff * 10.0);
}

}  // namespace
}  // namespace robosmc
