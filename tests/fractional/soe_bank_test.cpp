// SoeBank: the channels of one bank against separate SoeOperators, and the kernels against each
// other, bit for bit; the bank against full-memory GL within its bound; sizes, validation, no
// allocation. (The accuracy of the exponential sum itself is soe_operator_test's, over 10⁶ steps.)
#include "robosmc/fractional/soe_bank.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "robosmc/fractional/grunwald_letnikov.hpp"
#include "robosmc/fractional/soe_operator.hpp"
#include "support/alloc_counter.hpp"
#include "support/float_build.hpp"

namespace {

using robosmc::SoeBank;
using robosmc::SoeKernel;
using robosmc::SoeOperator;
using robosmc::SoeParams;
using robosmc::Status;

SoeParams params(double order, double tolerance, std::size_t history, bool caputo = false,
                 std::size_t exact_terms = 8) {
  SoeParams p;
  p.order = order;
  p.sample_time = 2e-3;
  p.tolerance = tolerance;
  p.max_history = history;
  p.caputo = caputo;
  p.exact_terms = exact_terms;
  return p;
}

// channels that differ in everything a channel's buffers depend on: the order's integer part
// (differences, none, sums), the number of exponentials (tolerance), the exact window (K0), an
// integer order (no exponentials) and a history shorter than the window
std::vector<SoeParams> mixed_channels() {
  return {params(0.7, 1e-6, 20000, true),
          params(1.3, 1e-9, 20000),
          params(-0.3, 1e-6, 20000, false, 3),
          params(2.5, 1e-6, 20000, true, 16),
          params(1.0, 1e-6, 20000),
          params(-1.3, 1e-9, 5000),
          params(0.5, 1e-6, 4)};
}

// channel c's input at step k: smooth, different per channel, one non-finite sample per channel
double input(std::size_t c, int k) {
  if (k == 300 + 7 * static_cast<int>(c)) return std::numeric_limits<double>::quiet_NaN();
  return std::sin(0.011 * k + 0.7 * static_cast<double>(c)) + 0.3 * std::cos(0.37 * k);
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(SoeBank, EveryChannelIsTheSoeOperatorWithItsParametersBitForBit) {
  const std::vector<SoeParams> channels = mixed_channels();
  SoeBank bank;
  ASSERT_FALSE(bank.configure(channels));
  std::vector<SoeOperator> alone(channels.size());
  std::vector<double> initial(channels.size()), x(channels.size()), y(channels.size());
  for (std::size_t c = 0; c < channels.size(); ++c) {
    ASSERT_FALSE(alone[c].configure(channels[c]));
    initial[c] = 0.1 * static_cast<double>(c);
    alone[c].reset(initial[c]);
    EXPECT_EQ(bank.num_exponentials(c), alone[c].num_exponentials()) << c;
  }
  EXPECT_EQ(bank.num_exponentials(4), 0u);  // order 1: differences only
  EXPECT_EQ(bank.num_exponentials(6), 0u);  // history 4 < K0 = 8: the window is exact
  bank.reset(initial);
  int differing = 0, bounds_differing = 0;
  for (int k = 0; k < 6000; ++k) {  // past channel 5's and 6's histories
    for (std::size_t c = 0; c < channels.size(); ++c) x[c] = input(c, k);
    bank.update(x, y);
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const double expected = alone[c].update(x[c]);
      const double peek_alone = alone[c].peek(0.5 * x[c]);
      differing += !same_bits(y[c], expected) || !same_bits(bank.value(c), expected) ||
                   bank.status(c) != alone[c].status() ||
                   !same_bits(bank.peek(c, 0.5 * x[c]), peek_alone);
      bounds_differing += bank.error_bound(c) != alone[c].error_bound();
    }
  }
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(bounds_differing, 0);
  for (std::size_t c = 0; c < channels.size(); ++c) {
    EXPECT_EQ(bank.non_finite_inputs(c), 1u) << c;
    EXPECT_EQ(bank.steps_beyond_memory(c), alone[c].steps_beyond_memory()) << c;
  }
  EXPECT_EQ(bank.status(5), Status::beyond_memory);  // 6000 samples > 5000
  EXPECT_GT(bank.steps_beyond_memory(5), 0u);
  EXPECT_EQ(bank.steps(), 6000u);
}

TEST(SoeBank, TheKernelsGiveTheSameBits) {
  if (robosmc::best_soe_kernel() != SoeKernel::avx2) GTEST_SKIP() << "this CPU has no AVX2";
  const std::vector<SoeParams> channels = mixed_channels();
  SoeBank portable, avx2;
  ASSERT_FALSE(portable.configure(channels, SoeKernel::portable));
  ASSERT_FALSE(avx2.configure(channels, SoeKernel::avx2));
  EXPECT_EQ(portable.kernel(), SoeKernel::portable);
  EXPECT_EQ(avx2.kernel(), SoeKernel::avx2);
  std::vector<double> x(channels.size()), a(channels.size()), b(channels.size());
  int differing = 0;
  for (int k = 0; k < 20000; ++k) {
    for (std::size_t c = 0; c < channels.size(); ++c) x[c] = input(c, k);
    portable.update(x, a);
    avx2.update(x, b);
    for (std::size_t c = 0; c < channels.size(); ++c) differing += !same_bits(a[c], b[c]);
  }
  EXPECT_EQ(differing, 0);
}

TEST(SoeBank, ChannelsFollowFullMemoryGrunwaldLetnikovWithinTheirBound) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the (double) SoeBank is compared with the float GL within a bound of 1e-6 relative and below");
  const std::vector<SoeParams> channels = {params(0.7, 1e-6, 20000, true), params(1.3, 1e-9, 20000),
                                           params(-0.3, 1e-6, 20000)};
  SoeBank bank;
  ASSERT_FALSE(bank.configure(channels));
  std::vector<robosmc::GrunwaldLetnikov> gl(channels.size());
  for (std::size_t c = 0; c < channels.size(); ++c) {
    robosmc::GlParams p;
    p.order = channels[c].order;
    p.sample_time = channels[c].sample_time;
    p.caputo = channels[c].caputo;
    p.memory = robosmc::GlMemory::full(20000 * p.sample_time);
    ASSERT_FALSE(gl[c].configure(p));
    gl[c].reset(0.0);
  }
  bank.reset(0.0);
  std::vector<double> x(channels.size()), y(channels.size());
  std::vector<double> worst(channels.size(), 0.0);
  for (int k = 0; k < 20000; ++k) {
    for (std::size_t c = 0; c < channels.size(); ++c)
      x[c] = std::sin(2e-3 * k * (1.0 + static_cast<double>(c)));
    bank.update(x, y);
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const double err = std::abs(y[c] - gl[c].update(x[c]));
      // the documented bound, plus rounding of sums of ~10^4 terms
      const double allowed = bank.error_bound(c) + 1e-11 * std::max(1.0, std::abs(y[c]));
      worst[c] = std::max(worst[c], err / allowed);
    }
  }
  for (std::size_t c = 0; c < channels.size(); ++c) EXPECT_LE(worst[c], 1.0) << "channel " << c;
}

