// Saturation-aware integrators (control/anti_windup.hpp) in the three papers' laws: the shared
// rules in closed form, each mode's integrator on a tiny open-loop case, bit-identity without
// limits, no allocation in update() while saturated, refused settings, and the recovery after a
// long saturation on the papers' plants (COMAU for Ferrara, the SISO axis for Wang).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "robosmc/control/anti_windup.hpp"
#include "robosmc/control/ffotsmc_spo.hpp"
#include "robosmc/control/galicki_tsm.hpp"
#include "robosmc/control/suboptimal.hpp"
#include "robosmc/model/comau_smart3.hpp"
#include "robosmc/model/edda.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "robosmc/model/siso_axis.hpp"
#include "support/alloc_counter.hpp"

namespace robosmc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool mentions(const MaybeError& err, const std::string& text) {
  return err && err->message.find(text) != std::string::npos;
}

// ---- the shared rules ----------------------------------------------------------------------

TEST(AntiWindup, SaturateClipsEachJointToItsLimit) {
  Vector tau{{3.0, -5.0, 0.5}};
  EXPECT_TRUE(saturate(Vector{{2.0, 4.0, kInf}}, tau));
  EXPECT_EQ(tau, (Vector{{2.0, -4.0, 0.5}}));
  EXPECT_FALSE(saturate(Vector{{2.0, 4.0, kInf}}, tau));  // already within
  Vector untouched{{1e9}};
  EXPECT_FALSE(saturate(Vector(), untouched));  // no limits
  EXPECT_EQ(untouched[0], 1e9);
}

TEST(AntiWindup, ClampHoldsOnlyBeyondTheLimitAndPushingOutward) {
  EXPECT_TRUE(clamp_holds(5.0, 4.0, 1.0));     // beyond +4, pushed up
  EXPECT_TRUE(clamp_holds(-5.0, 4.0, -1.0));   // beyond −4, pushed down
  EXPECT_FALSE(clamp_holds(5.0, 4.0, -1.0));   // beyond, but pulled back in
  EXPECT_FALSE(clamp_holds(3.0, 4.0, 1.0));    // within the limit
  EXPECT_FALSE(clamp_holds(5.0, kInf, 1.0));   // no limit on the joint
}

TEST(AntiWindup, BadSettingsAreRefusedWithTheRuleNamed) {
  EXPECT_TRUE(mentions(validate_anti_windup(Vector{{1.0}}, AntiWindup::none, 0.0, 1e-3, 2),
                       "torque_limit"));
  EXPECT_TRUE(mentions(
      validate_anti_windup(Vector{{1.0, -2.0}}, AntiWindup::clamp, 0.0, 1e-3, 2),
      "torque_limit[1] = -2 must be > 0"));
  EXPECT_TRUE(mentions(
      validate_anti_windup(Vector{{1.0, 2.0}}, AntiWindup::back_calculation, 0.0, 1e-3, 2),
      "anti_windup_gain"));
  EXPECT_TRUE(mentions(
      validate_anti_windup(Vector{{1.0, 2.0}}, AntiWindup::back_calculation, 2000.0, 1e-3, 2),
      "must be <= 1/sample_time = 1000"));
  EXPECT_FALSE(validate_anti_windup(Vector{{1.0, kInf}}, AntiWindup::back_calculation, 1000.0,
                                    1e-3, 2));
  // each law passes the check on, and Wang's refuses back_calculation by name
  GalickiTsmParams g;
  g.torque_limit = Vector{{10.0, 0.0}};
  EXPECT_TRUE(mentions(g.validate(2), "torque_limit[1] = 0"));
  SuboptimalParams s = SuboptimalParams::table_one();
  s.torque_limit = Vector::Constant(3, 100.0);
  s.anti_windup = AntiWindup::back_calculation;
  s.anti_windup_gain = -1.0;
  EXPECT_TRUE(mentions(s.validate(3), "anti_windup_gain"));
  FfotsmcSpoParams w;
  ASSERT_FALSE(FfotsmcSpoParams::preset("FFOTSMCSPO", 1, w));
  w.torque_limit = Vector::Constant(1, 100.0);
  w.anti_windup = AntiWindup::back_calculation;
  EXPECT_TRUE(mentions(w.validate(1), "back_calculation is not offered by ffotsmc_spo"));
}

// ---- a small closed loop: the plant integrated at h/10, the command clipped at the plant ----

struct Loop {
  RobotModel& plant;
  double h;
  std::function<void(double, Reference&)> reference;
  std::function<Vector(double, const JointState&)> disturbance;  // torque on the plant [N·m]

