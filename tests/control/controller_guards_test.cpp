// The guards of Controller::update() (control/controller.hpp) and their counts:
//  - on pd, ffotsmc_spo, galicki_tsm and issosm, a crafted sequence triggers each guard once or
//    twice: every held sample returns its status and holds the last command bit for bit, leaves
//    the law untouched (a twin fed only the good samples commands the same bits at each of
//    them), a late sample is computed, and the counts and first times are exactly the injected
//    ones; reset() clears them;
//  - for every registered controller type, a random sequence of bad samples (ROBOSMC_GUARD_SEED,
//    default 7) never yields a non-finite torque nor an allocation, and every guard's count
//    equals the number of samples of its kind injected.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include "app/papers/registry.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "support/alloc_counter.hpp"
#include "support/controller_nodes.hpp"

namespace robosmc {
namespace {

constexpr Eigen::Index kDof = 3;
constexpr double kH = 1e-3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::unique_ptr<Controller> make(const std::string& type) {
  YAML::Node node = test::controller_node(type);
  auto model = [] { return std::make_unique<PlanarArm>(PlanarArmParams::uniform(3, 0.5, 2.0)); };
  return app::registry().make_controller(app::YamlNode(node, "", "guards"),
                                         app::ControllerContext{kDof, kH, model});
}

InputGuards bounds() {
  InputGuards g;
  g.q_min = Vector::Constant(kDof, -2.0);
  g.q_max = Vector::Constant(kDof, 2.0);
  g.qdot_max = Vector::Constant(kDof, 50.0);
  return g;
}

// a smooth, plausible sample at t
void smooth(double t, JointState& x, Reference& r) {
  for (Eigen::Index i = 0; i < kDof; ++i) {
    const double p = static_cast<double>(i);
    x.q[i] = 0.3 * std::sin(3.0 * t + p);
    x.qdot[i] = 0.9 * std::cos(3.0 * t + p);
    r.q[i] = 0.2 * std::sin(t);
    r.qdot[i] = 0.2 * std::cos(t);
    r.qddot[i] = -0.2 * std::sin(t);
    r.qdddot[i] = -0.2 * std::cos(t);
  }
}

long count(const Controller& c, Status s) {
  return c.status_counts()[static_cast<std::size_t>(s)].count;
}
double first_t(const Controller& c, Status s) {
  return c.status_counts()[static_cast<std::size_t>(s)].first_t;
}

bool bits_equal(const Vector& a, const Vector& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

class Guards : public ::testing::TestWithParam<const char*> {};

TEST_P(Guards, EachGuardHoldsOrComputesAndIsCounted) {
  auto c = make(GetParam());
  auto twin = make(GetParam());
  ASSERT_FALSE(c->set_guards(kH, bounds()));
  ASSERT_FALSE(twin->set_guards(kH, bounds()));
  JointState x(kDof), x0(kDof);
  Reference r(kDof);
  Vector tau(kDof), twin_tau(kDof), last(kDof);
  c->reset(x0, 0.0);
  twin->reset(x0, 0.0);

  // a good sample: the twin sees it too and commands the same bits
  auto good = [&](double t, Status expected_at_least) {
    smooth(t, x, r);
    const Status s = c->update({t, x, r}, tau);
    EXPECT_GE(s, expected_at_least) << "t = " << t;
    (void)twin->update({t, x, r}, twin_tau);
    EXPECT_TRUE(bits_equal(tau, twin_tau)) << "t = " << t;
    last = tau;
  };
  // a bad sample: its status, the last command held exactly, nothing else
  auto bad = [&](double t, Status expected, const JointState& y) {
    smooth(std::isfinite(t) ? t : 0.0, x, r);
    EXPECT_EQ(c->update({t, y, r}, tau), expected) << "t = " << t;
    EXPECT_TRUE(bits_equal(tau, last)) << to_string(expected);
  };
  for (int k = 0; k < 5; ++k) good(k * kH, Status::ok);
  JointState y(kDof);
  smooth(4 * kH, y, r);
  bad(4 * kH, Status::sample_time_repeated, y);
  bad(3 * kH, Status::sample_time_backwards, y);
  bad(kNaN, Status::sample_time_not_finite, y);
  bad(kInf, Status::sample_time_not_finite, y);
  good(5 * kH, Status::ok);
  good(8 * kH, Status::late_sample);  // 3 h after the last: late, computed
  good(9 * kH, Status::ok);
  JointState corrupt = y;
  corrupt.q[1] = kNaN;
  bad(10 * kH, Status::input_not_finite, corrupt);
  corrupt.q[1] = 1e30;
  bad(11 * kH, Status::input_out_of_range, corrupt);
  corrupt = y;
  corrupt.qdot[2] = -80.0;
  bad(12 * kH, Status::input_out_of_range, corrupt);
  good(13 * kH, Status::ok);

  EXPECT_EQ(count(*c, Status::sample_time_repeated), 1);
  EXPECT_EQ(count(*c, Status::sample_time_backwards), 1);
  EXPECT_EQ(count(*c, Status::sample_time_not_finite), 2);
  EXPECT_EQ(count(*c, Status::late_sample), 1);
  EXPECT_EQ(count(*c, Status::input_not_finite), 1);
  EXPECT_EQ(count(*c, Status::input_out_of_range), 2);
  EXPECT_DOUBLE_EQ(first_t(*c, Status::sample_time_repeated), 4 * kH);
  EXPECT_DOUBLE_EQ(first_t(*c, Status::sample_time_backwards), 3 * kH);
  EXPECT_TRUE(std::isnan(first_t(*c, Status::sample_time_not_finite)));
  EXPECT_DOUBLE_EQ(first_t(*c, Status::late_sample), 8 * kH);
  EXPECT_DOUBLE_EQ(first_t(*c, Status::input_out_of_range), 11 * kH);
  long total = 0;
  for (const StatusCount& sc : c->status_counts()) total += sc.count;
  EXPECT_GE(total, 16);  // every sample counted at least once
  // the twin saw the good samples only: no guard fired there but lateness (8 h after 5 h, 13 h
  // after 9 h)
  EXPECT_EQ(count(*twin, Status::late_sample), 2);
  EXPECT_EQ(count(*twin, Status::input_out_of_range), 0);

  c->reset(x0, 0.0);
  for (const StatusCount& sc : c->status_counts()) EXPECT_EQ(sc.count, 0);
  // after reset the first sample has no previous time: t = 0 again is not repeated
  smooth(0.0, x, r);
  EXPECT_NE(c->update({0.0, x, r}, tau), Status::sample_time_repeated);
}

INSTANTIATE_TEST_SUITE_P(Representative, Guards,
                         ::testing::Values("pd", "ffotsmc_spo", "galicki_tsm", "issosm"));

TEST(Guards, NoExpectedPeriodNoLateness) {
  auto c = make("pd");
  JointState x(kDof);
  Reference r(kDof);
  Vector tau(kDof);
  c->reset(x, 0.0);
  EXPECT_EQ(c->update({0.0, x, r}, tau), Status::ok);
  EXPECT_EQ(c->update({1.0, x, r}, tau), Status::ok);  // period unknown (0): never late
  ASSERT_FALSE(c->set_guards(kH, {}));
  c->reset(x, 0.0);
  EXPECT_EQ(c->update({0.0, x, r}, tau), Status::ok);
  EXPECT_EQ(c->update({1.5 * kH, x, r}, tau), Status::ok);  // 1.5 h: on time (late is > 1.5 h)
  EXPECT_EQ(c->update({1.5 * kH + 1.6 * kH, x, r}, tau), Status::late_sample);
}

TEST(Guards, BadSettingsAreRefusedWithTheRule) {
  auto c = make("pd");
  InputGuards g;
  g.late_factor = 1.0;
  ASSERT_TRUE(c->set_guards(kH, g));
  EXPECT_EQ(c->set_guards(kH, g)->message, "late_factor = 1 must be > 1");
  g = bounds();
  g.q_max[1] = -3.0;
  EXPECT_EQ(c->set_guards(kH, g)->message, "q_max[1] = -3 must be > q_min[1] = -2");
  g = bounds();
  g.qdot_max = Vector::Constant(2, 1.0);
  EXPECT_NE(c->set_guards(kH, g)->message.find("qdot_max"), std::string::npos);
  EXPECT_TRUE(c->set_guards(-1.0, {}));
}

// the kinds of bad sample the random sequence injects
enum class Bad { repeated, backwards, time_nan, late, input_nan, q_range, qdot_range, count };

TEST(Guards, EveryTypeCountsEveryBadSampleAndStaysFinite) {
  const char* env = std::getenv("ROBOSMC_GUARD_SEED");
  std::mt19937_64 rng(env ? std::stoul(env) : 7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int types = 0;
  for (const auto& type : app::registry().controllers()) {
    std::unique_ptr<Controller> c;
    try {
      c = make(type.type);
    } catch (const app::ScenarioError&) {
      continue;  // a type without defaults for every key
    }
    ++types;
    SCOPED_TRACE(type.type);
    ASSERT_FALSE(c->set_guards(kH, bounds()));
    JointState x(kDof), y(kDof);
    Reference r(kDof);
    Vector tau(kDof), last = Vector::Zero(kDof);
    std::array<long, static_cast<std::size_t>(Bad::count)> injected{};
    double t = 0.0;       // the next on-time sample
    double last_t = 0.0;  // the last valid sample time
    test::AllocationScope scope;
    c->reset(x, 0.0);
    for (int k = 0; k < 400; ++k) {
      const bool inject = k > 0 && u(rng) < 0.3;
      const auto kind = static_cast<Bad>(rng() % static_cast<unsigned>(Bad::count));
      double at = t;
      if (inject && kind == Bad::late) at = last_t + kH * (1.6 + 5.0 * u(rng));
      smooth(at, x, r);
      y = x;
      if (inject) {
        ++injected[static_cast<std::size_t>(kind)];
        switch (kind) {
          case Bad::repeated: at = last_t; break;
          case Bad::backwards: at = last_t - kH * (1.0 + 10.0 * u(rng)); break;
          case Bad::time_nan: at = u(rng) < 0.5 ? kNaN : -kInf; break;
          case Bad::input_nan: y.q[rng() % kDof] = kNaN; break;
          case Bad::q_range: y.q[rng() % kDof] = (u(rng) < 0.5 ? -1.0 : 1.0) * 1e30; break;
          case Bad::qdot_range: y.qdot[rng() % kDof] = 1e6; break;
          case Bad::late: case Bad::count: break;
        }
      }
      const Status s = c->update({at, y, r}, tau);
      ASSERT_TRUE(tau.allFinite()) << "sample " << k;
      if (inject && kind != Bad::late) {
        ASSERT_TRUE(bits_equal(tau, last)) << "sample " << k << ": " << to_string(s);
      }
      const bool bad_time = inject && (kind == Bad::repeated || kind == Bad::backwards ||
                                       kind == Bad::time_nan);
      if (!bad_time) {  // a valid time becomes the previous one, whatever the inputs
        last_t = at;
        t = at + kH;
      }
      last = tau;
    }
    EXPECT_EQ(scope.count(), 0u) << "allocations in reset() and update()";
    auto n = [&](Bad b) { return injected[static_cast<std::size_t>(b)]; };
    EXPECT_EQ(count(*c, Status::sample_time_repeated), n(Bad::repeated));
    EXPECT_EQ(count(*c, Status::sample_time_backwards), n(Bad::backwards));
    EXPECT_EQ(count(*c, Status::sample_time_not_finite), n(Bad::time_nan));
    EXPECT_EQ(count(*c, Status::late_sample), n(Bad::late));
    EXPECT_EQ(count(*c, Status::input_not_finite), n(Bad::input_nan));
    EXPECT_EQ(count(*c, Status::input_out_of_range), n(Bad::q_range) + n(Bad::qdot_range));
  }
  EXPECT_GE(types, 10) << "too few controller types built with their defaults";
}

}  // namespace
}  // namespace robosmc
