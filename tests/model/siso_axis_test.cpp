// The SISO axis of Wang 2020 eq. (36): m x'' + c x' = tau as a RobotModel.
#include "robosmc/model/siso_axis.hpp"

#include <gtest/gtest.h>

#include "support/tolerance.hpp"

namespace robosmc {
namespace {

TEST(SisoAxis, ForwardDynamicsIsTheFirstOrderLag) {
  SisoAxis axis(SisoAxisParams{});
  Vector q(1), v(1), tau(1), a(1);
  q << 0.3;
  v << 0.02;
  tau << 100.0;
  axis.forward_dynamics(q, v, tau, a);
  EXPECT_TRUE(test::near(a[0], (100.0 - 2400.0 * 0.02) / 6.7, {1e-12, 1e-12}));
  Matrix M(1, 1);
  axis.mass_matrix(q, M);
  EXPECT_EQ(M(0, 0), 6.7);
  EXPECT_EQ(axis.dof(), 1);
  EXPECT_FALSE(axis.has_end_effector());
}

TEST(SisoAxis, RejectsBadParameters) {
  SisoAxisParams p;
  p.mass = 0.0;
  ASSERT_TRUE(p.validate());
  EXPECT_NE(p.validate()->message.find("mass"), std::string::npos);
  EXPECT_THROW(SisoAxis{p}, std::invalid_argument);
  p = SisoAxisParams{};
  p.torque_limit = -2.5;
  ASSERT_TRUE(p.validate());
  EXPECT_EQ(p.validate()->message, "torque_limit = -2.5 must be > 0 (+inf for no limit)");
  try {  // the constructor's exception carries the same message
    SisoAxis axis(p);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), p.validate()->message);
  }
}

}  // namespace
}  // namespace robosmc
