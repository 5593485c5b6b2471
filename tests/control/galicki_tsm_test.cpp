// Galicki 2015's TSM controller: the theorem's conditions, M̂ and ρ from the model, the first step
// against a hand computation, implicit = literal outside the layer, and the closed loop on EDDA.
#include "robosmc/control/galicki_tsm.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "app/papers/registry.hpp"
#include "app/scenario/scenario.hpp"
#include "robosmc/model/edda.hpp"
#include "support/sim_fixtures.hpp"
#include "support/tolerance.hpp"
#include "support/float_build.hpp"

namespace robosmc {
namespace {

using test::near;

const Vector kQ0{{-M_PI / 4.0, M_PI / 4.0}};

double rpow(double x, double p) { return std::copysign(std::pow(std::abs(x), p), x); }

std::unique_ptr<GalickiTsmController> make(GalickiTsmParams p = {}) {
  auto c = std::make_unique<GalickiTsmController>();
  auto err = c->configure(p, std::make_unique<EddaModel>());
  EXPECT_FALSE(err) << err->message;
  return c;
}

TEST(GalickiTsm, ValidatesTheTheoremsConditions) {
  auto message = [](auto edit) {
    GalickiTsmParams p;
    edit(p);
    auto e = p.validate(2);
    return e ? e->message : std::string("(valid)");
  };
  EXPECT_EQ(message([](auto&) {}), "(valid)");
  EXPECT_EQ(message([](auto& p) { p.kappa = 1.0; }), "kappa = 1 must be > 1 (Theorem 1)");
  EXPECT_EQ(message([](auto& p) { p.lambda1 = 0.0; }), "lambda1 = 0 must be > 0 (Theorem 1)");
  EXPECT_EQ(message([](auto& p) { p.Lambda = -1.0; }), "Lambda = -1 must be > 0 (Theorem 1)");
  EXPECT_NE(message([](auto& p) { p.beta = 1.0; }).find("beta = 1"), std::string::npos);
  EXPECT_NE(message([](auto& p) { p.m_inv_min = 1.0; }).find("both be given"), std::string::npos);
  EXPECT_NE(message([](auto& p) {
              p.m_inv_min = 2.0;
              p.m_inv_max = 1.0;
            }).find("must be finite and >= m_inv_min"),
            std::string::npos);
  EXPECT_NE(message([](auto& p) { p.initial_torque = Vector::Zero(3); }).find("initial_torque"),
            std::string::npos);
  GalickiTsmController c;
  EXPECT_TRUE(c.configure({}, nullptr));
}

TEST(GalickiTsm, MhatAndRhoFromTheModelBounds) {
  // EDDA's M depends on q2 only: the eigenvalues of M⁻¹ over a fine q2 grid, in closed form
  EddaModel edda;
  double lo = 1e300, hi = 0.0;
  Matrix M(2, 2);
  for (int k = 0; k <= 100000; ++k) {
    edda.mass_matrix(Vector{{0.0, 2.0 * M_PI * k / 100000.0}}, M);
    const double tr = M.trace(), det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
    const double disc = std::sqrt(tr * tr / 4.0 - det);
    lo = std::min(lo, 1.0 / (tr / 2.0 + disc));
    hi = std::max(hi, 1.0 / (tr / 2.0 - disc));
  }
  auto c = make();
  EXPECT_TRUE(near(c->m_inv_min(), lo, {0.0, 2e-3}));
  EXPECT_TRUE(near(c->m_inv_max(), hi, {0.0, 2e-3}));
  EXPECT_TRUE(near(c->rho(), (hi - lo) / (hi + lo), {0.0, 1e-3}));
  EXPECT_GT(c->rho(), 0.9);  // NOTES.md §2: ρ ≈ 0.94 with the stand-in θ
  // given bounds are used as given: eq. (9)
  GalickiTsmParams p;
  p.m_inv_min = 1.0;
  p.m_inv_max = 3.0;
  auto g = make(p);
  EXPECT_DOUBLE_EQ(g->m_hat(), 0.5);
  EXPECT_DOUBLE_EQ(g->rho(), 0.5);
}

// the first sample at the paper's initial state, by hand: q̇ = 0 makes F̂ = 0 and E = α1
TEST(GalickiTsm, FirstStepMatchesTheLawByHand) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the law by hand is evaluated in double and compared at a double tolerance");
  for (auto term : {RobustTermDiscretization::literal, RobustTermDiscretization::implicit}) {
    GalickiTsmParams p;
    p.sample_time = 1e-4;
    p.robust_term = term;
    auto c = make(p);
    JointState x(2);
    x.q = kQ0;
    Reference r(2);
    r.q = Vector{{1.0, 0.0}};  // (cos 0, sin 0) and derivatives
    r.qdot = Vector{{0.0, 1.0}};
    r.qddot = Vector{{-1.0, 0.0}};
    r.qdddot = Vector{{0.0, -1.0}};
    c->reset(x, 0.0);
    Vector tau(2);
    ASSERT_EQ(c->update({0.0, x, r}, tau), Status::ok);

    EddaModel edda;
    Vector qdd(2);
    edda.forward_dynamics(x.q, x.qdot, Vector::Zero(2), qdd);
    const Vector e = x.q - r.q, ed = -r.qdot, edd = qdd - r.qddot;
    Vector s = edd, un(2);
    for (int i = 0; i < 2; ++i) {
      const double w = 16.0 * rpow(edd[i], 0.6) +
                       16.0 * std::pow(21.0, 0.6) * rpow(rpow(ed[i], 9.0 / 7.0) + e[i], 1.0 / 3.0);
      un[i] = r.qdddot[i] - w - 13.0 * rpow(s[i], 5.0 / 7.0);
    }
    const double W = c->m_inv_max() * 2.0 * qdd.norm();  // λmax(M⁻¹)(‖F̂‖ + α1), F̂ = 0
    const double K = 6.0 / (1.0 - c->rho()) * (c->rho() * un.norm() + W);
    ASSERT_GT(s.norm(), 2.0 * 1e-4 * K);  // outside the implicit layer: both laws agree
    const Vector ur = -K * s / s.norm();
    const Vector expected = 1e-4 * c->m_hat() * (un + ur);
    EXPECT_TRUE(near(c->s(), s, {1e-9, 0.0}));
    EXPECT_TRUE(near(c->robust_gain(), K, {0.0, 1e-6}));
    EXPECT_TRUE(near(tau, expected, {1e-9, 1e-6})) << tau.transpose() << " vs "
                                                   << expected.transpose();
  }
}

TEST(GalickiTsm, ImplicitTermIsBoundedInsideTheLayer) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the bound is checked at a double tolerance");
  // near the reference with a tiny s, the literal term has norm K, the implicit one K‖s‖/(γhK)
  for (auto term : {RobustTermDiscretization::literal, RobustTermDiscretization::implicit}) {
    GalickiTsmParams p;
    p.sample_time = 1e-3;
    p.robust_term = term;
    p.initial_acceleration = Vector{{1e-9, 0.0}};  // ë(0) = 1e-9: s = (1e-9, 0)
    p.initial_torque = Vector::Zero(2);
    auto c = make(p);
    JointState x(2);
    Reference r(2);
    c->reset(x, 0.0);
    Vector tau(2), sig(c->signal_names().size());
    ASSERT_NE(c->update({0.0, x, r}, tau), Status::not_configured);
    c->signals(sig);
    const double K = c->robust_gain(), ur = sig[3];
    ASSERT_GT(K, 0.0);
    if (term == RobustTermDiscretization::literal)
      EXPECT_TRUE(near(ur, K, {0.0, 1e-12}));
    else
      EXPECT_TRUE(near(ur, 1e-9 / (2.0 * 1e-3), {0.0, 1e-6}));
  }
}

