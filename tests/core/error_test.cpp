#include "robosmc/core/error.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace robosmc {
namespace {

TEST(Error, MessagesNameValueIndexAndRule) {
  Vector v(3);
  v << 1.0, 2.0, -1.0;
  auto err = require_positive("kp", v);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "kp[2] = -1 must be > 0 and finite");

  err = require_in("beta", 0.4, 0.5, 1.0, true, false);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "beta = 0.4 must be in (0.5, 1]");
  EXPECT_FALSE(require_in("beta", 1.0, 0.5, 1.0, true, false));
  EXPECT_TRUE(require_in("beta", 0.5, 0.5, 1.0, true, false));

  err = require_limit("tau", Vector{{1.0, std::numeric_limits<double>::infinity(), 0.0}});
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "tau[2] = 0 must be > 0 (+inf for no limit)");
  EXPECT_FALSE(require_limit("tau", Vector::Constant(2, std::numeric_limits<double>::infinity())));

  err = require_size("kd", v, 2);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "kd has 3 values, expected 2");
}

TEST(Error, NanIsNeverAccepted) {
  Vector v = Vector::Constant(2, std::nan(""));
  EXPECT_TRUE(require_positive("k", v));
  EXPECT_TRUE(require_nonnegative("k", v));
  EXPECT_TRUE(require_finite("k", v));
  EXPECT_TRUE(require_in("k", v, 0.0, 1.0, false, false));
  EXPECT_TRUE(require_limit("k", v));
}

TEST(Error, FirstErrorReturnsTheEarliestFailure) {
  auto err = first_error(require_positive("a", 1.0), require_positive("b", -1.0),
                         require_positive("c", -2.0));
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message.substr(0, 1), "b");
  EXPECT_FALSE(first_error(require_positive("a", 1.0)));
  EXPECT_EQ(with_context(require_positive("a", 0.0), "pd: ")->message.substr(0, 5), "pd: a");
}

}  // namespace
}  // namespace robosmc
