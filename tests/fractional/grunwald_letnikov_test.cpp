// Grünwald–Letnikov weights and the streaming operator (Wang 2020, eqs. (32)–(35)) against closed
// forms: Γ-function weights, integer orders, D^q t^p = Γ(p+1)/Γ(p+1−q) t^{p−q} with O(h)
// convergence, and the real-time contract.
#include "robosmc/fractional/grunwald_letnikov.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "support/alloc_counter.hpp"
#include "support/tolerance.hpp"
#include "support/float_build.hpp"

namespace {

using robosmc::GlMemory;
using robosmc::GlParams;
using robosmc::GrunwaldLetnikov;
using robosmc::Status;
using robosmc::test::near;
using robosmc::test::Tolerance;

GrunwaldLetnikov make(double q, double h, GlMemory memory, bool caputo = false) {
  GrunwaldLetnikov d;
  GlParams p;
  p.order = q;
  p.sample_time = h;
  p.memory = memory;
  p.caputo = caputo;
  auto err = d.configure(p);
  EXPECT_FALSE(err) << err->message;
  return d;
}

// GL of t^p at t = T with step h (T/h integer), full memory
double gl_power(double q, double p, double h, double T, GlMemory memory) {
  const auto n = static_cast<long>(std::lround(T / h));
  GrunwaldLetnikov d = make(q, h, memory);
  double y = 0.0;
  for (long k = 0; k <= n; ++k) y = d.update(std::pow(static_cast<double>(k) * h, p));
  return y;
}

double exact_power(double q, double p, double t) {
  return std::tgamma(p + 1.0) / std::tgamma(p + 1.0 - q) * std::pow(t, p - q);
}

TEST(GlWeights, RecursionMatchesGammaForm) {
  // w_j = Γ(j − q) / (Γ(−q) Γ(j + 1)), eq. (32)–(34)
  for (double q : {-1.7, -0.7, -0.3, 0.3, 0.4, 0.7, 1.3, 2.5}) {
    const std::vector<double> w = robosmc::gl_weights(q, 40);
    for (int j = 0; j < 40; ++j) {
      const double sign = std::tgamma(j - q) / std::tgamma(-q) > 0 ? 1.0 : -1.0;
      const double g = sign * std::exp(std::lgamma(j - q) - std::lgamma(-q) - std::lgamma(j + 1.0));
      EXPECT_TRUE(near(w[j], g, {1e-15, 1e-12})) << "q " << q << " j " << j;
    }
  }
}

TEST(GlWeights, IntegerOrdersAreBinomials) {
  EXPECT_EQ(robosmc::gl_weights(0.0, 4), (std::vector<double>{1, 0, 0, 0}));
  EXPECT_EQ(robosmc::gl_weights(1.0, 4), (std::vector<double>{1, -1, 0, 0}));
  EXPECT_EQ(robosmc::gl_weights(2.0, 4), (std::vector<double>{1, -2, 1, 0}));
  EXPECT_EQ(robosmc::gl_weights(-1.0, 4), (std::vector<double>{1, 1, 1, 1}));
}

TEST(GrunwaldLetnikov, OrderOneIsTheBackwardDifferenceExactly) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("compared with the double backward difference exactly");
  for (GlMemory memory : {GlMemory::window(50), GlMemory::window(2), GlMemory::full(1.0)}) {
    const double h = 2e-3;
    GrunwaldLetnikov d = make(1.0, h, memory);
    GrunwaldLetnikov id = make(0.0, h, memory);
    double prev = 0.0;
    for (int k = 0; k < 800; ++k) {
      const double f = std::sin(3.0 * k * h) + 0.1 * k * h * k * h;
      EXPECT_EQ(d.update(f), (f - prev) / h) << "k " << k;  // bit for bit
      EXPECT_EQ(id.update(f), f);
      prev = f;
    }
  }
}