TEST(SoeBank, WrongSizesReadAndWriteNothing) {
  SoeBank bank;
  ASSERT_FALSE(bank.configure(std::vector<SoeParams>(3, params(0.7, 1e-6, 1000))));
  std::vector<double> x = {1.0, 2.0, 3.0}, y = {7.0, 7.0, 7.0};
  bank.update(x, y);
  const std::vector<double> after_one = y;
  std::vector<double> short_out = {9.0, 9.0};
  bank.update(x, short_out);
  EXPECT_EQ(short_out, (std::vector<double>{9.0, 9.0}));
  bank.update(std::span<const double>(x.data(), 2), y);
  EXPECT_EQ(y, after_one);
  EXPECT_EQ(bank.steps(), 1u);  // the wrong calls did not advance the history
  for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(bank.status(c), Status::size_mismatch);
  bank.reset(std::vector<double>{0.0, 0.0});  // a reset of the wrong size clears nothing
  EXPECT_EQ(bank.steps(), 1u);
  bank.reset(std::vector<double>{0.0, 0.0, 0.0});
  EXPECT_EQ(bank.steps(), 0u);
  EXPECT_EQ(bank.status(0), Status::ok);
}

TEST(SoeBank, ErrorsNameTheChannelAndKeepNothing) {
  SoeBank bank;
  auto channels = std::vector<SoeParams>(3, params(0.7, 1e-6, 1000));
  channels[2].tolerance = 1.0;
  auto err = bank.configure(channels, std::nullopt, "joint");
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message.rfind("joint 2: tolerance = 1", 0), 0u) << err->message;
  EXPECT_FALSE(bank.configured());
  err = bank.configure({});
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("channels"), std::string::npos) << err->message;
  std::vector<double> y = {5.0};
  bank.update(std::vector<double>{1.0}, y);
  EXPECT_EQ(y[0], 0.0);  // not configured: zero out
  if (robosmc::best_soe_kernel() != SoeKernel::avx2) {
    err = bank.configure(std::vector<SoeParams>(1, params(0.7, 1e-6, 1000)), SoeKernel::avx2);
    ASSERT_TRUE(err);
    EXPECT_NE(err->message.find("AVX2"), std::string::npos) << err->message;
  }
}

TEST(SoeBank, NoAllocationInResetUpdateAndPeek) {
  SoeBank bank;
  ASSERT_FALSE(bank.configure(mixed_channels()));
  std::vector<double> initial(bank.channels(), 0.5), x(bank.channels()), y(bank.channels());
  robosmc::test::AllocationScope scope;
  bank.reset(initial);
  bank.reset(0.0);
  double acc = 0.0;
  for (int k = 0; k < 2000; ++k) {
    for (std::size_t c = 0; c < x.size(); ++c) x[c] = input(c, k);
    bank.update(x, y);
    for (std::size_t c = 0; c < x.size(); ++c)
      acc += y[c] + bank.peek(c, x[c]) + bank.error_bound(c);
  }
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_TRUE(std::isfinite(acc));
}

}  // namespace
