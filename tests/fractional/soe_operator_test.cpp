// The fast sum-of-exponentials operator against full-memory GL.
//
// Over 10⁶ steps a full-memory GL reference costs O(10¹²) by the convolution. Instead the
// reference is computed exactly in O(1) per step for signals whose GL sum has a recursion
// (long double, independent of the operator under test):
//   sin ωt:    Σ_j w_j ρ^{k−j} = Z_k with Z_k = ρ Z_{k−1} + w_k, ρ = e^{iωh}  (take Im)
//   1 − e^{−t}: Σ_j w_j = w^{(q−1)}_k (partial sums of GL weights are the weights of order q − 1)
//              minus E_k = e^{−h} E_{k−1} + w_k
//   t²:        Σ_j w_j (k−j)² h² = h² (w^{(q−3)}_{k−1} + w^{(q−3)}_{k−2})  ((1−z)^q z(1+z)/(1−z)³)
// The first check below confirms the recursions against the real full-memory GrunwaldLetnikov
// over 20,000 steps (where the convolution is affordable), so the 10⁶-step comparison is a
// comparison with full-memory GL. What is asserted over 10⁶ steps: (1) the operator's own bound
// |fast − GL| <= error_bound() at every step (the documented guarantee, plus rounding); (2) the
// issue's metric max|fast − GL| / max|GL| <= tolerance on sin 2πt, t², 1 − e^{−t} at h = 2 ms.
#include "robosmc/fractional/soe_operator.hpp"

#include <gtest/gtest.h>
#include <time.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "robosmc/fractional/grunwald_letnikov.hpp"
#include "support/alloc_counter.hpp"
#include "support/tolerance.hpp"
#include "support/float_build.hpp"

namespace {

using robosmc::SoeOperator;
using robosmc::SoeParams;
using robosmc::Status;
using robosmc::test::near;

SoeOperator make(double q, double h, double tol, std::size_t L, bool caputo = false) {
  SoeOperator d;
  SoeParams p;
  p.order = q;
  p.sample_time = h;
  p.tolerance = tol;
  p.max_history = L;
  p.caputo = caputo;
  auto err = d.configure(p);
  EXPECT_FALSE(err) << err->message;
  return d;
}

enum class Signal { sine, square, settle };

// the exact full-memory GL value of the signal at every step, by recursion (see the file comment)
class Reference {
 public:
  Reference(double q, double h, Signal s) : q_(q), h_(h), s_(s) {
    rho_ = std::polar(1.0L, static_cast<long double>(2.0 * std::numbers::pi * h));
    decay_ = std::exp(-static_cast<long double>(h));
    scale_ = std::pow(static_cast<long double>(h), -static_cast<long double>(q));
  }
  double sample(long k) const {
    const double t = static_cast<double>(k) * h_;
    switch (s_) {
      case Signal::sine: return std::sin(2.0 * std::numbers::pi * t);
      case Signal::square: return t * t;
      case Signal::settle: return 1.0 - std::exp(-t);
    }
    return 0.0;
  }
  // advance to step k (called with k = 0, 1, 2, ...) and return the GL value
  double next(long k) {
    const long double kl = static_cast<long double>(k);
    if (k > 0) {
      w_ *= 1.0L - (q_ + 1.0L) / kl;
      w1_ *= 1.0L - q_ / kl;
      w3_prev2_ = w3_prev_;
      w3_prev_ = w3_;
      w3_ *= 1.0L - (q_ - 2.0L) / kl;
    }
    long double sum = 0.0L;
    switch (s_) {
      case Signal::sine:
        z_ = rho_ * z_ + w_;
        sum = z_.imag();
        break;
      case Signal::settle:
        e_ = decay_ * e_ + w_;
        sum = w1_ - e_;
        break;
      case Signal::square:
        sum = static_cast<long double>(h_) * h_ *
              ((k >= 1 ? w3_prev_ : 0.0L) + (k >= 2 ? w3_prev2_ : 0.0L));
        break;
    }
    return static_cast<double>(scale_ * sum);
  }

