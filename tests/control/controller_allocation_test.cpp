// The real-time contract: no heap allocation in reset() and update() after configure(), for every
// controller registered in the app, in each variant its enumeration keys name (so a new controller
// and a new discretization are covered as soon as they are registered).
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <sstream>
#include <string>
#include <vector>

#include "app/papers/registry.hpp"
#include "robosmc/model/mujoco_model.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "support/alloc_counter.hpp"
#include "support/controller_nodes.hpp"

namespace robosmc {
namespace {

/// Allocations made by `steps` reset+update calls of a configured controller, with one
/// non-finite measurement and one call of each wrongly sized argument half way.
std::size_t allocations_in_loop(Controller& c, Eigen::Index n, int steps) {
  JointState x(n), wrong_x(n + 1);
  Reference r(n), wrong_r(n + 1);
  Vector tau(n), wrong_tau(n + 1);
  for (Eigen::Index i = 0; i < n; ++i) {
    x.q[i] = 0.1 * static_cast<double>(i + 1);
    r.q[i] = -0.05 * static_cast<double>(i);
  }
  test::AllocationScope scope;
  c.reset(x, 0.0);
  for (int k = 0; k < steps; ++k) {
    const double t = 1e-3 * k;
    r.q[0] = std::sin(t);
    r.qdot[0] = std::cos(t);
    x.q[0] += 1e-4;
    // any status: the allocations are what is counted
    (void)c.update({t, x, r}, tau);
    if (k == steps / 2) {  // the non-finite, wrong-size and sample-time guards too
      const double t_bad = t + 0.5e-3;  // between two samples: a valid time
      x.q[0] = std::nan("");
      EXPECT_EQ(c.update({t_bad, x, r}, tau), Status::input_not_finite);
      x.q[0] = 0.1;
      EXPECT_EQ(c.update({t_bad, wrong_x, r}, tau), Status::size_mismatch);
      EXPECT_EQ(c.update({t_bad, x, wrong_r}, tau), Status::size_mismatch);
      EXPECT_EQ(c.update({t_bad, x, r}, wrong_tau), Status::size_mismatch);
      EXPECT_EQ(c.update({t_bad, x, r}, tau), Status::sample_time_repeated);
      EXPECT_EQ(c.update({t, x, r}, tau), Status::sample_time_backwards);
      EXPECT_EQ(c.update({std::nan(""), x, r}, tau), Status::sample_time_not_finite);
    }
  }
  return scope.count();
}

/// A controller that breaks the contract, to show the check can fail.
class AllocatingController final : public Controller {
 public:
  void configure(Eigen::Index n) { set_dof(n); }
  std::string_view type() const noexcept override { return "allocating"; }

 protected:
  void do_reset(const JointState&, double) noexcept override {}
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override {
    Vector e = in.reference.q - in.measured.q;  // a temporary vector: one allocation
    tau = e;
    return Status::ok;
  }
};

struct PlantCase {
  const char* name;
  std::function<std::unique_ptr<RobotModel>()> model;
};

std::vector<PlantCase> plants() {
  return {
      {"planar_arm(3)",
       [] { return std::make_unique<PlanarArm>(PlanarArmParams::uniform(3, 0.5, 2.0)); }},
      {"panda",
       [] { return MujocoModel::load(ROBOSMC_SOURCE_DIR "/robots/panda_arm_torque.xml"); }},
  };
}

TEST(ControllerAllocation, DetectorCatchesAnAllocatingUpdate) {
  AllocatingController c;
  c.configure(3);
#ifdef EIGEN_RUNTIME_NO_MALLOC
  // a sanitizer build, where Eigen's allocation while counting fails Eigen's assertion
  // (support/alloc_counter.hpp)
  EXPECT_DEATH(allocations_in_loop(c, 3, 10), "heap allocation is forbidden");
#else
  EXPECT_GT(allocations_in_loop(c, 3, 10), 0u);
#endif
}

// The type's defaults, and each word of each of its enumeration keys ("one of a, b" in the key
// table), e.g. every discretization.
std::vector<YAML::Node> variants(const app::ControllerType& type) {
  YAML::Node base = test::controller_node(type.type);
  if (type.type == "pd") base["gravity_compensation"] = true;
  std::vector<YAML::Node> nodes{base};
  for (const app::KeyDoc& k : type.keys()) {
    const auto at = k.rule.find("one of ");
    if (at == std::string::npos) continue;
    const std::string list = k.rule.substr(at + 7);
    std::stringstream words(list.substr(0, list.find(';')));
    for (std::string w; std::getline(words, w, ',');) {
      YAML::Node node = YAML::Clone(base);
      node[k.name] = w.substr(w.find_first_not_of(' '));
      nodes.push_back(node);
    }
  }
  return nodes;
}

TEST(ControllerAllocation, NoRegisteredControllerAllocatesAfterConfigure) {
  ASSERT_FALSE(app::registry().controllers().empty());
  std::size_t checked = 0;
  for (const auto& plant : plants()) {
    const Eigen::Index n = plant.model()->dof();
    for (const auto& type : app::registry().controllers()) {
      for (const YAML::Node& node : variants(type)) {
        ++checked;
        SCOPED_TRACE(std::string(plant.name) + ": " + YAML::Dump(node));
        app::ControllerContext ctx{n, 1e-3, plant.model};
        std::unique_ptr<Controller> c;
        ASSERT_NO_THROW(c = app::registry().make_controller(app::YamlNode(node, "", "test"), ctx));
        ASSERT_TRUE(c && c->configured());
        EXPECT_EQ(allocations_in_loop(*c, n, 200), 0u);
      }
    }
  }
  // the variants are there: more than three per type on each plant
  EXPECT_GT(checked, 2 * 3 * app::registry().controllers().size());
}

}  // namespace
}  // namespace robosmc
