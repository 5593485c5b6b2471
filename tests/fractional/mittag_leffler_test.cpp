// The Caputo problem D^r e = A e, e(0) = 1 (Wang 2020, Fig. A1, A = −5) solved by stepping the
// operators as an implicit GL scheme, against E_r(A t^r) from tests/data/mittag_leffler.csv
// (independent mpmath values). Each step solves h^{−r} Σ_j w_j (e_{k−j} − e0) = A e_k for e_k:
// the operator is affine in the new sample, so two peek()s give it exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "robosmc/fractional/grunwald_letnikov.hpp"
#include "robosmc/fractional/soe_operator.hpp"
#include "support/tolerance.hpp"
#include "support/float_build.hpp"

namespace {

using robosmc::test::near;

struct Reference {
  std::vector<double> t, e;
};

std::map<double, Reference> load() {
  std::ifstream in(std::string(ROBOSMC_TEST_DATA_DIR) + "/mittag_leffler.csv");
  EXPECT_TRUE(in.good());
  std::map<double, Reference> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string r, t, e;
    std::getline(ls, r, ',');
    std::getline(ls, t, ',');
    std::getline(ls, e, ',');
    out[std::stod(r)].t.push_back(std::stod(t));
    out[std::stod(r)].e.push_back(std::stod(e));
  }
  // E_r(−x) is completely monotone for 0 < r <= 1: positive and decreasing. The r = 0.3 column of
  // the CSV breaks that from t = 0.65 s on (1e4 … 1e125: the power series lost every digit to
  // cancellation, see tests/data/README.md); those rows are marked invalid (NaN) and not compared.
  for (auto& [r, ref] : out)
    for (std::size_t i = 1; i < ref.e.size(); ++i)
      if (!(ref.e[i] > 0.0 && ref.e[i] <= ref.e[i - 1])) ref.e[i] = std::nan("");
  return out;
}

// max over the reference times t > 0 of |e_k − E_r(A t^r)|, stepping `op` (configured, Caputo)
template <typename Op>
double solve_error(Op& op, double h, const Reference& ref) {
  const double A = -5.0, e0 = 1.0;
  op.reset(e0);
  const auto n = static_cast<long>(std::lround(2.0 / h));
  const auto every = static_cast<long>(std::lround(0.05 / h));
  double worst = 0.0;
  op.update(e0);  // k = 0: e(0) = e0
  for (long k = 1; k <= n; ++k) {
    // y(x) = y0 + slope (x − e0) = A x
    const double y0 = op.peek(e0);
    const double slope = op.peek(e0 + 1.0) - y0;
    const double x = (slope * e0 - y0) / (slope - A);
    op.update(x);
    if (k % every != 0) continue;
    const double expected = ref.e[static_cast<std::size_t>(k / every)];
    if (std::isnan(expected)) break;  // the reference is invalid from here on
    worst = std::max(worst, std::abs(x - expected));
  }
  return worst;
}

TEST(MittagLeffler, ImplicitGlSchemeConvergesToTheReference) {
  const auto refs = load();
  ASSERT_EQ(refs.size(), 5u);
  // r = 0.5 and r = 1 have closed forms: the CSV agrees with them
  for (std::size_t i = 1; i < refs.at(0.5).t.size(); ++i) {
    const double t = refs.at(0.5).t[i];
    EXPECT_TRUE(near(refs.at(0.5).e[i], std::exp(25.0 * t) * std::erfc(5.0 * std::sqrt(t)),
                     {0.0, 1e-12}));
    EXPECT_TRUE(near(refs.at(1.0).e[i], std::exp(-5.0 * t), {1e-15, 1e-12}));
  }
  int invalid = 0;
  for (double e : refs.at(0.3).e) invalid += std::isnan(e);
  EXPECT_EQ(invalid, 28);  // t = 0.65 … 2 s of r = 0.3
  for (const auto& [r, ref] : refs) {
    ASSERT_EQ(ref.t.size(), 41u);
    double previous = 0.0;
    for (int i = 0; i < 4; ++i) {
      const double h = 0.05 / (4 << i);  // 12.5 ms … 1.5625 ms
      robosmc::GrunwaldLetnikov gl;
      robosmc::GlParams p;
      p.order = r;
      p.sample_time = h;
      p.memory = robosmc::GlMemory::full(2.0);
      p.caputo = true;
      ASSERT_FALSE(gl.configure(p));
      const double err = solve_error(gl, h, ref);
      std::printf("r %.1f h %.6f: max error %.3e", r, h, err);
      if (i > 0) std::printf("  (ratio %.2f)", previous / err);
      std::printf("\n");
      EXPECT_TRUE(near(err, 0.0, {0.03, 0.0})) << "r " << r << " h " << h;
      if (i > 0) {
        EXPECT_GT(previous / err, 1.6) << "r " << r << " h " << h;  // O(h): ≈ 2
      }
      previous = err;
    }
  }
}

TEST(MittagLeffler, FastOperatorSolvesItAsWellAsFullMemory) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the float GL full memory is compared with the double fast operator (tests/data/mittag_leffler.csv at double tolerances)");
  const auto refs = load();
  const double h = 0.05 / 16;
  for (const auto& [r, ref] : refs) {
    robosmc::GrunwaldLetnikov gl;
    robosmc::GlParams p;
    p.order = r;
    p.sample_time = h;
    p.memory = robosmc::GlMemory::full(2.0);
    p.caputo = true;
    ASSERT_FALSE(gl.configure(p));
    robosmc::SoeOperator soe;
    robosmc::SoeParams s;
    s.order = r;
    s.sample_time = h;
    s.max_history = 1000;
    s.tolerance = 1e-9;
    s.caputo = true;
    ASSERT_FALSE(soe.configure(s));
    const double e_gl = solve_error(gl, h, ref);
    const double e_soe = solve_error(soe, h, ref);
    EXPECT_TRUE(near(e_soe, e_gl, {1e-7, 0.0})) << "r " << r;
  }
}

}  // namespace
