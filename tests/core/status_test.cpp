// The one status set: every value has its name, and the values are ordered by severity.
#include "robosmc/core/status.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <string>

namespace robosmc {
namespace {

// from the least to the most severe, as status.hpp documents them
constexpr std::array<Status, kStatusCount> kBySeverity = {
    Status::ok,
    Status::outside_layer,
    Status::saturated,
    Status::late_sample,
    Status::beyond_memory,
    Status::lipschitz_invalid,
    Status::input_out_of_range,
    Status::input_not_finite,
    Status::output_not_finite,
    Status::sample_time_repeated,
    Status::sample_time_backwards,
    Status::sample_time_not_finite,
    Status::size_mismatch,
    Status::not_configured,
};

TEST(Status, EveryValueHasItsName) {
  const std::array<std::string_view, kStatusCount> names = {"ok",
                                                            "outside_layer",
                                                            "saturated",
                                                            "late_sample",
                                                            "beyond_memory",
                                                            "lipschitz_invalid",
                                                            "input_out_of_range",
                                                            "input_not_finite",
                                                            "output_not_finite",
                                                            "sample_time_repeated",
                                                            "sample_time_backwards",
                                                            "sample_time_not_finite",
                                                            "size_mismatch",
                                                            "not_configured"};
  std::set<std::string_view> seen;
  for (int i = 0; i < kStatusCount; ++i) {
    const auto s = static_cast<Status>(i);
    EXPECT_EQ(to_string(s), names[std::size_t(i)]) << i;
    seen.insert(to_string(s));
  }
  EXPECT_EQ(seen.size(), std::size_t(kStatusCount));  // no two values share a name
  EXPECT_EQ(to_string(static_cast<Status>(kStatusCount)), "unknown");
  static_assert(to_string(Status::size_mismatch) == "size_mismatch");  // usable at compile time
}

TEST(Status, ValuesAreOrderedBySeverity) {
  EXPECT_EQ(static_cast<int>(Status::ok), 0);
  for (int i = 0; i < kStatusCount; ++i)
    EXPECT_EQ(static_cast<int>(kBySeverity[std::size_t(i)]), i) << i;
  EXPECT_TRUE(std::is_sorted(kBySeverity.begin(), kBySeverity.end()));
  // the ones the old per-kind enums ordered keep their order
  EXPECT_LT(Status::saturated, Status::input_not_finite);
  EXPECT_LT(Status::beyond_memory, Status::input_not_finite);
  EXPECT_LT(Status::lipschitz_invalid, Status::input_not_finite);
  EXPECT_LT(Status::outside_layer, Status::input_not_finite);
  EXPECT_LT(Status::input_not_finite, Status::output_not_finite);
  EXPECT_LT(Status::output_not_finite, Status::not_configured);
}

TEST(Status, WorstIsTheMoreSevere) {
  for (Status a : kBySeverity)
    for (Status b : kBySeverity) {
      EXPECT_EQ(worst(a, b), std::max(a, b));
      EXPECT_EQ(worst(a, b), worst(b, a));
    }
  EXPECT_EQ(worst(Status::ok, Status::saturated), Status::saturated);
  EXPECT_EQ(worst(Status::not_configured, Status::input_not_finite), Status::not_configured);
}

}  // namespace
}  // namespace robosmc
