// Wang 2020's law (27): integer presets equal the classic SMC / TSMC with an SPO, Table 1's
// presets, validation messages, memory variants, no allocation.
#include "robosmc/control/ffotsmc_spo.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "robosmc/model/siso_axis.hpp"
#include "robosmc/sim/simulator.hpp"
#include "support/alloc_counter.hpp"
#include "support/tolerance.hpp"
#include "support/sim_fixtures.hpp"
#include "support/float_build.hpp"

namespace robosmc {
namespace {

using test::near;

double sig(double x, double r) { return x == 0.0 ? 0.0 : std::copysign(std::pow(std::abs(x), r), x); }
double sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

// Table 1's preset `name` on n joints (a known name)
FfotsmcSpoParams table1(std::string_view name, Eigen::Index n) {
  FfotsmcSpoParams p;
  EXPECT_FALSE(FfotsmcSpoParams::preset(name, n, p)) << name;
  return p;
}

// The classic SMC (r = 1) / TSMC with an SPO, written directly with backward differences:
// s = ∇e/h + λ sig(e)^r1, ū = [−k1 s − k2 sig(s)^r2 − ∇(λ sig(e)^r1)/h − Ψ̂ + ẍ_d − k3 sgn s]/η,
// τ = M_o η ū + C_o ẋ (the derivative is 0 at the first sample).
struct ClassicTsmc {
  FfotsmcSpoParams p;
  SlidingPerturbationObserver spo;
  double e_prev = 0.0, f_prev = 0.0, ubar = 0.0, psi = 0.0;
  bool first = true;
  void reset(double q0, double qd0) {
    EXPECT_FALSE(spo.configure(p.observer(0)));
    spo.reset(q0, qd0, 0.0);
    first = true;
    psi = 0.0;
  }
  double update(double q, double qdot, double qd, double qdd) {
    const double h = p.sample_time, lambda = p.lambda1[0], eta = p.eta[0];
    const double e = q - qd;
    const double f = lambda * sig(e, p.r1[0]);
    if (first) {
      e_prev = e;
      f_prev = f;
    } else {
      (void)spo.update(q, ubar, qdot);  // the controller ignores it too
      psi = spo.psi_hat();
    }
    first = false;
    const double s = (e - e_prev) / h + f;
    const double u = (-p.k1[0] * s - p.k2[0] * sig(s, p.r2[0]) - (f - f_prev) / h - psi + qdd -
                      p.k3[0] * sgn(s)) /
                     eta;
    e_prev = e;
    f_prev = f;
    ubar = u;
    return p.m_o[0] * eta * u + p.c_o[0] * qdot;
  }
};

// Law (27) evaluated directly: each fractional term its Grünwald–Letnikov sum over the whole
// history since t0 (or the last `terms` samples), the weights by the recursion of eq. (34)
// written out here, not the library's operators:
//   s = h^−α Σ w^α_j (e_{k−j} − e_0) + λ sig(e_k)^r1                                  (18)
//   ū = [h^−(2−β−α) Σ w_j g_{k−j} − h^−(2−α) Σ w_j (f_{k−j} − f_0) − Ψ̂ + ẍ_d − k3 sgn s]/η (27)
// with g = −k1 s − k2 sig(s)^r2, f = λ sig(e)^r1, and τ = M_o η ū + C_o ẋ (14).
struct DirectLaw27 {
  FfotsmcSpoParams p;
  std::size_t terms = 0;  // 0: full memory
  SlidingPerturbationObserver spo;
  std::vector<double> e, f, g;  // every sample since t0
  double ubar = 0.0, psi = 0.0;

