// Randomised guards of the real-time contract, for every controller registered in the app: on
// random measurements and references (with spikes, huge values, NaN and inf) update() never
// writes a non-finite torque, and a non-finite input holds the last command exactly.
// ROBOSMC_CONTROLLER_CASES (default 12) and ROBOSMC_CONTROLLER_SEED (default 18) set the count
// and the seed; a failure prints the seed, the case and the controller.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

#include "app/papers/catalog.hpp"
#include "robosmc/model/planar_arm.hpp"

namespace robosmc {
namespace {

unsigned long env_or(const char* name, unsigned long fallback) {
  const char* v = std::getenv(name);
  return v ? std::stoul(v) : fallback;
}

// mostly a smooth signal, sometimes a spike, a huge value or a non-finite one
double random_value(std::mt19937_64& rng, double smooth) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = u(rng);
  if (r < 0.01) return std::numeric_limits<double>::quiet_NaN();
  if (r < 0.015) return (u(rng) < 0.5 ? -1.0 : 1.0) * std::numeric_limits<double>::infinity();
  if (r < 0.02) return (u(rng) < 0.5 ? -1.0 : 1.0) * 1e300;
  if (r < 0.05) return 1e4 * (u(rng) - 0.5);
  return smooth + 0.01 * (u(rng) - 0.5);
}

TEST(ControllerRandom, NeverANonFiniteTorqueAndNonFiniteInputsHold) {
  const unsigned long cases = env_or("ROBOSMC_CONTROLLER_CASES", 12);
  const unsigned long seed = env_or("ROBOSMC_CONTROLLER_SEED", 18);
  const Eigen::Index n = 3;
  auto model = [] { return std::make_unique<PlanarArm>(PlanarArmParams::uniform(3, 0.5, 2.0)); };
  std::mt19937_64 rng(seed);
  for (const auto& type : app::registry().controllers()) {
    YAML::Node node;
    node["type"] = type.type;
    app::ControllerContext ctx{n, 1e-3, model};
    auto c = app::registry().make_controller(app::YamlNode(node, "", "test"), ctx);
    for (unsigned long k = 0; k < cases; ++k) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", case " + std::to_string(k) + ": " +
                   type.type);
      JointState x(n);
      Reference r(n);
      Vector tau(n), last = Vector::Zero(n);
      c->reset(x, 0.0);
      for (int step = 0; step < 200; ++step) {
        const double t = 1e-3 * step;
        for (Eigen::Index i = 0; i < n; ++i) {
          x.q[i] = random_value(rng, 0.3 * std::sin(3.0 * t + static_cast<double>(i)));
          x.qdot[i] = random_value(rng, 0.9 * std::cos(3.0 * t + static_cast<double>(i)));
          r.q[i] = random_value(rng, 0.2 * std::sin(t));
          r.qdot[i] = random_value(rng, 0.2 * std::cos(t));
          r.qddot[i] = random_value(rng, -0.2 * std::sin(t));
          r.qdddot[i] = random_value(rng, -0.2 * std::cos(t));
        }
        const bool finite_input = x.q.allFinite() && x.qdot.allFinite() && r.q.allFinite() &&
                                  r.qdot.allFinite() && r.qddot.allFinite() && r.qdddot.allFinite();
        const Status st = c->update({t, x, r}, tau);
        ASSERT_TRUE(tau.allFinite()) << "step " << step;
        if (!finite_input) {
          EXPECT_EQ(st, Status::input_not_finite);
          EXPECT_EQ(tau, last) << "step " << step;
        }
        last = tau;
      }
    }
  }
}

}  // namespace
}  // namespace robosmc
