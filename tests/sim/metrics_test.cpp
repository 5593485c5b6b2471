#include "robosmc/sim/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "support/alloc_counter.hpp"
#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using robosmc::test::near;
using robosmc::test::Tolerance;

Vector vec(std::initializer_list<double> values) {
  Vector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

bool all_nan(const Vector& v) {
  return v.size() > 0 && v.array().isNaN().all();
}

void expect_all_nan(const Metrics& m) {
  EXPECT_TRUE(all_nan(m.mae));
  EXPECT_TRUE(std::isnan(m.rms_norm));
  EXPECT_TRUE(all_nan(m.max_abs));
  EXPECT_TRUE(all_nan(m.final_abs));
  EXPECT_TRUE(all_nan(m.settling_time));
  EXPECT_TRUE(all_nan(m.chattering));
  EXPECT_TRUE(std::isnan(m.control_energy));
  if (m.mae_task) {
    EXPECT_TRUE(m.mae_task->array().isNaN().all());
  }
}

TEST(Metrics, ConstantErrorAndConstantTorque) {
  const double h = 0.01;
  const int n = 250;
  MetricsAccumulator acc;
  ASSERT_FALSE(acc.configure(2, h, false));
  const Vector e = vec({0.1, -0.2}), tau = vec({3.0, -4.0});
  for (int k = 0; k < n; ++k) acc.add(k * h, e, tau);
  const Metrics m = acc.result();
  EXPECT_EQ(m.samples, n);
  EXPECT_EQ(m.invalid_samples, 0);
  EXPECT_TRUE(near(m.mae, vec({0.1, 0.2}), Tolerance{1e-14}));
  EXPECT_TRUE(near(m.rms_norm, std::sqrt(0.05), Tolerance{1e-14}));
  EXPECT_TRUE(near(m.max_abs, vec({0.1, 0.2}), Tolerance{0.0}));
  EXPECT_TRUE(near(m.final_abs, vec({0.1, 0.2}), Tolerance{0.0}));
  // never inside the band: not settled
  EXPECT_TRUE(all_nan(m.settling_time));
  EXPECT_TRUE(near(m.chattering, Vector::Zero(2), Tolerance{0.0}));
  // energy of a constant torque: ‖τ‖² · N h = 25 · 2.5
  EXPECT_TRUE(near(m.control_energy, 25.0 * n * h, Tolerance{1e-12}));
  EXPECT_FALSE(m.mae_task);
}

TEST(Metrics, SinusoidalErrorOverWholePeriods) {
  // e = A sin(ω t) sampled 2000 times per period over 3 periods
  const double a = 0.3, period = 2.0, w = 2 * std::numbers::pi / period;
  const int per_period = 2000, n = 3 * per_period;
  const double h = period / per_period;
  MetricsAccumulator acc;
  ASSERT_FALSE(acc.configure(1, h, false));
  Vector e(1), tau = Vector::Zero(1);
  for (int k = 0; k < n; ++k) {
    e[0] = a * std::sin(w * k * h);
    acc.add(k * h, e, tau);
  }
  const Metrics m = acc.result();
  // mean |A sin| = 2A/π (the rectangle rule is second-order accurate here)
  EXPECT_TRUE(near(m.mae[0], 2 * a / std::numbers::pi, Tolerance{0.0, 1e-6}));
  // the mean of sin² over whole periods is exactly 1/2 for more than two samples per period
  EXPECT_TRUE(near(m.rms_norm, a / std::sqrt(2.0), Tolerance{0.0, 1e-12}));
  EXPECT_TRUE(near(m.max_abs[0], a, Tolerance{0.0, 1e-12}));
}

TEST(Metrics, ChatteringIsTotalVariationOverDuration) {
  // joint 0: square wave ±a switching every m samples; joint 1: constant
  const double a = 2.5, h = 1e-3;
  const int m_half = 7, n = 1000;
  MetricsAccumulator acc;
  ASSERT_FALSE(acc.configure(2, h, false));
  Vector e = Vector::Zero(2), tau(2);
  int switches = 0;
  for (int k = 0; k < n; ++k) {
    tau[0] = (k / m_half) % 2 == 0 ? a : -a;
    tau[1] = 1.0;
    if (k > 0 && k % m_half == 0) ++switches;
    acc.add(k * h, e, tau);
  }
  EXPECT_EQ(switches, (n - 1) / m_half);
  const Metrics m = acc.result();
  // Σ_{k=1}^{N−1} |τ_k − τ_{k−1}| / (N h) = switches · 2a / (N h)
  EXPECT_TRUE(near(m.chattering, vec({switches * 2 * a / (n * h), 0.0}), Tolerance{0.0, 1e-12}));
  // energy: every sample has ‖τ‖² = a² + 1
  EXPECT_TRUE(near(m.control_energy, (a * a + 1.0) * n * h, Tolerance{0.0, 1e-12}));
}

TEST(Metrics, SettlingTimeOfExponentialDecayAndOtherCases) {
  // joint 0: e^{−t}, settles at ln(1/b) to within one sample
  // joint 1: inside, leaves on [2, 3), back inside from t = 3 on
  // joint 2: always inside (settled at t0); joint 3: leaves at the end (NaN)
  const double h = 1e-3, b = 1e-3, t0 = 0.25;
  const int n = 10000;
  MetricsOptions options;
  options.settling_band = b;
  MetricsAccumulator acc;
  ASSERT_FALSE(acc.configure(4, h, false, options));
  Vector e(4), tau = Vector::Zero(4);
  for (int k = 0; k < n; ++k) {
    const double s = k * h, t = t0 + s;  // s: time since the start
    e << std::exp(-s), (s >= 2.0 && s < 3.0) ? 0.5 : 0.0, 0.5 * b, k == n - 1 ? 2 * b : 0.0;
    acc.add(t, e, tau);
  }
  const Metrics m = acc.result();
  const double expected = t0 + std::log(1.0 / b);
  EXPECT_GE(m.settling_time[0], expected);
  EXPECT_TRUE(near(m.settling_time[0], expected, Tolerance{h}));
  EXPECT_TRUE(near(m.settling_time[1], t0 + 3.0, Tolerance{h / 2}));
  EXPECT_EQ(m.settling_time[2], t0);
  EXPECT_TRUE(std::isnan(m.settling_time[3]));
  // the other error metrics of the decay
  EXPECT_EQ(m.max_abs[0], 1.0);
  EXPECT_TRUE(near(m.final_abs[0], std::exp(-(n - 1) * h), Tolerance{1e-15}));
  EXPECT_TRUE(near(m.final_abs[3], 2 * b, Tolerance{0.0}));
}

TEST(Metrics, TaskSpaceMae) {
  MetricsAccumulator acc;
  ASSERT_FALSE(acc.configure(2, 0.01, true));
  Vector e = Vector::Zero(2), tau = Vector::Zero(2);
  for (int k = 0; k < 100; ++k) {
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d task(0.01, -0.02, sign * (k < 50 ? 0.01 : 0.05));
    acc.add(k * 0.01, e, tau, &task);
  }
  const Metrics m = acc.result();
  ASSERT_TRUE(m.mae_task);
  EXPECT_TRUE(near(*m.mae_task, Eigen::Vector3d(0.01, 0.02, 0.03), Tolerance{1e-15}));
}

TEST(Metrics, NonFiniteSamplesMakeEveryMetricNan) {
  const Eigen::Vector3d task(0.0, 0.0, 0.0), bad_task(0.0, std::nan(""), 0.0);
  const Vector e = vec({0.1, 0.1}), tau = vec({1.0, 1.0});
  const Vector nan_e = vec({0.1, std::nan("")});
  const Vector inf_tau = vec({std::numeric_limits<double>::infinity(), 1.0});
  const Vector short_e = vec({0.1});
  struct Case {
    std::string name;
    Vector e, tau;
    const Eigen::Vector3d* task;
  };
  const Case cases[] = {{"nan error", nan_e, tau, &task},
                        {"inf torque", e, inf_tau, &task},
                        {"nan task error", e, tau, &bad_task},
                        {"missing task error", e, tau, nullptr},
                        {"wrong size", short_e, tau, &task}};
  MetricsAccumulator acc;
  ASSERT_FALSE(acc.configure(2, 0.01, true));
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    acc.reset();
    for (int k = 0; k < 10; ++k) acc.add(k * 0.01, e, tau, &task);
    acc.add(0.1, c.e, c.tau, c.task);
    for (int k = 11; k < 20; ++k) acc.add(k * 0.01, e, tau, &task);
    const Metrics m = acc.result();
    EXPECT_EQ(m.samples, 20);
    EXPECT_EQ(m.invalid_samples, 1);
    ASSERT_TRUE(m.mae_task);
    expect_all_nan(m);
  }
  // reset forgets the invalid sample
  acc.reset();
  acc.add(0.0, e, tau, &task);
  const Metrics m = acc.result();
  EXPECT_EQ(m.invalid_samples, 0);
  EXPECT_TRUE(near(m.mae, e, Tolerance{0.0}));
}

