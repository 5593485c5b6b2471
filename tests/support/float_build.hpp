#pragma once
// The float build (-DROBOSMC_SCALAR=float, docs/float.md): a test that checks a closed form or
// reference data at a double-precision tolerance skips there, with its reason; the double build
// runs it unchanged.

#include <gtest/gtest.h>

#include <limits>

#include "robosmc/core/scalar.hpp"

namespace robosmc::test {

inline constexpr bool kFloatBuild = sizeof(Real) == sizeof(float);
/// The unit roundoff of Real, 2^-24 in the float build (2^-53 in the double build).
inline constexpr double kRealRoundoff = std::numeric_limits<Real>::epsilon() / 2.0;

}  // namespace robosmc::test

#define ROBOSMC_SKIP_IN_FLOAT_BUILD(why) \
  if (::robosmc::test::kFloatBuild) GTEST_SKIP() << "float build: " << (why)