TEST(GrunwaldLetnikov, PowerLawClosedFormWithFirstOrderConvergence) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the first-order convergence is measured below float resolution");
  // D^q t^p at t = 1 s, h = 1/100, 1/200, 1/400: the error halves with h (GL is O(h))
  for (double q : {-0.7, -0.3, 0.3, 0.4, 0.7, 1.3, 1.7}) {
    for (double p : {0.0, 1.0, 2.0, 1.5}) {
      double errors[3];
      for (int i = 0; i < 3; ++i) {
        const double h = 0.01 / (1 << i);
        errors[i] = std::abs(gl_power(q, p, h, 1.0, GlMemory::full(1.0)) - exact_power(q, p, 1.0));
      }
      const double exact = exact_power(q, p, 1.0);
      EXPECT_TRUE(near(errors[2], 0.0, {0.02 * std::abs(exact), 0.0})) << "q " << q << " p " << p;
      EXPECT_TRUE(near(errors[0] / errors[1], 2.0, {0.25, 0.0})) << "q " << q << " p " << p;
      EXPECT_TRUE(near(errors[1] / errors[2], 2.0, {0.2, 0.0})) << "q " << q << " p " << p;
    }
  }
}

TEST(GrunwaldLetnikov, PaperWindowVersusFullMemoryOnPowerLaws) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the window's error is compared with double closed forms");
  // the paper's 50-term operator (eq. (35)) against full memory at h = 2 ms, t = 1 s and 37.5 s;
  // printed for docs/fractional.md. The window's error does not fall with h: it is a truncation.
  const double h = 2e-3;
  for (double q : {0.3, 0.4, 0.7, 1.3, -0.7}) {
    for (double p : {0.0, 1.0, 2.0}) {
      for (double T : {1.0, 37.5}) {
        const double exact = exact_power(q, p, T);
        const double full = gl_power(q, p, h, T, GlMemory::full(T));
        const double window = gl_power(q, p, h, T, GlMemory::window(50));
        std::printf("q %4.1f p %3.1f t %5.1f: exact %12.6g  full rel.err %9.2e  50-term rel.err %9.2e\n",
                    q, p, T, exact, std::abs(full - exact) / std::abs(exact),
                    std::abs(window - exact) / std::abs(exact));
        // full memory is within 1% (O(h) error); the window is far worse except where it cannot be
        EXPECT_TRUE(near(full, exact, {0.0, 0.01})) << "q " << q << " p " << p << " t " << T;
        EXPECT_GT(std::abs(window - exact), 10.0 * std::abs(full - exact))
            << "q " << q << " p " << p << " t " << T;
      }
    }
  }
}

TEST(GrunwaldLetnikov, CaputoSubtractsTheInitialValue) {
  // Caputo D^q of a constant is 0; RL of 1 is t^{−q}/Γ(1−q)
  const double h = 1e-3;
  GrunwaldLetnikov c = make(0.7, h, GlMemory::full(1.0), true);
  GrunwaldLetnikov rl = make(0.7, h, GlMemory::full(1.0), false);
  c.reset(3.0);
  rl.reset(3.0);
  double yc = 0.0, yr = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    yc = c.update(3.0);
    yr = rl.update(3.0);
    EXPECT_EQ(yc, 0.0);
  }
  EXPECT_TRUE(near(yr, 3.0 * exact_power(0.7, 0.0, 1.0), {0.0, 2e-3}));
}

TEST(GrunwaldLetnikov, PastTheFullMemoryItBecomesAWindowAndSaysSo) {
  const double h = 0.01;
  GrunwaldLetnikov full = make(0.5, h, GlMemory::full(1.0));  // 101 samples
  GrunwaldLetnikov window = make(0.5, h, GlMemory::window(101));
  ASSERT_EQ(full.capacity(), 101u);
  for (int k = 0; k < 300; ++k) {
    const double f = 1.0 + std::cos(k * h);
    const double yf = full.update(f);
    EXPECT_EQ(yf, window.update(f));
    EXPECT_EQ(full.status(), k < 101 ? Status::ok : Status::beyond_memory);
    EXPECT_EQ(window.status(), Status::ok);
  }
  EXPECT_EQ(full.steps_beyond_memory(), 199u);
  EXPECT_EQ(window.steps_beyond_memory(), 0u);
  full.reset();
  EXPECT_EQ(full.status(), Status::ok);
  EXPECT_EQ(full.steps_beyond_memory(), 0u);
}