TEST(Metrics, NoSamplesGivesNan) {
  MetricsAccumulator acc;
  ASSERT_FALSE(acc.configure(3, 0.01, false));
  const Metrics m = acc.result();
  EXPECT_EQ(m.samples, 0);
  EXPECT_EQ(m.mae.size(), 3);
  expect_all_nan(m);
}

TEST(Metrics, ConfigureValidates) {
  MetricsAccumulator acc;
  auto err = acc.configure(0, 0.01, false);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "dof = 0 must be >= 1");
  err = acc.configure(2, 0.0, false);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "sample_time = 0 must be > 0 and finite");
  MetricsOptions options;
  options.settling_band = -1e-3;
  err = acc.configure(2, 0.01, false, options);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "settling_band = -0.001 must be > 0 and finite");
}

TEST(Metrics, ArraysGiveTheStreamingResult) {
  const int n = 300;
  const double h = 0.005;
  Vector t(n);
  Matrix e(n, 2), tau(n, 2), task(n, 3);
  MetricsAccumulator acc;
  ASSERT_FALSE(acc.configure(2, h, true));
  for (int k = 0; k < n; ++k) {
    t[k] = k * h;
    e.row(k) << std::exp(-10 * t[k]), 0.1 * std::cos(5 * t[k]);
    tau.row(k) << std::sin(40 * t[k]), k % 3 == 0 ? 1.0 : -0.5;
    task.row(k) << 0.01 * t[k], -0.02, 0.0;
    const Vector ek = e.row(k).transpose(), tauk = tau.row(k).transpose();
    const Eigen::Vector3d taskk = task.row(k).transpose();
    acc.add(t[k], ek, tauk, &taskk);
  }
  const Metrics streamed = acc.result();
  Metrics m;
  ASSERT_FALSE(compute_metrics(t, e, tau, h, m, &task));
  EXPECT_EQ(m.samples, n);
  EXPECT_TRUE(near(m.mae, streamed.mae, Tolerance{0.0}));
  EXPECT_TRUE(near(m.rms_norm, streamed.rms_norm, Tolerance{0.0}));
  EXPECT_TRUE(near(m.max_abs, streamed.max_abs, Tolerance{0.0}));
  EXPECT_TRUE(near(m.final_abs, streamed.final_abs, Tolerance{0.0}));
  EXPECT_TRUE(near(m.chattering, streamed.chattering, Tolerance{0.0}));
  EXPECT_TRUE(near(m.control_energy, streamed.control_energy, Tolerance{0.0}));
  EXPECT_TRUE(near(m.settling_time[0], streamed.settling_time[0], Tolerance{0.0}));
  EXPECT_TRUE(std::isnan(m.settling_time[1]));
  ASSERT_TRUE(m.mae_task);
  EXPECT_TRUE(near(*m.mae_task, *streamed.mae_task, Tolerance{0.0}));
  // without a task, and with inconsistent shapes
  ASSERT_FALSE(compute_metrics(t, e, tau, h, m));
  EXPECT_FALSE(m.mae_task);
  auto err = compute_metrics(t, e, Matrix(n, 3), h, m);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "tau is 300x3, expected 300x2 (like e)");
  err = compute_metrics(Vector(n - 1), e, tau, h, m);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "e has 300 rows, expected 299 (one per sample time)");
  EXPECT_TRUE(compute_metrics(t, e, tau, h, m, &e));
}

TEST(Metrics, ResetAndAddDoNotAllocate) {
  MetricsAccumulator acc;
  ASSERT_FALSE(acc.configure(7, 1e-3, true));
  Vector e = Vector::Constant(7, 0.01), tau = Vector::Constant(7, 2.0);
  const Eigen::Vector3d task(0.001, 0.0, -0.002);
  {
    robosmc::test::AllocationScope scope;
    acc.reset();
    for (int k = 0; k < 1000; ++k) {
      e[k % 7] = 1e-3 * k;
      tau[k % 7] = -tau[k % 7];
      acc.add(k * 1e-3, e, tau, &task);
    }
    acc.add(1.0, e, tau, nullptr);  // an invalid sample takes the same path
    EXPECT_EQ(scope.count(), 0u);
  }
  EXPECT_EQ(acc.samples(), 1001);
}

}  // namespace
}  // namespace robosmc