  // |e(t)| per sample (the largest joint) and the worst status seen; runs `steps` samples
  std::vector<double> run(Controller& c, const JointState& x0, int steps,
                          Status* worst_status = nullptr, const std::function<void(int)>& each = {}) {
    const Eigen::Index n = plant.dof();
    JointState x = x0;
    Reference r(n);
    Vector tau(n), qdd(n), applied(n);
    c.reset(x, 0.0);
    std::vector<double> e;
    Status worst_seen = Status::ok;
    for (int k = 0; k < steps; ++k) {
      const double t = k * h;
      reference(t, r);
      worst_seen = worst(worst_seen, c.update({t, x, r}, tau));
      if (each) each(k);
      e.push_back((x.q - r.q).cwiseAbs().maxCoeff());
      applied = tau;
      (void)saturate(plant.torque_limit(), applied);
      applied += disturbance(t, x);
      for (int i = 0; i < 10; ++i) {  // semi-implicit Euler at h/10
        plant.forward_dynamics(x.q, x.qdot, applied, qdd);
        x.qdot += 0.1 * h * qdd;
        x.q += 0.1 * h * x.qdot;
      }
    }
    if (worst_status) *worst_status = worst_seen;
    return e;
  }
};

// the largest |e| after sample k0, and the time after k0 from which |e| stays <= band
struct Recovery {
  double max_error, time;
};
Recovery recovery(const std::vector<double>& e, std::size_t k0, double h, double band) {
  Recovery r{0.0, 0.0};
  for (std::size_t k = k0; k < e.size(); ++k) {
    r.max_error = std::max(r.max_error, e[k]);
    if (e[k] > band) r.time = (static_cast<double>(k - k0) + 1.0) * h;
  }
  if (e.back() > band) r.time = kInf;
  return r;
}

// ---- Ferrara 2015: u = ∫w (39) on the COMAU stand-in ------------------------------------------

PlanarArmParams comau_with_limits() {
  PlanarArmParams p = comau_smart3_params();
  p.torque_limit = Vector{{400.0, 250.0, 60.0}};  // as scenarios/ferrara2015/comau_windup.yaml
  return p;
}

std::unique_ptr<SuboptimalController> ssosm(AntiWindup mode, bool limits, double gain = 10.0) {
  SuboptimalParams p = SuboptimalParams::table_one();
  if (limits) p.torque_limit = comau_with_limits().torque_limit;
  p.anti_windup = mode;
  p.anti_windup_gain = gain;
  auto c = std::make_unique<SuboptimalController>(SuboptimalVariant::plain);
  EXPECT_FALSE(c->configure(p, std::make_unique<PlanarArm>(comau_smart3_params()), 1e-3));
  return c;
}

// the cubic (0,0,0) -> (π/6, π/4, −π/4) in 2 s and the blocked arm: −1.1 × the limits on
// [0.5, 1.5] s, as the bundled scenario
Loop comau_loop(PlanarArm& arm) {
  return Loop{arm, 1e-3,
              [](double t, Reference& r) {
                const Vector q1{{M_PI / 6, M_PI / 4, -M_PI / 4}};
                const double s = std::min(t / 2.0, 1.0);
                r.q = q1 * (3 * s * s - 2 * s * s * s);
                r.qdot = t < 2.0 ? Vector(q1 * (6 * s - 6 * s * s) / 2.0) : Vector::Zero(3);
                r.qddot = t < 2.0 ? Vector(q1 * (6 - 12 * s) / 4.0) : Vector::Zero(3);
                r.qdddot = t < 2.0 ? Vector(q1 * (-12.0 / 8.0)) : Vector::Zero(3);
              },
              [](double t, const JointState&) {
                return t >= 0.5 && t < 1.5 ? Vector(-1.1 * Vector{{400.0, 250.0, 60.0}})
                                           : Vector(Vector::Zero(3));
              }};
}

TEST(SuboptimalAntiWindup, ProtectedRecoveryAfterABlockedArmBeatsTheUnprotectedLaw) {
  PlanarArm arm(comau_with_limits());
  Loop loop = comau_loop(arm);
  const JointState x0(3);
  const int steps = 3500;  // 3.5 s
  const std::size_t release = 1500;
  Recovery r[3];
  const AntiWindup modes[3] = {AntiWindup::none, AntiWindup::clamp, AntiWindup::back_calculation};
  for (int m = 0; m < 3; ++m) {
    auto c = ssosm(modes[m], true);
    Status st = Status::ok;
    r[m] = recovery(loop.run(*c, x0, steps, &st), release, 1e-3, 1e-2);
    EXPECT_EQ(st, Status::saturated);
    std::printf("ssosm %-16s after the push: max|e| %.4g rad, back within 0.01 rad after %.3g s\n",
                std::string(to_string(modes[m])).c_str(), r[m].max_error, r[m].time);
  }
  // unprotected, u wound up over the 1 s push flings the arm away; protected, it comes back
  EXPECT_GT(r[0].max_error, 1.0);
  EXPECT_EQ(r[0].time, kInf);
  for (int m = 1; m < 3; ++m) {
    EXPECT_LT(r[m].max_error, 0.5 * r[0].max_error);
    EXPECT_LT(r[m].time, 2.0);
  }
}

