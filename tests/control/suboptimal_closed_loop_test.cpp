// SSOSM and ISSOSM (Ferrara & Incremona 2015, Sec. IV-B) in closed loop on the COMAU Smart3-S2
// arm: the controller against a minimal implementation written here from the paper's equations
// (the same torque at every sample), and what the paper claims of the loop. With the exact
// inner loop on the arm without Coulomb friction, ISSOSM holds Σ = s − φ in the sampled sliding
// band from t0 on and brings s there by t_f, and SSOSM's s reaches it in finite time. With the
// paper's Coulomb friction (F_s sgn q̇, left out of n̂ as the paper does) they do not: each velocity
// reversal kicks ṡ, and Σ leaves the band by tens of times, next to the reversals only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "robosmc/control/suboptimal.hpp"
#include "robosmc/model/comau_smart3.hpp"
#include "support/float_build.hpp"

namespace robosmc {
namespace {

constexpr double kStep = 1e-4, kEnd = 3.0;

// Sec. IV-B composed by hand from its tested parts (SuboptimalAlgorithm, LevantDifferentiator,
// TransientFunction): per joint
//   s = m (q_d − q) + (q̇_d − q̇)                                                  (36)
//   ξ1 = s − φ(t), ξ2 = ż1 − φ̇(t), φ designed at t0 from s(t0), z1(t0) (ISSOSM; SSOSM φ ≡ 0)
//   u −= h w(ξ1, ξ2)   (g = −1 in s̈ = … − w (38), u = ∫ w dt (39))
//   τ = B(q) u + C(q, q̇) q̇ + g(q) + F_v q̇ + F_s sgn(q̇)                           (33)
// with u = 0 before t0 while the differentiator (21)–(22) converges from its first sample.
struct MinimalSuboptimal {
  SuboptimalParams p;
  bool integral = true;
  PlanarArm model;
  std::vector<SuboptimalAlgorithm> algorithm = std::vector<SuboptimalAlgorithm>(3);
  std::vector<LevantDifferentiator> differentiator = std::vector<LevantDifferentiator>(3);
  std::vector<TransientFunction> phi = std::vector<TransientFunction>(3);
  Vector u = Vector::Zero(3), s = Vector::Zero(3), z1 = Vector::Zero(3);
  bool first = true, started = false;