// the closed loop of experiment 1 (stand-in θ): the implicit law with exact derivatives converges
// and, once converged, its torque moves by millinewton-metres per sample (the relay baseline jumps
// by 2K = 40 N·m, first_order_smc_test); the literal law at the same step diverges
TEST(GalickiTsm, ExperimentOneClosedLoop) {
  const std::string file =
      std::string(ROBOSMC_SOURCE_DIR) + "/scenarios/galicki2015/experiment1.yaml";
  app::LoadOptions options;
  options.controllers = {"tsm_implicit_exact", "tsm_literal_exact"};
  app::Scenario sc = app::load_scenario(file, app::registry(), options);
  ASSERT_EQ(sc.controllers.size(), 2u);
  const RunResult implicit = sc.simulator.run(*sc.controllers[1].controller);
  ASSERT_EQ(implicit.status, RunStatus::ok);
  EXPECT_LT(implicit.metrics.final_abs.maxCoeff(), 1e-5);
  ASSERT_TRUE(implicit.log.column("tau_1"));
  const Eigen::Index tau1 = test::log_column(implicit.log, "tau_1");
  const Matrix& d = implicit.log.data;
  double max_jump = 0.0;
  for (Eigen::Index k = d.rows() / 2; k < d.rows(); ++k)
    max_jump = std::max(max_jump, std::abs(d(k, tau1) - d(k - 1, tau1)));
  EXPECT_LT(max_jump, 0.05);
  const RunResult literal = sc.simulator.run(*sc.controllers[0].controller);
  EXPECT_EQ(literal.status, RunStatus::diverged);
}

}  // namespace
}  // namespace robosmc