TEST(SuboptimalAntiWindup, ClampHoldsUWhileSaturatedOutwardAndBackCalculationBleedsIt) {
  // open loop: the arm held at rest far from a constant reference, so w keeps its sign after t0
  PlanarArm model(comau_smart3_params());
  const JointState x(3);
  Reference r(3);
  r.q = Vector{{1.0, 1.0, 1.0}};
  Vector tau(3);
  for (AntiWindup mode : {AntiWindup::none, AntiWindup::clamp, AntiWindup::back_calculation}) {
    auto c = ssosm(mode, true, 1000.0);  // back_calculation with k_aw h = 1
    Vector signals(static_cast<Eigen::Index>(c->signal_names().size()));
    c->reset(x, 0.0);
    Vector u_prev = Vector::Zero(3);
    int held = 0;
    for (int k = 0; k < 400; ++k) {
      (void)c->update({k * 1e-3, x, r}, tau);
      c->signals(signals);
      const Vector u = signals.segment(12, 3);  // u_i (s, xi1, xi_max, sdot_hat, u)
      if (k > 150 && mode == AntiWindup::clamp) {
        EXPECT_EQ(u, u_prev) << "sample " << k;  // held: τ at its limit, w pushing outward
        ++held;
      }
      if (k > 150 && mode == AntiWindup::none) {
        EXPECT_NE(u, u_prev);
      }
      u_prev = u;
    }
    if (mode == AntiWindup::clamp) {
      EXPECT_GT(held, 0);
    }
    // every mode clips the command to the limits
    EXPECT_TRUE((tau.cwiseAbs().array() <= comau_with_limits().torque_limit.array()).all());
    if (mode == AntiWindup::back_calculation) {
      // k_aw h = 1: u moves by B⁻¹(τ − τ_u) each sample, so B u + n̂ is back at the limit
      Matrix B(3, 3);
      model.mass_matrix(x.q, B);
      Vector n_hat(3);
      model.bias(x.q, x.qdot, n_hat);
      const Vector tau_next = B * u_prev + n_hat;
      EXPECT_LT((tau_next.cwiseAbs() - comau_with_limits().torque_limit).maxCoeff(), 1e-6 * 400);
    }
  }
}

// ---- Galicki 2015: v = ∫v̇ (17) and the manifold's ∫w (12) on EDDA ---------------------------

std::unique_ptr<GalickiTsmController> galicki(AntiWindup mode, const Vector& limits,
                                              double gain = 10.0) {
  GalickiTsmParams p;
  p.sample_time = 1e-4;
  p.torque_limit = limits;
  p.anti_windup = mode;
  p.anti_windup_gain = gain;
  auto c = std::make_unique<GalickiTsmController>();
  EXPECT_FALSE(c->configure(p, std::make_unique<EddaModel>()));
  return c;
}

TEST(GalickiAntiWindup, EachModeIntegratesAsDefinedOnAnOpenLoopSaturation) {
  // the arm held at rest far from the reference: v̇ keeps pushing the command past 5 N·m
  const JointState x(2);
  Reference r(2);
  r.q = Vector{{1.0, 1.0}};
  Vector tau(2);
  const Vector limit = Vector::Constant(2, 5.0);
  for (AntiWindup mode : {AntiWindup::none, AntiWindup::clamp, AntiWindup::back_calculation}) {
    auto c = galicki(mode, limit, 1e4);  // back_calculation with k_aw h = 1
    c->reset(x, 0.0);
    robosmc::RealVector v_prev = c->v();  // the law's state is Real
    int held = 0, saturated = 0;
    for (int k = 0; k < 300; ++k) {
      saturated += c->update({k * 1e-4, x, r}, tau) == Status::saturated;
      EXPECT_TRUE((tau.cwiseAbs().array() <= 5.0).all());
      for (Eigen::Index i = 0; i < 2; ++i) {
        const bool beyond = std::abs(c->v()[i]) >= 5.0 || std::abs(v_prev[i]) >= 5.0;
        if (mode == AntiWindup::clamp && c->v()[i] == v_prev[i]) ++held;
        if (mode == AntiWindup::back_calculation && beyond) {
          EXPECT_LE(std::abs(c->v()[i]), 5.0 + 1e-12);  // v = sat(v + h v̇) exactly
        }
      }
      v_prev = c->v();
    }
    EXPECT_GT(saturated, 100) << to_string(mode);
    if (mode == AntiWindup::clamp) {
      EXPECT_GT(held, 100);
    }
    // unprotected, v winds up far beyond the limit
    if (mode == AntiWindup::none) {
      EXPECT_GT(c->v().cwiseAbs().maxCoeff(), 20.0);
    }
    if (mode != AntiWindup::none) {
      EXPECT_LT(c->v().cwiseAbs().maxCoeff(), 5.0 + 1.0);
    }
  }
}

