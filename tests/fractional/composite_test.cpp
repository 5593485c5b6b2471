// D¹ D^{−α} D¹ (Wang 2020, eq. (27)) as one operator of order 2 − α and as a chain of three.
#include "robosmc/fractional/composite.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/alloc_counter.hpp"
#include "support/tolerance.hpp"
#include "support/float_build.hpp"

namespace {

using robosmc::GlMemory;
using robosmc::test::near;

double signal(int k, double h) { return std::sin(2.3 * k * h) + 0.4 * k * h * k * h; }

TEST(Composite, AlphaOneIsTheFirstDerivativeAsOneOperatorAndAsAFullChain) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("compared with the double backward difference exactly");
  const double h = 2e-3;
  robosmc::GrunwaldLetnikov one, one_window;
  ASSERT_FALSE(one.configure(robosmc::composite_gl_params(1.0, h, GlMemory::full(2.0))));
  ASSERT_FALSE(one_window.configure(robosmc::composite_gl_params(1.0, h, GlMemory::window(50))));
  robosmc::SoeOperator fast;
  ASSERT_FALSE(fast.configure(robosmc::composite_soe_params(1.0, h, 1e-6, 1000)));
  robosmc::GlChain chain;
  ASSERT_FALSE(chain.configure(1.0, h, GlMemory::full(2.0)));
  double prev = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const double f = signal(k, h);
    const double d1 = (f - prev) / h;
    EXPECT_EQ(one.update(f), d1);  // bit for bit
    EXPECT_EQ(one_window.update(f), d1);
    EXPECT_EQ(fast.update(f), d1);
    // D¹(h Σ D¹ f) telescopes to D¹ f up to rounding of the running sum
    EXPECT_TRUE(near(chain.update(f), d1, {1e-9, 1e-9})) << k;
    prev = f;
  }
}

TEST(Composite, The50TermChainIsNotTheFirstDerivative) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the chain's and the operator's values are compared at a double tolerance");
  // the truncated D^{−1} is a moving sum: the chain gives (f_k − f_{k−1} − f_{k−50} + f_{k−51})/h
  const double h = 2e-3;
  robosmc::GlChain chain;
  ASSERT_FALSE(chain.configure(1.0, h, GlMemory::window(50)));
  std::vector<double> f;
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    f.push_back(signal(k, h));
    auto at = [&](int i) { return i >= 0 ? f[static_cast<std::size_t>(i)] : 0.0; };
    const double expected = (at(k) - at(k - 1) - at(k - 50) + at(k - 51)) / h;
    const double y = chain.update(f.back());
    EXPECT_TRUE(near(y, expected, {1e-9, 1e-9})) << k;
    worst = std::max(worst, std::abs(y - (at(k) - at(k - 1)) / h));
  }
  EXPECT_GT(worst, 0.1);  // D¹ f is about 2 here: the chain is wrong by O(1)
}

TEST(Composite, FullChainEqualsTheSingleOperatorForFractionalAlpha) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the chain's and the operator's values are compared at a double tolerance");
  const double h = 2e-3;
  for (double alpha : {0.7, 0.3}) {
    robosmc::GrunwaldLetnikov one;
    ASSERT_FALSE(one.configure(robosmc::composite_gl_params(alpha, h, GlMemory::full(4.0))));
    robosmc::SoeOperator fast;
    ASSERT_FALSE(fast.configure(robosmc::composite_soe_params(alpha, h, 1e-9, 2001)));
    robosmc::GlChain chain;
    ASSERT_FALSE(chain.configure(alpha, h, GlMemory::full(4.0)));
    double top = 0.0, worst_chain = 0.0, worst_fast = 0.0;
    for (int k = 0; k <= 2000; ++k) {
      const double f = signal(k, h);
      const double y = one.update(f);
      top = std::max(top, std::abs(y));
      worst_chain = std::max(worst_chain, std::abs(chain.update(f) - y));
      worst_fast = std::max(worst_fast, std::abs(fast.update(f) - y));
    }
    EXPECT_TRUE(near(worst_chain / top, 0.0, {1e-9, 0.0})) << alpha;
    EXPECT_TRUE(near(worst_fast / top, 0.0, {1e-9, 0.0})) << alpha;
  }
}

TEST(Composite, NoAllocationInTheChain) {
  robosmc::GlChain chain;
  ASSERT_FALSE(chain.configure(0.7, 2e-3, GlMemory::window(50)));
  robosmc::test::AllocationScope scope;
  chain.reset(0.0);
  double acc = 0.0;
  for (int k = 0; k < 500; ++k) acc += chain.update(signal(k, 2e-3));
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_TRUE(std::isfinite(acc));
}

}  // namespace