 private:
  long double q_;
  double h_;
  Signal s_;
  std::complex<long double> rho_, z_{0.0L, 0.0L};
  long double decay_, scale_, e_ = 0.0L;
  long double w_ = 1.0L, w1_ = 1.0L, w3_ = 1.0L, w3_prev_ = 0.0L, w3_prev2_ = 0.0L;
};

TEST(SoeReference, RecursionsEqualFullMemoryGl) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the (double) recursions are compared with the float GL at a double tolerance");
  const double h = 2e-3;
  for (double q : {0.3, 1.3, -0.7}) {
    for (Signal s : {Signal::sine, Signal::square, Signal::settle}) {
      robosmc::GrunwaldLetnikov gl;
      robosmc::GlParams p;
      p.order = q;
      p.sample_time = h;
      p.memory = robosmc::GlMemory::full(40.0);
      ASSERT_FALSE(gl.configure(p));
      Reference ref(q, h, s);
      double worst = 0.0, top = 0.0;
      for (long k = 0; k < 20000; ++k) {
        const double exact = ref.next(k);
        worst = std::max(worst, std::abs(gl.update(ref.sample(k)) - exact));
        top = std::max(top, std::abs(exact));
      }
      // the double-precision convolution loses digits to cancellation (D^1.3 of t²: 3.5e-9)
      EXPECT_TRUE(near(worst / top, 0.0, {1e-8, 0.0})) << "q " << q;
    }
  }
}

TEST(SoeOperator, WithinItsToleranceOfFullMemoryGlOverAMillionSteps) {
  const double h = 2e-3;
  const long steps = 1'000'000;
  for (double tol : {1e-6, 1e-9}) {
    for (double q : {0.3, 0.4, 0.7, 1.3, -0.3, -0.7, -1.3}) {
      SoeOperator probe = make(q, h, tol, steps);
      std::printf("q %5.2f tol %.0e: %zu exponentials (p = %.2f, measured weight error %.2e)\n", q,
                  tol, probe.num_exponentials(), probe.exponential_sum().order,
                  probe.exponential_sum().max_relative_error);
      EXPECT_LE(probe.exponential_sum().max_relative_error, tol / 4);
      for (Signal s : {Signal::sine, Signal::square, Signal::settle}) {
        SoeOperator fast = make(q, h, tol, steps);
        Reference ref(q, h, s);
        double worst = 0.0, raw = 0.0, top = 0.0, over_bound = 0.0;
        // conditioning floor: rounding the samples to double (|δf| <= eps |f|) alone moves exact
        // GL by up to eps h^{-q} Σ_j |w_j| max|f| — whatever the method (D^1.3 of t² at
        // t = 2000 s: about 5e-9 relative). It is added to both checks.
        long double abs_weights = 0.0L, w = 1.0L;
        double f_max = 0.0, floor = 0.0;
        const double eps = std::numeric_limits<double>::epsilon();
        for (long k = 0; k < steps; ++k) {
          const double exact = ref.next(k);
          const double f = ref.sample(k);
          if (k > 0) w *= 1.0L - (q + 1.0L) / static_cast<long double>(k);
          abs_weights += std::fabs(w);
          f_max = std::max(f_max, std::abs(f));
          floor = 4.0 * eps * std::pow(h, -q) * static_cast<double>(abs_weights) * f_max;
          const double err = std::abs(fast.update(f) - exact);
          top = std::max(top, std::abs(exact));
          worst = std::max(worst, err - floor);
          raw = std::max(raw, err);
          // the guarantee, with room for rounding of the operator's own sums (1e-13 of max|GL|)
          over_bound = std::max(over_bound, err - fast.error_bound() - floor - 1e-13 * top);
        }
        std::printf("    signal %d: max|fast - GL| / max|GL| = %.2e (floor %.1e)\n",
                    static_cast<int>(s), raw / top, floor / top);
        EXPECT_TRUE(near(worst / top, 0.0, {tol, 0.0})) << "q " << q << " signal "
                                                         << static_cast<int>(s);
        EXPECT_LE(over_bound, 0.0) << "q " << q << " signal " << static_cast<int>(s);
        EXPECT_EQ(fast.status(), Status::ok);
      }
    }
  }
}

