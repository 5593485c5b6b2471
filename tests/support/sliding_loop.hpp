#pragma once
/// \file
/// The scalar sliding loop ṡ = w + ρ in discrete time, around any controller whose law is
/// τ = J (q̈_d − Λ ė + w) + ĥ on one horizontal rod (test::rod(), J = 1 kg·m², ĥ = 0): the rod is
/// held at q = q_d = 0 with q̇ = s, so the controller's torque gives w = τ/J + Λ s, and the loop
/// advances s_{k+1} = s_k + h (w_k + ρ̄_k), ρ̄_k the mean of ρ over the sample — the setting of the
/// discretization papers (no ZOH effects of the arm, no noise).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "robosmc/control/controller.hpp"

namespace robosmc::test {

/// The mean of ρ over [a, b].
using PerturbationMean = std::function<double(double a, double b)>;

/// s_k for k = 0..steps; `each(k)` runs after sample k's update (e.g. to read internals).
inline std::vector<double> sliding_loop(Controller& c, double Lambda, double h, int steps,
                                        double s0, const PerturbationMean& rho_mean,
                                        const std::function<void(int)>& each = {}) {
  JointState x(1);
  Reference r(1);
  Vector tau(1);
  x.qdot[0] = s0;
  c.reset(x, 0.0);
  std::vector<double> s{s0};
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    EXPECT_EQ(c.update({t, x, r}, tau), Status::ok);
    const double w = tau[0] + Lambda * x.qdot[0];  // J = 1
    x.qdot[0] += h * (w + rho_mean(t, t + h));
    s.push_back(x.qdot[0]);
    if (each) each(k);
  }
  return s;
}

/// max |x_k| over k >= from.
inline double max_abs(const std::vector<double>& x, std::size_t from) {
  double m = 0.0;
  for (std::size_t k = from; k < x.size(); ++k) m = std::max(m, std::abs(x[k]));
  return m;
}

/// The mean of A sin ωt over [a, b].
inline PerturbationMean sine_mean(double A, double omega) {
  return [A, omega](double a, double b) {
    return A * (std::cos(omega * a) - std::cos(omega * b)) / (omega * (b - a));
  };
}

}  // namespace robosmc::test
