// First-order SMC with a boundary layer: first_order_smc's torque outside the layer, the linear
// law inside, the closed-form steady state s = φρ/K of the loop ṡ = w + ρ, validation.
#include "robosmc/control/boundary_layer_smc.hpp"

#include <gtest/gtest.h>

#include "robosmc/control/first_order_smc.hpp"
#include "robosmc/model/edda.hpp"
#include "support/sim_fixtures.hpp"
#include "support/sliding_loop.hpp"
#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::near;

TEST(BoundaryLayerSmc, IsFirstOrderSmcOutsideTheLayerAndLinearInside) {
  BoundaryLayerSmcParams p;
  p.Lambda = 5.0;
  p.K = 3.0;
  p.phi = 0.5;
  BoundaryLayerSmcController bl;
  FirstOrderSmcController fo;
  ASSERT_FALSE(bl.configure(p, std::make_unique<EddaModel>()));
  ASSERT_FALSE(fo.configure({p.Lambda, p.K}, std::make_unique<EddaModel>()));
  JointState x(2);
  x.q = Vector{{0.1, -0.2}};
  x.qdot = Vector{{0.3, 0.0}};
  Reference r(2);
  r.qdot = Vector{{0.0, 1.0}};
  r.qddot = Vector{{2.0, -1.0}};
  Vector tau_bl(2), tau_fo(2);
  bl.reset(x, 0.0);
  fo.reset(x, 0.0);
  ASSERT_EQ(bl.update({0.0, x, r}, tau_bl), Status::ok);
  ASSERT_EQ(fo.update({0.0, x, r}, tau_fo), Status::ok);
  // s = (0.8, −2): both outside the layer φ = 0.5, so the laws agree
  EXPECT_TRUE(near(tau_bl, tau_fo, {1e-12, 0.0}));
  // inside the layer: s_1 = 0.8 − 0.6 = 0.2, the relay's ±K becomes K s/φ
  x.q[0] -= 0.12;
  ASSERT_EQ(bl.update({0.001, x, r}, tau_bl), Status::ok);
  ASSERT_EQ(fo.update({0.001, x, r}, tau_fo), Status::ok);
  EXPECT_TRUE(near(bl.s()[0], 0.2, {1e-15, 0.0}));
  EXPECT_TRUE(near(tau_bl[0], tau_fo[0] + p.K - p.K * 0.2 / p.phi, {1e-12, 0.0}));
  EXPECT_TRUE(near(tau_bl[1], tau_fo[1], {1e-12, 0.0}));
}

// ṡ = −K sat(s/φ) + ρ with ρ < K settles at s = φ ρ/K, with no switching
TEST(BoundaryLayerSmc, SettlesAtTheClosedFormInsideTheLayer) {
  BoundaryLayerSmcParams p;  // K = 20, φ = 0.05: h K/φ = 0.4 < 2, stable sampled
  BoundaryLayerSmcController c;
  ASSERT_FALSE(c.configure(p, test::rod()));
  const double rho = 7.0, h = 1e-3;
  const auto s =
      test::sliding_loop(c, p.Lambda, h, 3000, 1.0, [rho](double, double) { return rho; });
  EXPECT_TRUE(near(s.back(), p.phi * rho / p.K, {1e-12, 0.0}));
  EXPECT_LT(test::max_abs(s, 1000), p.phi);  // inside the layer, not on s = 0
}

// φ four times below the sampled layer's stability limit (h K/φ = 4 > 2): the explicit law
// swings across the layer, the implicit one still settles at s = φρ/K
TEST(BoundaryLayerSmc, ImplicitHoldsALayerTheExplicitLawCannot) {
  const double rho = 7.0, h = 1e-3;
  auto run = [&](SwitchingDiscretization d) {
    BoundaryLayerSmcParams p;
    p.phi = 0.005;  // K = 20: h K/φ = 4
    p.discretization = d;
    BoundaryLayerSmcController c;
    EXPECT_FALSE(c.configure(p, test::rod()));
    return test::sliding_loop(c, p.Lambda, h, 3000, 1.0, [rho](double, double) { return rho; });
  };
  const auto implicit = run(SwitchingDiscretization::implicit_euler);
  EXPECT_TRUE(near(implicit.back(), 0.005 * rho / 20.0, {1e-12, 0.0}));
  const auto explicit_ = run(SwitchingDiscretization::explicit_euler);
  EXPECT_GT(test::max_abs(explicit_, 2000), 0.005);  // out of the layer, every few samples
}

TEST(BoundaryLayerSmc, Validation) {
  BoundaryLayerSmcParams p;
  EXPECT_FALSE(p.validate());
  p.phi = 0.0;
  ASSERT_TRUE(p.validate());
  EXPECT_EQ(p.validate()->message, "phi = 0 must be > 0 and finite");
  p.phi = -1.0;
  EXPECT_EQ(p.validate()->message, "phi = -1 must be > 0 and finite");
  BoundaryLayerSmcController c;
  EXPECT_TRUE(c.configure({}, nullptr));
}

}  // namespace
}  // namespace robosmc