TEST(SoeOperator, MatchesTheGlOperatorOnAnIrregularSignal) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the (double) SoeOperator is compared with the float GL at a double tolerance");
  // a direct comparison with the GrunwaldLetnikov class at the paper's history (18,750 samples)
  const double h = 2e-3;
  const long n = 18750;
  for (double q : {0.3, 0.4, 0.7, 1.3, -0.7}) {
    robosmc::GrunwaldLetnikov gl;
    robosmc::GlParams p;
    p.order = q;
    p.sample_time = h;
    p.memory = robosmc::GlMemory::full(37.5);
    p.caputo = true;
    ASSERT_FALSE(q > 0.0 ? gl.configure(p) : (p.caputo = false, gl.configure(p)));
    SoeOperator fast = make(q, h, 1e-9, n, q > 0.0);
    gl.reset(0.2);
    fast.reset(0.2);
    double worst = 0.0, top = 0.0;
    for (long k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * h;
      const double f = 0.2 + std::sin(3.1 * t) * std::exp(-0.05 * t) + 0.3 * std::sin(17.0 * t * t / 40.0);
      const double a = gl.update(f), b = fast.update(f);
      worst = std::max(worst, std::abs(a - b));
      top = std::max(top, std::abs(a));
    }
    EXPECT_TRUE(near(worst / top, 0.0, {1e-9, 0.0})) << "q " << q;
  }
}

TEST(SoeOperator, IntegerOrdersAreTheIntegerOperators) {
  const double h = 2e-3;
  SoeOperator d1 = make(1.0, h, 1e-6, 1000), d0 = make(0.0, h, 1e-6, 1000);
  SoeOperator d2 = make(2.0, h, 1e-6, 1000), i1 = make(-1.0, h, 1e-6, 1000);
  EXPECT_EQ(d1.num_exponentials(), 0u);
  EXPECT_EQ(i1.num_exponentials(), 0u);
  double prev = 0.0, prev2 = 0.0, sum = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double f = std::cos(2.0 * k * h) + k * h;
    EXPECT_EQ(d1.update(f), (f - prev) / h);  // bit for bit
    EXPECT_EQ(d0.update(f), f);
    EXPECT_TRUE(near(d2.update(f), (f - 2.0 * prev + prev2) / (h * h), {1e-6, 1e-9}));
    sum += f;
    EXPECT_TRUE(near(i1.update(f), h * sum, {1e-12, 1e-13}));
    prev2 = prev;
    prev = f;
  }
  EXPECT_EQ(d1.status(), Status::ok);  // no exponentials: no history limit
}

TEST(SoeOperator, PastMaxHistoryItKeepsRunningAndSaysSo) {
  SoeOperator d = make(0.7, 1e-2, 1e-6, 1000);
  for (int k = 0; k < 3000; ++k) {
    const double y = d.update(1.0 + std::sin(0.01 * k));
    EXPECT_TRUE(std::isfinite(y));
    EXPECT_EQ(d.status(), k <= 1000 ? Status::ok : Status::beyond_memory) << k;
  }
  EXPECT_EQ(d.steps_beyond_memory(), 1999u);
  EXPECT_EQ(d.error_bound(), std::numeric_limits<double>::infinity());
  d.reset();
  EXPECT_EQ(d.status(), Status::ok);
  EXPECT_EQ(d.error_bound(), 0.0);
}

TEST(SoeOperator, NonFiniteInputUsesTheLastFiniteSample) {
  SoeOperator a = make(0.4, 1e-3, 1e-6, 5000), b = make(0.4, 1e-3, 1e-6, 5000);
  double last = 0.0;
  for (int k = 0; k < 500; ++k) {
    const double f = std::sin(0.02 * k);
    const bool bad = k % 23 == 7;
    const double fb = bad ? last : f;
    last = fb;
    EXPECT_EQ(a.update(bad ? std::numeric_limits<double>::quiet_NaN() : f), b.update(fb));
    EXPECT_EQ(a.status(), bad ? Status::input_not_finite : Status::ok);
  }
  EXPECT_EQ(a.non_finite_inputs(), 22u);
}

// This thread's CPU time [ns]: unlike the wall clock, it does not count the time the thread waits
// for a core (ctest runs tests side by side).
double thread_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
}