  void configure() {
    for (int i = 0; i < 3; ++i) {
      SuboptimalAlgorithmParams a;
      a.alpha_star = p.alpha_star[i];
      a.u_max = p.u_max[i];
      ASSERT_FALSE(algorithm[size_t(i)].configure(a));
      LevantParams d;
      d.order = 1;
      d.lipschitz = 2.0 * p.u_max[i];  // the controller's default L
      d.sample_time = kStep;
      ASSERT_FALSE(differentiator[size_t(i)].configure(d));
    }
  }
  Vector update(double t, const JointState& x, const Reference& r) {
    s = p.m.cwiseProduct(r.q - x.q) + (r.qdot - x.qdot);
    for (int i = 0; i < 3; ++i) {
      auto& d = differentiator[size_t(i)];
      if (first) d.reset(s[i]);
      else (void)d.update(s[i]);
      z1[i] = d.z(1);
    }
    first = false;
    if (!started && t >= p.t0 - 0.5 * kStep) {
      for (int i = 0; i < 3; ++i) {
        phi[size_t(i)].design(integral ? s[i] : 0.0, integral ? z1[i] : 0.0, t, p.tf);
        algorithm[size_t(i)].reset(s[i] - phi[size_t(i)].value(t));
      }
      started = true;
    }
    if (started)
      for (int i = 0; i < 3; ++i) {
        const TransientFunction& f = phi[size_t(i)];
        u[i] -= kStep * algorithm[size_t(i)].update(s[i] - f.value(t), z1[i] - f.derivative(t));
      }
    Matrix B(3, 3);
    model.mass_matrix(x.q, B);
    Vector n(3);
    model.bias(x.q, x.qdot, n);
    for (int i = 0; i < 3; ++i) {
      n[i] += model.viscous_friction()[i] * x.qdot[i];
      if (p.inner_loop.static_friction)
        n[i] += model.coulomb_friction()[i] * ((x.qdot[i] > 0.0) - (x.qdot[i] < 0.0));
    }
    return B * u + n;
  }
};

// q_d = q_a + A (1 − cos ωt) per joint, with its derivatives
Reference reference(double t) {
  const Vector qa{{0.2, -0.5, 0.4}}, amplitude{{0.3, 0.2, 0.25}};
  const double w = 1.5;
  Reference r(3);
  r.q = qa + amplitude * (1.0 - std::cos(w * t));
  r.qdot = amplitude * (w * std::sin(w * t));
  r.qddot = amplitude * (w * w * std::cos(w * t));
  return r;
}

// What a run did; |Σ| and |s| as multiples of each joint's band.
struct Loop {
  double worst_torque_difference = 0.0;  // |τ − τ_minimal| / max(1, |τ|), over the run
  double max_abs_sigma = 0.0;            // over [t0, end]
  double max_abs_s_after_tf = 0.0;
  double first_time_in_band = -1.0;      // [s] the first t >= t0 after which |s| stays in the band
  double max_abs_e_at_end = 0.0;         // [rad]
  // [s] after t_f, the longest time between a sample with s outside the band and the last one
  // at which a joint was reversing (|q̇| < 1e-3 rad/s: Coulomb friction switching)
  double outside_after_reversal = 0.0;
  std::vector<double> band;
};

// A sampled relay of amplitude U keeps a 2-sliding mode to |Σ| = O(U h²) (Levant 1993); 10 U h²
// as in suboptimal_test.cpp's Fig. 2 cases.
double band(double u_max) { return 10.0 * u_max * kStep * kStep; }

// The COMAU arm of comau_smart3.hpp, or the same arm without its Coulomb friction.
PlanarArmParams comau(bool coulomb) {
  PlanarArmParams p = comau_smart3_params();
  if (!coulomb) p.coulomb_friction.setZero();
  return p;
}

// `coulomb`: the plant (and the model) has F_s; the inner loop leaves it out of n̂ as the paper
// does. Without it the inner loop is exact (q̈ = u, up to τ held over the sample).
Loop run(SuboptimalVariant variant, bool coulomb) {
  SuboptimalParams p = SuboptimalParams::table_one();
  SuboptimalController c(variant);
  EXPECT_FALSE(c.configure(p, std::make_unique<PlanarArm>(comau(coulomb)), kStep));
  MinimalSuboptimal minimal{p, variant == SuboptimalVariant::integral, PlanarArm(comau(coulomb))};
  minimal.configure();

  PlanarArm plant(comau(coulomb));
  JointState x(3);
  x.q = reference(0.0).q + Vector{{0.05, -0.04, 0.03}};  // an initial error
  c.reset(x, 0.0);
  Loop out;
  for (int i = 0; i < 3; ++i) out.band.push_back(band(p.u_max[i]));
  Vector tau(3), k1(3), k2(3), k3(3), k4(3);
  const long steps = std::lround(kEnd / kStep);
  double last_outside = 0.0, last_reversal = 0.0;
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * kStep;
    const Reference r = reference(t);
    EXPECT_EQ(c.update({t, x, r}, tau), Status::ok);
    const Vector expected = minimal.update(t, x, r);
    for (int i = 0; i < 3; ++i)
      out.worst_torque_difference = std::max(
          out.worst_torque_difference, std::abs(tau[i] - expected[i]) / std::max(1.0, std::abs(tau[i])));
    if (x.qdot.cwiseAbs().minCoeff() < 1e-3) last_reversal = t;
    if (t >= p.t0) {
      bool inside = true;
      for (int i = 0; i < 3; ++i) {
        const double b = out.band[size_t(i)];
        const double sigma = std::abs(minimal.s[i] - minimal.phi[size_t(i)].value(t)) / b;
        out.max_abs_sigma = std::max(out.max_abs_sigma, sigma);
        inside = inside && std::abs(minimal.s[i]) <= b;
        if (t > p.tf) {
          out.max_abs_s_after_tf = std::max(out.max_abs_s_after_tf, std::abs(minimal.s[i]) / b);
          if (std::abs(minimal.s[i]) > b)
            out.outside_after_reversal = std::max(out.outside_after_reversal, t - last_reversal);
        }
        if (k == steps) out.max_abs_e_at_end = std::max(out.max_abs_e_at_end, std::abs(r.q[i] - x.q[i]));
      }
      if (!inside) last_outside = t;
    }
    // the plant over one step, τ held: RK4
    auto f = [&](const Vector& q, const Vector& qd, Vector& qdd) { plant.forward_dynamics(q, qd, tau, qdd); };
    f(x.q, x.qdot, k1);
    f(x.q + 0.5 * kStep * x.qdot, x.qdot + 0.5 * kStep * k1, k2);
    f(x.q + 0.5 * kStep * (x.qdot + 0.5 * kStep * k1), x.qdot + 0.5 * kStep * k2, k3);
    f(x.q + kStep * (x.qdot + 0.5 * kStep * k2), x.qdot + kStep * k3, k4);
    x.q += kStep * x.qdot + kStep * kStep / 6.0 * (k1 + k2 + k3);
    x.qdot += kStep / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  out.first_time_in_band = last_outside + kStep;
  return out;
}

TEST(SuboptimalClosedLoop, IssosmIsTheMinimalImplementationAndSlidesFromT0) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the minimal implementation is double: the two agree to double rounding only");
  const Loop loop = run(SuboptimalVariant::integral, false);
  EXPECT_LT(loop.worst_torque_difference, 1e-12);
  // Σ in the band from t0 (measured: 0.31 of it), s in it after t_f (0.30)
  EXPECT_LT(loop.max_abs_sigma, 1.0);
  EXPECT_LT(loop.max_abs_s_after_tf, 1.0);
  EXPECT_LT(loop.max_abs_e_at_end, 1e-5);  // s = 0 from t_f: e decays as e^{−m (t − t_f)}
}

TEST(SuboptimalClosedLoop, SsosmIsTheMinimalImplementationAndReachesTheBandInFiniteTime) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the minimal implementation is double: the two agree to double rounding only");
  const Loop loop = run(SuboptimalVariant::plain, false);
  EXPECT_LT(loop.worst_torque_difference, 1e-12);
  EXPECT_GT(loop.max_abs_sigma, 10.0);        // no φ: s(t0) is far outside the band at first
  EXPECT_LT(loop.first_time_in_band, 0.2);    // and in it 73 ms after t0 = 0.1 s, for good
  EXPECT_LT(loop.max_abs_s_after_tf, 1.0);
}

TEST(SuboptimalClosedLoop, CoulombFrictionKicksSigmaOutOfTheBandAtVelocityReversals) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the minimal implementation is double: the two agree to double rounding only");
  for (SuboptimalVariant v : {SuboptimalVariant::integral, SuboptimalVariant::plain}) {
    SCOPED_TRACE(v == SuboptimalVariant::integral ? "issosm" : "ssosm");
    const Loop loop = run(v, true);
    EXPECT_LT(loop.worst_torque_difference, 1e-12);
    // the claim fails on the paper's plant (measured after t_f: ISSOSM 72 bands, SSOSM 34) ...
    EXPECT_GT(loop.max_abs_s_after_tf, 10.0);
    // ... next to the velocity reversals only (within 20 ms of a joint at |q̇| < 1e-3 rad/s,
    // where F_s sgn(q̇) switches: a kick of ṡ by up to 2 F_s/B that the relay then stops;
    // measured 7 and 4 ms)
    EXPECT_LT(loop.outside_after_reversal, 0.02);
  }
}

}  // namespace
}  // namespace robosmc
