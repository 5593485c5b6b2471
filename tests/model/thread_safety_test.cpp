// Every model from several threads at once, one instance each: the instance is made inside its
// thread (the MuJoCo model loaded there, all threads loading together), and a fixed sequence of
// queries at pseudo-random states gives the same bits as the same sequence run alone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <latch>
#include <memory>
#include <ostream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "robosmc/model/comau_smart3.hpp"
#include "robosmc/model/edda.hpp"
#include "robosmc/model/mujoco_model.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "robosmc/model/siso_axis.hpp"

namespace robosmc {
namespace {

constexpr int kThreads = 4;
constexpr int kStates = 300;

using Factory = std::function<std::unique_ptr<RobotModel>()>;

struct ModelCase {
  std::string name;
  Factory make;
};
void PrintTo(const ModelCase& c, std::ostream* os) {
  *os << c.name;
}  // gtest's and ctest's name

template <typename Derived>
void append(std::vector<double>& out, const Eigen::DenseBase<Derived>& x) {
  out.insert(out.end(), x.derived().data(), x.derived().data() + x.size());
}

// M(q), C(q, q̇), g(q), inverse and forward dynamics at kStates pseudo-random states (the same
// states in every call), every double in the order computed
std::vector<double> query_trace(RobotModel& model) {
  const Eigen::Index n = model.dof();
  std::mt19937_64 rng(20240611u);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto random = [&](double scale) {
    Vector v(n);
    for (Eigen::Index i = 0; i < n; ++i) v[i] = scale * unit(rng);
    return v;
  };
  Matrix M(n, n), C(n, n);
  Vector g(n), tau(n), qddot(n);
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(kStates * (2 * n * n + 3 * n)));
  for (int k = 0; k < kStates; ++k) {
    const Vector q = random(M_PI), qdot = random(2.0), accel = random(5.0), torque = random(20.0);
    model.mass_matrix(q, M);
    model.coriolis_matrix(q, qdot, C);
    model.gravity(q, g);
    model.inverse_dynamics(q, qdot, accel, tau);
    model.forward_dynamics(q, qdot, torque, qddot);
    append(out, M);
    append(out, C);
    append(out, g);
    append(out, tau);
    append(out, qddot);
  }
  return out;
}

// "" when bit for bit equal, else where they first differ
std::string difference(const std::vector<double>& got, const std::vector<double>& expected) {
  if (got.size() != expected.size())
    return std::to_string(got.size()) + " values, expected " + std::to_string(expected.size());
  for (std::size_t i = 0; i < got.size(); ++i)
    if (std::memcmp(&got[i], &expected[i], sizeof(double)) != 0)
      return "value " + std::to_string(i) + " differs";
  return "";
}

// runs `work` in kThreads threads released together; returns each thread's trace, or the
// message of what it threw (in `errors`)
std::vector<std::vector<double>> in_threads(const std::function<std::vector<double>()>& work,
                                            std::vector<std::string>& errors) {
  std::vector<std::vector<double>> traces(kThreads);
  errors.assign(kThreads, "");
  std::latch start(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      start.arrive_and_wait();
      try {
        traces[t] = work();
      } catch (const std::exception& e) {
        errors[t] = e.what();
      }
    });
  for (auto& th : threads) th.join();
  return traces;
}

class ModelThreadSafety : public ::testing::TestWithParam<ModelCase> {};

TEST_P(ModelThreadSafety, OwnInstancePerThreadGivesTheSerialBits) {
  const Factory& make = GetParam().make;
  const std::vector<double> expected = query_trace(*make());
  ASSERT_FALSE(expected.empty());
  std::vector<std::string> errors;
  const auto traces = in_threads([&] { return query_trace(*make()); }, errors);
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(errors[t], "") << "thread " << t;
    EXPECT_EQ(difference(traces[t], expected), "") << "thread " << t;
  }
}

TEST_P(ModelThreadSafety, ClonesOfOneModelMadeInEachThreadGiveTheSerialBits) {
  // clone() is const: several threads may copy one prototype at once, then each uses its copy
  const std::unique_ptr<const RobotModel> prototype = GetParam().make();
  const std::vector<double> expected = query_trace(*prototype->clone());
  std::vector<std::string> errors;
  const auto traces = in_threads([&] { return query_trace(*prototype->clone()); }, errors);
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(errors[t], "") << "thread " << t;
    EXPECT_EQ(difference(traces[t], expected), "") << "thread " << t;
  }
}

PlanarArmParams planar3_with_friction() {
  PlanarArmParams p = PlanarArmParams::uniform(3, 0.7, 2.0);
  p.armature = Vector{{0.1, 0.1, 0.05}};
  p.viscous_friction = Vector{{1.0, 0.5, 0.2}};
  p.coulomb_friction = Vector{{2.0, 1.0, 0.5}};
  return p;
}

EddaParams edda_with_friction() {
  EddaParams p;
  p.viscous_friction = Vector{{0.5, 0.3}};
  p.coulomb_friction = Vector{{5.0, 5.0}};  // Galicki's experiment 2
  return p;
}

INSTANTIATE_TEST_SUITE_P(
    Models, ModelThreadSafety,
    ::testing::Values(
        ModelCase{"planar_arm",
                  [] { return std::make_unique<PlanarArm>(planar3_with_friction()); }},
        ModelCase{"edda", [] { return std::make_unique<EddaModel>(edda_with_friction()); }},
        ModelCase{"comau_smart3",
                  [] { return std::make_unique<PlanarArm>(comau_smart3_params()); }},
        ModelCase{"siso_axis", [] { return std::make_unique<SisoAxis>(SisoAxisParams{}); }},
        ModelCase{"mujoco_panda",
                  [] {
                    return MujocoModel::load(std::string(ROBOSMC_SOURCE_DIR) +
                                             "/robots/panda_arm_torque.xml");
                  }}),
    [](const ::testing::TestParamInfo<ModelCase>& param) { return param.param.name; });

}  // namespace
}  // namespace robosmc