  // h^−q Σ_{j < n} w_j (x_{k−j} − offset), n = k + 1 or `terms`
  double gl(const std::vector<double>& x, double q, double offset) const {
    const std::size_t k = x.size() - 1, n = terms ? std::min(terms, x.size()) : x.size();
    double w = 1.0, sum = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j > 0) w *= 1.0 - (q + 1.0) / static_cast<double>(j);
      sum += w * (x[k - j] - offset);
    }
    return sum / std::pow(p.sample_time, q);
  }
  void reset(double q0, double qd0) {
    EXPECT_FALSE(spo.configure(p.observer(0)));
    spo.reset(q0, qd0, 0.0);
    e.clear();
    f.clear();
    g.clear();
    psi = 0.0;
  }
  double update(double q, double qdot, double qd, double qdd) {
    const double alpha = p.alpha[0], beta = p.beta[0];
    e.push_back(q - qd);
    f.push_back(p.lambda1[0] * sig(e.back(), p.r1[0]));
    if (e.size() > 1) {
      (void)spo.update(q, ubar, qdot);
      psi = spo.psi_hat();
    }
    const double s = gl(e, alpha, e.front()) + f.back();
    g.push_back(-p.k1[0] * s - p.k2[0] * sig(s, p.r2[0]));
    const double u = (gl(g, 2.0 - beta - alpha, 0.0) - gl(f, 2.0 - alpha, f.front()) - psi + qdd -
                      p.k3[0] * sgn(s)) /
                     p.eta[0];
    ubar = u;
    return p.m_o[0] * p.eta[0] * u + p.c_o[0] * qdot;
  }
};

// Table 1's `preset` on one joint of the hydraulic axis' identified model, with `memory`
FfotsmcSpoParams axis_preset(const std::string& preset, FractionalMemory memory) {
  FfotsmcSpoParams p = table1(preset, 1);
  p.m_o[0] = 6.7;
  p.c_o[0] = 2400.0;
  p.memory = memory;
  p.memory_duration = 1.0;
  return p;
}

// drives the controller of `p` and `ref` with the same pseudo-random measurements and
// references for 400 samples; returns the worst |Δτ| relative to max(1, |τ|)
template <class Law>
double worst_difference(const FfotsmcSpoParams& p, Law& ref) {
  FfotsmcSpoController c;
  EXPECT_FALSE(c.configure(p));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> noise(-1e-3, 1e-3);
  JointState x(1);
  x.q[0] = 0.01;
  Reference r(1);
  c.reset(x, 0.0);
  ref.reset(x.q[0], x.qdot[0]);
  Vector tau(1);
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double t = 1e-3 * k;
    r.q[0] = 0.02 * std::sin(3.0 * t);
    r.qddot[0] = -0.18 * std::sin(3.0 * t);
    x.q[0] = r.q[0] + 0.01 * std::cos(5.0 * t) + noise(rng);
    x.qdot[0] = 0.1 * std::sin(2.0 * t) + noise(rng);
    (void)c.update({t, x, r}, tau);
    const double expected = ref.update(x.q[0], x.qdot[0], r.q[0], r.qddot[0]);
    worst = std::max(worst, std::abs(tau[0] - expected) / std::max(1.0, std::abs(expected)));
  }
  return worst;
}

double compare_with_classic(const std::string& preset, FractionalMemory memory) {
  const FfotsmcSpoParams p = axis_preset(preset, memory);
  ClassicTsmc ref{p, {}};
  return worst_difference(p, ref);
}

// against DirectLaw27 with the memory's own history: full, or the 50-term window
double compare_with_direct(const std::string& preset, FractionalMemory memory) {
  const FfotsmcSpoParams p = axis_preset(preset, memory);
  DirectLaw27 ref{p, memory == FractionalMemory::window ? p.window_terms : 0, {}, {}, {}, {}};
  return worst_difference(p, ref);
}

TEST(FfotsmcSpo, SmcPresetIsTheClassicSmcWithSpo) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the law by hand is evaluated in double and compared to 1e-12");
  // β = α = 1, r1 = r2 = 1: D^0 is the identity and D^1 the backward difference exactly, with
  // every memory (the 50-term window, full, fast)
  for (auto m : {FractionalMemory::window, FractionalMemory::full, FractionalMemory::fast})
    EXPECT_LT(compare_with_classic("SMCSPO", m), 1e-12) << to_string(m);
}

