// Randomised robustness: random orders, steps, memories, tolerances and signals (with spikes,
// steps, huge values, NaN and inf) never make an operator return NaN/inf or allocate in update().
// ROBOSMC_FRACTIONAL_CASES (default 150) and ROBOSMC_FRACTIONAL_SEED (default 20200331) set the
// count and the seed; a failure prints the seed and the case.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

#include "robosmc/fractional/composite.hpp"
#include "robosmc/fractional/grunwald_letnikov.hpp"
#include "robosmc/fractional/soe_operator.hpp"
#include "support/alloc_counter.hpp"

namespace {

unsigned long env_or(const char* name, unsigned long fallback) {
  const char* v = std::getenv(name);
  return v ? std::stoul(v) : fallback;
}

double random_sample(std::mt19937_64& rng, int k, double h) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = u(rng);
  if (r < 0.01) return std::numeric_limits<double>::quiet_NaN();
  if (r < 0.015) return -std::numeric_limits<double>::infinity();
  if (r < 0.02) return (u(rng) < 0.5 ? -1.0 : 1.0) * 1e300;
  if (r < 0.05) return 1e6 * (u(rng) - 0.5);
  const double t = k * h;
  return std::sin(7.0 * t) + (t > 0.3 ? 2.0 : 0.0) + 0.1 * (u(rng) - 0.5);
}

TEST(FractionalRandom, NeverNonFiniteNeverAllocating) {
  const unsigned long cases = env_or("ROBOSMC_FRACTIONAL_CASES", 150);
  const unsigned long seed = env_or("ROBOSMC_FRACTIONAL_SEED", 20200331);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (unsigned long c = 0; c < cases; ++c) {
    const double q = -3.0 + 6.0 * u(rng);
    const double h = std::pow(10.0, -4.0 + 3.0 * u(rng));
    const bool caputo = q > 0.0 && u(rng) < 0.5;
    robosmc::GlParams gp;
    gp.order = q;
    gp.sample_time = h;
    gp.caputo = caputo;
    gp.memory = u(rng) < 0.5 ? robosmc::GlMemory::window(1 + static_cast<std::size_t>(200 * u(rng)))
                             : robosmc::GlMemory::full(h * (10.0 + 500.0 * u(rng)));
    robosmc::SoeParams sp;
    sp.order = q;
    sp.sample_time = h;
    sp.caputo = caputo;
    sp.tolerance = std::pow(10.0, -10.0 + 8.0 * u(rng));
    sp.max_history = 10 + static_cast<std::size_t>(5000 * u(rng));
    sp.exact_terms = 1 + static_cast<std::size_t>(16 * u(rng));
    robosmc::GrunwaldLetnikov gl;
    robosmc::SoeOperator soe;
    robosmc::GlChain chain;
    const std::string where = "seed " + std::to_string(seed) + " case " + std::to_string(c) +
                              " q " + std::to_string(q) + " h " + std::to_string(h);
    auto e1 = gl.configure(gp);
    ASSERT_FALSE(e1) << where << ": " << e1->message;
    auto e2 = soe.configure(sp);
    ASSERT_FALSE(e2) << where << ": " << e2->message;
    ASSERT_FALSE(chain.configure(std::abs(q), h, gp.memory)) << where;
    const double x0 = random_sample(rng, 0, h);
    robosmc::test::AllocationScope scope;
    gl.reset(x0);
    soe.reset(x0);
    chain.reset(x0);
    bool finite = true;
    for (int k = 0; k < 1500; ++k) {
      const double f = random_sample(rng, k, h);
      finite = finite && std::isfinite(gl.update(f)) && std::isfinite(soe.update(f)) &&
               std::isfinite(chain.update(f)) && std::isfinite(soe.peek(f)) &&
               std::isfinite(gl.peek(f));
    }
    EXPECT_EQ(scope.count(), 0u) << where;
    EXPECT_TRUE(finite) << where;
    EXPECT_GT(gl.non_finite_inputs(), 0u) << where;
  }
}

}  // namespace