TEST(GalickiAntiWindup, ProtectedRecoveryAfterAHeldBackArmBeatsTheUnprotectedLaw) {
  // scenarios/galicki2015/experiment1_windup.yaml: experiment 1 (D = −2(q − q(0)) − 2q̇ on the
  // left, so +2(q − q(0)) + 2q̇ on the torque side), limits (80, 40) N·m, (−45, −22) N·m on [2, 4] s
  EddaParams ep;
  ep.torque_limit = Vector{{80.0, 40.0}};
  EddaModel edda(ep);
  JointState x0(2);
  x0.q = Vector{{-M_PI / 4, M_PI / 4}};
  const Vector q0 = x0.q;
  Loop loop{edda, 1e-4,
            [](double t, Reference& r) {
              r.q = Vector{{std::cos(t), std::sin(t)}};
              r.qdot = Vector{{-std::sin(t), std::cos(t)}};
              r.qddot = Vector{{-std::cos(t), -std::sin(t)}};
              r.qdddot = Vector{{std::sin(t), -std::cos(t)}};
            },
            [q0](double t, const JointState& x) {
              Vector d = 2.0 * (x.q - q0) + 2.0 * x.qdot;  // experiment 1's D
              if (t >= 2.0 && t < 4.0) d += Vector{{-45.0, -22.0}};
              return d;
            }};
  const int steps = 45000;  // 4.5 s
  Recovery r[3];
  const AntiWindup modes[3] = {AntiWindup::none, AntiWindup::clamp, AntiWindup::back_calculation};
  for (int m = 0; m < 3; ++m) {
    auto c = galicki(modes[m], ep.torque_limit);
    Status st = Status::ok;
    r[m] = recovery(loop.run(*c, x0, steps, &st), 40000, 1e-4, 1e-3);
    EXPECT_EQ(st, Status::saturated);
    std::printf("galicki_tsm %-16s after the push: max|e| %.4g rad, within 1 mrad after %.3g s\n",
                std::string(to_string(modes[m])).c_str(), r[m].max_error, r[m].time);
  }
  for (int m = 1; m < 3; ++m) {
    EXPECT_LT(r[m].max_error, r[0].max_error);
    EXPECT_LE(r[m].time, r[0].time);
  }
}

// ---- without limits, or with +inf ones, every law is the law without the feature -------------

TEST(AntiWindup, InfiniteOrNoLimitsLeaveEveryLawBitIdentical) {
  EddaModel edda;
  Loop g_loop{edda, 1e-4,
              [](double t, Reference& r) {
                r.q = Vector{{std::cos(t), std::sin(t)}};
                r.qdot = Vector{{-std::sin(t), std::cos(t)}};
                r.qddot = Vector{{-std::cos(t), -std::sin(t)}};
                r.qdddot = Vector{{std::sin(t), -std::cos(t)}};
              },
              [](double, const JointState&) { return Vector(Vector::Zero(2)); }};
  JointState x0(2);
  x0.q = Vector{{-M_PI / 4, M_PI / 4}};
  auto plain = galicki(AntiWindup::none, Vector());
  const auto e_plain = g_loop.run(*plain, x0, 2000);
  for (AntiWindup mode : {AntiWindup::clamp, AntiWindup::back_calculation})
    for (const Vector& limits : {Vector(), Vector(Vector::Constant(2, kInf))}) {
      auto c = galicki(mode, limits);
      EXPECT_EQ(g_loop.run(*c, x0, 2000), e_plain) << to_string(mode) << " " << limits.size();
    }

  PlanarArm arm(comau_smart3_params());
  Loop f_loop = comau_loop(arm);
  f_loop.disturbance = [](double, const JointState&) { return Vector(Vector::Zero(3)); };
  const JointState z(3);
  auto s_plain = ssosm(AntiWindup::none, false);
  const auto e_s = f_loop.run(*s_plain, z, 1500);
  for (AntiWindup mode : {AntiWindup::clamp, AntiWindup::back_calculation}) {
    auto c = ssosm(mode, false);
    EXPECT_EQ(f_loop.run(*c, z, 1500), e_s) << to_string(mode);
  }
}