TEST(FfotsmcSpo, TsmcPresetIsTheClassicTsmcWithSpo) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the law by hand is evaluated in double and compared to 1e-12");
  for (auto m : {FractionalMemory::window, FractionalMemory::full, FractionalMemory::fast})
    EXPECT_LT(compare_with_classic("TSMCSPO", m), 1e-12) << to_string(m);
}

// the fractional presets (α = 0.7; β = 0.9 for FFOTSMCSPO) against law (27) summed directly: the
// exact sums agree to rounding (measured ≤ 3e-12 of τ); the fast operator, 1e-6 of each
// operator's output, to ≤ 6e-5 of τ (the terms are large and cancel)
TEST(FfotsmcSpo, FractionalPresetsAreLaw27SummedDirectly) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the law by hand is evaluated in double and compared at a double tolerance");
  for (std::string preset : {"FOSMCSPO", "FOTSMCSPO", "FFOTSMCSPO"}) {
    SCOPED_TRACE(preset);
    EXPECT_LT(compare_with_direct(preset, FractionalMemory::full), 1e-9);
    EXPECT_LT(compare_with_direct(preset, FractionalMemory::window), 1e-9);
    EXPECT_LT(compare_with_direct(preset, FractionalMemory::fast), 1e-4);
  }
  // and the comparison can fail: the 50-term window is not the full sum
  const FfotsmcSpoParams p = axis_preset("FFOTSMCSPO", FractionalMemory::window);
  DirectLaw27 full{p, 0, {}, {}, {}, {}};
  EXPECT_GT(worst_difference(p, full), 1e-6);
}

TEST(FfotsmcSpo, FractionalPresetsDifferFromTheClassicLaw) {
  // the comparison can fail: a fractional preset is not the classic law
  EXPECT_GT(compare_with_classic("FFOTSMCSPO", FractionalMemory::window), 1e-3);
}

TEST(FfotsmcSpo, PresetsFollowTable1) {
  const auto p = table1("FFOTSMCSPO", 2);
  EXPECT_EQ(p.beta[1], 0.9);
  EXPECT_EQ(p.alpha[0], 0.7);
  EXPECT_EQ(p.r1[0], 0.9);
  EXPECT_EQ(p.r2[1], 0.9);
  const auto q = table1("FOSMCSPO", 1);
  EXPECT_EQ(q.beta[0], 1.0);
  EXPECT_EQ(q.alpha[0], 0.7);
  EXPECT_EQ(q.r1[0], 1.0);
  for (auto name : kWangPresets) EXPECT_FALSE(table1(name, 3).validate(3));
}

TEST(FfotsmcSpo, AnUnknownPresetIsAnErrorNamingValueAndRule) {
  FfotsmcSpoParams p = table1("SMCSPO", 2);
  const FfotsmcSpoParams before = p;
  auto err = FfotsmcSpoParams::preset("PID", 2, p);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message,
            "preset = 'PID' must be one of SMCSPO, TSMCSPO, FOSMCSPO, FOTSMCSPO, FFOTSMCSPO");
  EXPECT_EQ(p.beta, before.beta);  // left unchanged
  EXPECT_EQ(p.eta, before.eta);
  err = FfotsmcSpoParams::preset("SMCSPO", 0, p);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "dof = 0 must be >= 1");
  // apply_preset: the same message, nothing changed
  err = p.apply_preset("smcspo");
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message.substr(0, 35), "preset = 'smcspo' must be one of SM");
  EXPECT_EQ(p.beta, before.beta);
  EXPECT_FALSE(p.apply_preset("FFOTSMCSPO"));
  EXPECT_EQ(p.beta, Vector::Constant(2, 0.9));
}

