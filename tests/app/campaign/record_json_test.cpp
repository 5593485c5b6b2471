// A run's record through JSON text and back (the MPI backend's message): every double bit for
// bit (-0.0, subnormals, the extremes, infinities, 300 000 random bit patterns), NaN back as
// NaN, every string byte for byte (also when it is not UTF-8), and a real run's record equal to
// the one written to the database.
#include "app/campaign/record_json.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <set>

#include "app/campaign/run_campaign.hpp"
#include "app/papers/registry.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

using limits = std::numeric_limits<double>;

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

double from_bits(std::uint64_t b) {
  double v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

// The same double: the same bits, or both NaN.
bool same(double a, double b) {
  return bits(a) == bits(b) || (std::isnan(a) && std::isnan(b));
}

RunRecord record_with(const std::vector<double>& values) {
  RunRecord r;
  r.run = 12;
  r.grid_point = 3;
  r.draw = 4;
  r.seed = (std::uint64_t{1} << 63) - 1;  // the largest seed (63 bits)
  r.parameters = R"([{"key":"plant.masses","edit":"scale","by":[0.9,1.1]}])";
  r.dimensions.push_back({"plant.masses", "", values.empty() ? 0.0 : values[0]});
  r.dimensions.push_back({"sensors.position_noise_std", "1e-05", limits::quiet_NaN()});
  ControllerRecord pd{"pd", "bound_exceeded", "max |e| = 0.7 rad > bound 0.5 rad", {}, 0.0213};
  for (std::size_t i = 0; i < values.size(); ++i)
    pd.metrics.push_back({"m" + std::to_string(i), static_cast<int>(i % 4), values[i]});
  r.controllers.push_back(pd);
  r.controllers.push_back({"ct", "error", "the controller threw", {}, 0.0});
  return r;
}

void expect_equal(const RunRecord& a, const RunRecord& b) {
  EXPECT_EQ(a.run, b.run);
  EXPECT_EQ(a.grid_point, b.grid_point);
  EXPECT_EQ(a.draw, b.draw);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.parameters, b.parameters);
  ASSERT_EQ(a.dimensions.size(), b.dimensions.size());
  for (std::size_t i = 0; i < a.dimensions.size(); ++i) {
    EXPECT_EQ(a.dimensions[i].key, b.dimensions[i].key);
    EXPECT_EQ(a.dimensions[i].label, b.dimensions[i].label);
    EXPECT_TRUE(same(a.dimensions[i].value, b.dimensions[i].value)) << i;
  }
  ASSERT_EQ(a.controllers.size(), b.controllers.size());
  for (std::size_t c = 0; c < a.controllers.size(); ++c) {
    const ControllerRecord &x = a.controllers[c], &y = b.controllers[c];
    EXPECT_EQ(x.controller, y.controller);
    EXPECT_EQ(x.status, y.status);
    EXPECT_EQ(x.message, y.message);
    EXPECT_TRUE(same(x.seconds, y.seconds));
    ASSERT_EQ(x.metrics.size(), y.metrics.size());
    for (std::size_t m = 0; m < x.metrics.size(); ++m) {
      EXPECT_EQ(x.metrics[m].metric, y.metrics[m].metric);
      EXPECT_EQ(x.metrics[m].joint, y.metrics[m].joint);
      EXPECT_TRUE(same(x.metrics[m].value, y.metrics[m].value))
          << x.metrics[m].metric << ": " << std::hexfloat << x.metrics[m].value << " read back as "
          << y.metrics[m].value;
    }
  }
}

TEST(RecordJson, SpecialDoublesRoundTripBitForBit) {
  const std::vector<double> values = {
      0.0,
      -0.0,
      1.0,
      -1.0,
      0.1,
      1.0 / 3.0,
      2.0 / 3.0,
      1e-300,
      1e300,
      123456789.123456789,
      limits::min(),         // the smallest normal
      limits::denorm_min(),  // the smallest subnormal, 4.94e-324
      -limits::denorm_min(),
      from_bits(0x000FFFFFFFFFFFFF),  // the largest subnormal
      from_bits(0x0008000000000001),  // a subnormal with its lowest bit set
      limits::max(),
      -limits::max(),
      limits::epsilon(),
      1.0 + limits::epsilon(),
      limits::infinity(),
      -limits::infinity(),
      limits::quiet_NaN(),
      -limits::quiet_NaN(),
      std::nextafter(1.0, 0.0),
      std::nextafter(0.0, 1.0),
      9007199254740993.0 /* 2^53 + 1 */};
  const RunRecord r = record_with(values);
  const std::string text = record_to_json(r);
  const RunRecord back = record_from_json(text);
  expect_equal(r, back);
  // -0.0 keeps its sign, infinities are not NaN, NaN is null
  EXPECT_TRUE(std::signbit(back.controllers[0].metrics[1].value));
  EXPECT_EQ(back.controllers[0].metrics[19].value, limits::infinity());
  EXPECT_EQ(back.controllers[0].metrics[20].value, -limits::infinity());
  EXPECT_TRUE(std::isnan(back.controllers[0].metrics[21].value));
  EXPECT_NE(text.find("\"inf\""), std::string::npos);
  EXPECT_NE(text.find("null"), std::string::npos);
  // and the text of the text is the same text
  EXPECT_EQ(record_to_json(back), text);
}