TEST(GrunwaldLetnikov, NonFiniteInputUsesTheLastFiniteSample) {
  GrunwaldLetnikov a = make(0.7, 1e-3, GlMemory::window(50));
  GrunwaldLetnikov b = make(0.7, 1e-3, GlMemory::window(50));
  double last = 0.0;
  for (int k = 0; k < 100; ++k) {
    const double f = std::sin(0.1 * k);
    const bool bad = k % 17 == 5;
    const double fa = bad ? (k % 2 ? std::numeric_limits<double>::quiet_NaN()
                                   : std::numeric_limits<double>::infinity())
                          : f;
    const double fb = bad ? last : f;
    last = fb;
    EXPECT_EQ(a.update(fa), b.update(fb));
    EXPECT_EQ(a.status(), bad ? Status::input_not_finite : Status::ok);
  }
  EXPECT_EQ(a.non_finite_inputs(), 6u);
}

TEST(GrunwaldLetnikov, OverflowHoldsTheLastFiniteValue) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("its inputs are chosen to overflow double; in float they overflow already on entry");
  GrunwaldLetnikov d = make(1.0, 1e-3, GlMemory::window(50));
  const double y0 = d.update(1.0);
  EXPECT_EQ(d.update(1e308), y0);  // (1e308 − 1) / 1e-3 overflows
  EXPECT_EQ(d.status(), Status::output_not_finite);
}

TEST(GrunwaldLetnikov, PeekIsTheNextUpdateWithoutPushing) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("peek is compared with a double evaluation exactly");
  GrunwaldLetnikov d = make(0.4, 1e-2, GlMemory::full(2.0), true);
  d.reset(0.5);
  for (int k = 0; k < 150; ++k) {
    const double f = 0.5 + std::sin(0.05 * k);
    const double peeked = d.peek(f);
    EXPECT_TRUE(near(d.update(f), peeked, {1e-12, 1e-13}));
  }
}

TEST(GrunwaldLetnikov, ConfigureRejectsBadParametersWithAMessage) {
  GrunwaldLetnikov d;
  GlParams p;
  p.sample_time = 0.0;
  auto err = d.configure(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("sample_time"), std::string::npos) << err->message;
  p = GlParams{};
  p.memory = GlMemory::window(0);
  err = d.configure(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("memory.terms"), std::string::npos) << err->message;
  p = GlParams{};
  p.memory = GlMemory::full(-1.0);
  err = d.configure(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("max_duration"), std::string::npos) << err->message;
  p.memory = GlMemory::full(1e9);
  err = d.configure(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("SoeOperator"), std::string::npos) << err->message;
  p = GlParams{};
  p.order = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(d.configure(p));
  p.order = -0.5;
  p.caputo = true;
  err = d.configure(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("caputo"), std::string::npos) << err->message;
  EXPECT_FALSE(d.configured());
  EXPECT_EQ(d.update(1.0), 0.0);
  EXPECT_EQ(d.status(), Status::not_configured);
}

TEST(GrunwaldLetnikov, NoAllocationInResetAndUpdate) {
  GrunwaldLetnikov w = make(0.7, 2e-3, GlMemory::window(50));
  GrunwaldLetnikov f = make(1.3, 2e-3, GlMemory::full(0.5), true);
  robosmc::test::AllocationScope scope;
  w.reset(0.1);
  f.reset(0.1);
  double acc = 0.0;
  for (int k = 0; k < 1000; ++k) {
    acc += w.update(std::sin(0.01 * k)) + f.update(std::cos(0.01 * k)) + f.peek(0.3);
  }
  acc += w.update(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_TRUE(std::isfinite(acc));
}

}  // namespace