TEST(FfotsmcSpo, ValidationNamesFieldJointAndRule) {
  auto p = table1("FFOTSMCSPO", 3);
  p.beta[2] = 0.5;
  auto err = p.validate(3);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("beta[2]"), std::string::npos) << err->message;
  EXPECT_NE(err->message.find("(0.5, 1]"), std::string::npos) << err->message;
  p = table1("FFOTSMCSPO", 3);
  p.r2[1] = 1.2;
  ASSERT_TRUE(p.validate(3));
  EXPECT_NE(p.validate(3)->message.find("r2[1]"), std::string::npos);
  p = table1("FFOTSMCSPO", 3);
  p.k3[0] = 0.0;
  ASSERT_TRUE(p.validate(3));
  EXPECT_NE(p.validate(3)->message.find("k3[0]"), std::string::npos);
  p = table1("FFOTSMCSPO", 3);
  p.g1 = Vector::Constant(3, 0.05);  // g1/ε0 = 50 < η² = 100
  ASSERT_TRUE(p.validate(3));
  EXPECT_NE(p.validate(3)->message.find("observer of joint 0: g1/epsilon0 = 50 must be > eta^2"),
            std::string::npos)
      << p.validate(3)->message;
}

TEST(FfotsmcSpo, SaturatesAndTellsTheObserver) {
  auto p = table1("FFOTSMCSPO", 1);
  p.torque_limit = Vector::Constant(1, 0.5);
  FfotsmcSpoController c;
  ASSERT_FALSE(c.configure(p));
  JointState x(1);
  x.q[0] = 1.0;  // large error: large command
  Reference r(1);
  c.reset(x, 0.0);
  Vector tau(1);
  EXPECT_EQ(c.update({0.0, x, r}, tau), Status::saturated);
  EXPECT_EQ(std::abs(tau[0]), 0.5);
}

TEST(FfotsmcSpo, UpdateDoesNotAllocateWithAnyMemory) {
  for (auto m : {FractionalMemory::window, FractionalMemory::full, FractionalMemory::fast}) {
    auto p = table1("FFOTSMCSPO", 7);
    p.memory = m;
    p.memory_duration = 0.5;
    FfotsmcSpoController c;
    ASSERT_FALSE(c.configure(p));
    JointState x(7);
    Reference r(7);
    Vector tau(7), sig_out(14);
    test::AllocationScope scope;
    c.reset(x, 0.0);
    for (int k = 0; k < 300; ++k) {  // past the 0.5 s memory too
      x.q.setConstant(0.01 * std::sin(0.1 * k));
      (void)c.update({1e-3 * k, x, r}, tau);
      c.signals(sig_out);
    }
    EXPECT_EQ(scope.count(), 0u) << to_string(m);
    EXPECT_TRUE(tau.allFinite());
  }
}

}  // namespace
}  // namespace robosmc

namespace robosmc {
namespace {

// The simulation-only truth signal psi_1 is the lumped perturbation of eq. (4). On the SISO axis
// of §4.1 with the exact M_o = m, C_o = c it is d/m = (10/6.7) sin 10t, whatever the law does;
// and the SPO's estimate tracks it with the rms error NOTES.md quotes for these gains (≈ 0.104).
TEST(FfotsmcSpo, TruthSignalIsThePerturbationTheObserverEstimates) {
  FfotsmcSpoParams p = table1("FFOTSMCSPO", 1);
  p.m_o[0] = 6.7;
  p.c_o[0] = 2400.0;
  FfotsmcSpoController c;
  ASSERT_FALSE(c.configure(p));
  ASSERT_EQ(c.truth_signal_names(), std::vector<std::string>{"psi_1"});
  SimulationParams sim;
  sim.sample_time = 1e-3;
  sim.duration = 2.0;
  PerturbationParams d;
  d.kind = PerturbationKind::sinusoid;
  d.amplitude = Vector::Constant(1, 10.0);
  d.frequency = Vector::Constant(1, 10.0);
  sim.torque_disturbances.push_back(d);
  ConstantParams hold;
  hold.q = Vector::Zero(1);
  Simulator s;
  ASSERT_FALSE(s.configure(sim, std::make_unique<AnalyticPlant>(std::make_unique<SisoAxis>(SisoAxisParams{})),
                           std::make_unique<ConstantTrajectory>(hold), JointState(1)));
  const RunResult r = s.run(c);
  ASSERT_TRUE(r.log.column("psi_1") && r.log.column("psi_hat_1"));
  const Eigen::Index psi = test::log_column(r.log, "psi_1"), psi_hat = test::log_column(r.log, "psi_hat_1");
  double sum2 = 0.0;
  Eigen::Index count = 0;
  for (Eigen::Index k = 0; k < r.log.data.rows(); ++k) {
    const double t = r.log.data(k, 0);
    EXPECT_TRUE(near(r.log.data(k, psi), 10.0 / 6.7 * std::sin(10.0 * t), {1e-9}));
    if (t >= 0.5) {  // after the observer's transient
      const double err = r.log.data(k, psi_hat) - r.log.data(k, psi);
      sum2 += err * err;
      ++count;
    }
  }
  EXPECT_TRUE(near(std::sqrt(sum2 / static_cast<double>(count)), 0.105, {0.0, 0.05}));
}

}  // namespace
}  // namespace robosmc