// ---- Wang 2020: the reaching operator D^{2−β−α} fed a held input (clamp) ----------------------

std::unique_ptr<FfotsmcSpoController> wang(AntiWindup mode, double limit) {
  FfotsmcSpoParams p;
  EXPECT_FALSE(FfotsmcSpoParams::preset("FFOTSMCSPO", 1, p));
  p.m_o = Vector::Constant(1, 6.7);
  p.c_o = Vector::Constant(1, 2400.0);
  p.epsilon0 = Vector::Constant(1, 1e-3);
  p.g1 = Vector::Constant(1, 1.0);
  p.g2 = Vector::Constant(1, 400.0);
  p.memory = FractionalMemory::full;
  p.memory_duration = 8.0;
  if (std::isfinite(limit)) p.torque_limit = Vector::Constant(1, limit);
  p.anti_windup = mode;
  auto c = std::make_unique<FfotsmcSpoController>();
  EXPECT_FALSE(c->configure(p));
  return c;
}

TEST(FfotsmcSpoAntiWindup, ClampShortensTheRecoveryAfterAPushBeyondTheLimit) {
  // scenarios/wang2020/siso_axis_windup.yaml: x_d = 0, 300 N·m limit, −600 N·m on [1, 3] s
  SisoAxisParams sp;
  sp.torque_limit = 300.0;
  SisoAxis axis(sp);
  Loop loop{axis, 1e-3, [](double, Reference&) {},
            [](double t, const JointState&) {
              return Vector(Vector::Constant(1, 10.0 * std::sin(10.0 * t) +
                                                    (t >= 1.0 && t < 3.0 ? -600.0 : 0.0)));
            }};
  const JointState x0(1);
  auto none = wang(AntiWindup::none, 300.0);
  auto clamp = wang(AntiWindup::clamp, 300.0);
  const auto e_none = loop.run(*none, x0, 8000);
  const auto e_clamp = loop.run(*clamp, x0, 8000);
  const Recovery r_none = recovery(e_none, 3000, 1e-3, 0.05);
  const Recovery r_clamp = recovery(e_clamp, 3000, 1e-3, 0.05);
  std::printf("ffotsmc_spo (full memory) after the push: |e(8 s)| none %.4g, clamp %.4g rad; "
              "within 0.05 rad after none %.3g s, clamp %.3g s\n",
              e_none.back(), e_clamp.back(), r_none.time, r_clamp.time);
  EXPECT_LT(e_clamp.back(), 0.8 * e_none.back());
  EXPECT_LT(r_clamp.time, r_none.time);
  // and without limits the clamp changes nothing
  auto a = wang(AntiWindup::none, kInf), b = wang(AntiWindup::clamp, kInf);
  EXPECT_EQ(loop.run(*a, x0, 500), loop.run(*b, x0, 500));
}

// ---- the real-time contract while saturated -----------------------------------------------

TEST(AntiWindup, NoAllocationInUpdateWhileSaturated) {
  const JointState x2(2), x3(3), x1(1);
  Reference r2(2), r3(3), r1(1);
  r2.q.setConstant(1.0);
  r3.q.setConstant(1.0);
  r1.q.setConstant(1.0);
  Vector t2(2), t3(3), t1(1);
  for (AntiWindup mode : {AntiWindup::none, AntiWindup::clamp, AntiWindup::back_calculation}) {
    auto g = galicki(mode, Vector::Constant(2, 5.0));
    auto s = ssosm(mode, true);
    auto w = wang(mode == AntiWindup::back_calculation ? AntiWindup::clamp : mode, 1.0);
    int saturated = 0;
    test::AllocationScope scope;
    g->reset(x2, 0.0);
    s->reset(x3, 0.0);
    w->reset(x1, 0.0);
    for (int k = 0; k < 300; ++k) {
      saturated += g->update({k * 1e-4, x2, r2}, t2) == Status::saturated;
      saturated += s->update({k * 1e-3, x3, r3}, t3) == Status::saturated;
      saturated += w->update({k * 1e-3, x1, r1}, t1) == Status::saturated;
    }
    EXPECT_EQ(scope.count(), 0u) << to_string(mode);
    EXPECT_GT(saturated, 300);
  }
}

}  // namespace
}  // namespace robosmc