TEST(RecordJson, RandomBitPatternsRoundTripBitForBit) {
  std::mt19937_64 rng(20240611);
  std::vector<double> values;
  for (int i = 0; i < 300'000; ++i) {
    double v = from_bits(rng());
    if (std::isnan(v)) v = 0.5;  // NaN's payload is not kept (nor by the database)
    values.push_back(v);
  }
  // and numbers as the metrics are: ratios, small errors
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 50'000; ++i) values.push_back(u(rng) * std::pow(10.0, -12.0 * u(rng)));
  const RunRecord back = record_from_json(record_to_json(record_with(values)));
  const auto& m = back.controllers[0].metrics;
  ASSERT_EQ(m.size(), values.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < values.size(); ++i) differ += bits(m[i].value) != bits(values[i]);
  EXPECT_EQ(differ, 0u);
}

TEST(RecordJson, StringsRoundTripByteForByteEvenWhenNotUtf8) {
  RunRecord r = record_with({1.0});
  r.status = "invalid";
  r.message = std::string("bad byte \xff\xfe, a NUL \0 and a quote \" and \\ ", 40) + "ü→✓";
  r.controllers[0].message = "\xc3\x28 overlong \xc0\xaf, surrogate \xed\xa0\x80, tail \xe2\x82";
  r.controllers[1].controller = "caf\xc3\xa9";  // valid UTF-8 stays a string
  const std::string text = record_to_json(r);
  expect_equal(r, record_from_json(text));
  EXPECT_NE(text.find("\"hex\""), std::string::npos);
  EXPECT_NE(text.find("\"caf\xc3\xa9\""), std::string::npos);
}

TEST(RecordJson, MalformedTextIsARecordsError) {
  EXPECT_THROW(record_from_json("{"), RecordsError);
  EXPECT_THROW(record_from_json("{\"run\": 1}"), RecordsError);
  std::string text = record_to_json(record_with({1.0}));
  text.replace(text.find("1.0"), 3, "\"infinity\"");
  try {
    record_from_json(text);
    FAIL() << "expected a RecordsError";
  } catch (const RecordsError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a number, null, \"inf\" or \"-inf\""),
              std::string::npos)
        << e.what();
  }
}

TEST(RecordJson, RealRunsWrittenFromTheirJsonGiveTheSameDatabase) {
  const test::ScratchDir dir("record_json");
  std::ofstream(dir / "tiny.yaml") << R"(name: tiny
plant: {type: planar_arm, lengths: [1.0, 0.8], masses: [2.0, 1.8], torque_limit: [60.0, 30.0]}
trajectory: {type: quintic, q1: [0.5, 0.5], duration: 0.1}
sample_time: 0.001
duration: 0.05
sensors: {position_noise_std: 1.0e-4}
controllers:
  - {name: pd, type: pd, kp: 400.0, kd: 40.0}
  - {name: ct, type: computed_torque, kp: 400.0, kd: 40.0,
     model: {type: planar_arm, lengths: [1.0, 0.8], masses: [2.0, 1.5]}}
)";
  std::ofstream(dir / "c.yaml") << R"(name: c
scenario: tiny.yaml
draws: 3
error_bound: 0.275
vary:
  - {key: plant.masses, scale: {uniform: [0.8, 1.2]}, per_element: true}
  - {key: controllers.pd.kp, set: [400.0, 1.0e+9]}
)";
  const Campaign c = load_campaign((dir / "c.yaml").string(), registry());
  CampaignRecords direct((dir / "direct.sqlite").string(), CampaignRecords::Mode::create, &c);
  CampaignRecords through((dir / "json.sqlite").string(), CampaignRecords::Mode::create, &c);
  std::set<std::string> statuses;
  for (std::uint64_t i = 0; i < c.runs(); ++i) {
    const RunRecord r = run_one(c, registry(), plan_run(c, i));
    for (const ControllerRecord& cr : r.controllers) statuses.insert(cr.status);
    direct.write(r, "");
    through.write(record_from_json(record_to_json(r)), "");
  }
  EXPECT_EQ(through.digest(), direct.digest());
  EXPECT_EQ(statuses, (std::set<std::string>{"ok", "bound_exceeded"}));
}

}  // namespace
}  // namespace robosmc::app