namespace robosmc {
namespace {

// model_feedforward with a model whose inverse dynamics is (14) itself: on the SISO axis,
// τ = m a + c ẋ, so τ = M̂ η ū + ĥ with M̂ = m, ĥ = c ẋ equals τ = M_o η ū + C_o ẋ with M_o = m,
// C_o = c up to the association of m η ū; fed the same measurements, both laws command the same
// torque to rounding at every sample (and the same saturation).
TEST(FfotsmcSpo, ModelFeedforwardOnADiagonalModelIsEquation14) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the two paths agree to double rounding only");
  SisoAxisParams axis;
  for (bool limited : {false, true}) {
    FfotsmcSpoParams p14 = table1("FFOTSMCSPO", 1);
    p14.m_o[0] = axis.mass;
    p14.c_o[0] = axis.damping;
    if (limited) p14.torque_limit = Vector::Constant(1, 60.0);
    FfotsmcSpoParams pff = p14;
    pff.model_feedforward = true;
    FfotsmcSpoController c14, cff;
    ASSERT_FALSE(c14.configure(p14));
    ASSERT_FALSE(cff.configure(pff, std::make_unique<SisoAxis>(axis)));
    JointState x(1);
    Reference r(1);
    Vector t14(1), tff(1);
    c14.reset(x, 0.0);
    cff.reset(x, 0.0);
    double worst = 0.0;
    int saturated = 0, same_status = 0;
    test::AllocationScope scope;  // the feed-forward's model calls allocate nothing either
    for (int k = 0; k < 2000; ++k) {
      const double t = 1e-3 * k;
      r.q[0] = 0.3 * std::sin(2.0 * t);
      r.qdot[0] = 0.6 * std::cos(2.0 * t);
      r.qddot[0] = -1.2 * std::sin(2.0 * t);
      x.q[0] = r.q[0] + 0.02 * std::cos(7.0 * t);
      x.qdot[0] = r.qdot[0] - 0.14 * std::sin(7.0 * t);
      const Status a = c14.update({t, x, r}, t14), b = cff.update({t, x, r}, tff);
      same_status += a == b;
      saturated += a == Status::saturated;
      worst = std::max(worst, std::abs(t14[0] - tff[0]) / std::max(1.0, std::abs(t14[0])));
    }
    EXPECT_EQ(scope.count(), 0u);
    EXPECT_LT(worst, 1e-9) << "limited " << limited;
    EXPECT_EQ(same_status, 2000);
    EXPECT_EQ(saturated > 0, limited);
  }
}

TEST(FfotsmcSpo, ModelFeedforwardNeedsAModelOfItsSize) {
  FfotsmcSpoParams p = table1("FFOTSMCSPO", 2);
  p.model_feedforward = true;
  FfotsmcSpoController c;
  auto err = c.configure(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("model_feedforward = true needs the controller's nominal model"),
            std::string::npos)
      << err->message;
  err = c.configure(p, std::make_unique<SisoAxis>(SisoAxisParams{}));
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("the nominal model has 1 joints, the gains 2"), std::string::npos)
      << err->message;
}

}  // namespace
}  // namespace robosmc