// CPU nanoseconds per update of `op` over `n` updates starting at history `start` (after reset
// and `start` untimed updates), the fastest of 5 tries: the minimum is what the code costs.
template <class Op>
double ns_per_update(Op& op, std::size_t start, std::size_t n) {
  double best = std::numeric_limits<double>::infinity(), acc = 0.0;
  for (int attempt = 0; attempt < 5; ++attempt) {
    op.reset();
    for (std::size_t k = 0; k < start; ++k) acc += op.update(std::sin(1e-3 * static_cast<double>(k)));
    const double t0 = thread_ns();
    for (std::size_t k = start; k < start + n; ++k)
      acc += op.update(std::sin(1e-3 * static_cast<double>(k)));
    best = std::min(best, (thread_ns() - t0) / static_cast<double>(n));
  }
  EXPECT_TRUE(std::isfinite(acc));
  return best;
}

// The fast operator's update costs the same after three horizons of history as after none (a
// ratio with a generous bound, 3×: each update is K0 + 2n multiply-adds, n fixed at configure), while
// full-memory GL, whose update sums over the whole history, costs tens of times more: the same
// measurement tells them apart. The ns per update themselves: bench/fractional_bench.cpp (BM_Soe).
TEST(SoeOperator, CostPerUpdateIsIndependentOfHistory) {
  const double h = 2e-3;
  const std::size_t horizon = 18750;
  for (double tol : {1e-6, 1e-9}) {
    SoeOperator fast = make(0.7, h, tol, horizon);
    const double early = ns_per_update(fast, 0, 20000);
    const double late = ns_per_update(fast, 3 * horizon, 20000);
    EXPECT_LT(late, 3.0 * early) << "tol " << tol << ": " << early << " ns, then " << late;
    RecordProperty(tol > 1e-7 ? "fast_ns_tol_1e-6" : "fast_ns_tol_1e-9", std::to_string(early) + " then " + std::to_string(late));
  }
  robosmc::GrunwaldLetnikov full;
  robosmc::GlParams p;
  p.order = 0.7;
  p.sample_time = h;
  p.memory = robosmc::GlMemory::full(4.0 * horizon * h);
  ASSERT_FALSE(full.configure(p));
  // its first 2000 updates sum 1000 weights on average, 2000 updates at 20,000 about 21 times more
  const double early = ns_per_update(full, 0, 2000);
  const double late = ns_per_update(full, 20000, 2000);
  EXPECT_GT(late, 5.0 * early) << early << " ns, then " << late;
  RecordProperty("gl_ns", std::to_string(early) + " then " + std::to_string(late));
}

TEST(SoeOperator, ConfigureRejectsBadParametersWithAMessage) {
  SoeOperator d;
  SoeParams p;
  p.tolerance = 0.0;
  auto err = d.configure(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("tolerance"), std::string::npos) << err->message;
  p = SoeParams{};
  p.order = 11.0;
  err = d.configure(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("order"), std::string::npos) << err->message;
  p = SoeParams{};
  p.exact_terms = 0;
  err = d.configure(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("exact_terms"), std::string::npos) << err->message;
  p = SoeParams{};
  p.order = -0.3;
  p.caputo = true;
  err = d.configure(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("caputo"), std::string::npos) << err->message;
  robosmc::ExponentialSum sum;
  err = robosmc::fit_exponential_sum(0.3, 1e-6, 8, 1000, sum);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("(-1, 0)"), std::string::npos) << err->message;
  EXPECT_FALSE(d.configured());
  EXPECT_EQ(d.update(1.0), 0.0);
  EXPECT_EQ(d.status(), Status::not_configured);
}

TEST(SoeOperator, NoAllocationInResetUpdateAndPeek) {
  SoeOperator a = make(0.7, 2e-3, 1e-6, 100000, true);
  SoeOperator b = make(-1.3, 2e-3, 1e-9, 100000);
  SoeOperator c = make(1.3, 2e-3, 1e-6, 100, true);
  robosmc::test::AllocationScope scope;
  a.reset(0.5);
  b.reset();
  c.reset(0.5);
  double acc = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double f = std::sin(0.01 * k);
    acc += a.update(f) + b.update(f) + c.update(f) + a.peek(f) + a.error_bound();
  }
  acc += a.update(std::numeric_limits<double>::infinity());
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_TRUE(std::isfinite(acc));
}

}  // namespace
