// The payload keys (payload_mass, payload_offset, payload_inertia) of the plant types with an end
// effector: they reach the model, in the plant and in a controller's `model:` independently, 0 is
// no key bit for bit, `robosmc list` shows them, and bad values fail naming the key and the rule.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include "app/papers/registry.hpp"
#include "app/scenario/registry.hpp"
#include "app/scenario/scenario.hpp"
#include "robosmc/model/comau_smart3.hpp"
#include "robosmc/model/mujoco_model.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "support/scratch_dir.hpp"
#include "support/sim_fixtures.hpp"
#include "support/tolerance.hpp"

namespace robosmc::app {
namespace {

using test::near;

const std::string kPanda = std::string(ROBOSMC_SOURCE_DIR) + "/robots/panda_arm_torque.xml";

// line numbers matter: the error tests name them
const char* kScenario = R"(name: payload
plant:
  type: planar_arm
  lengths: [1.0, 0.8]
  masses: [2.0, 1.5]
  payload_mass: 0.7
  payload_offset: [0.1, 0, 0]
trajectory:
  type: constant
sample_time: 0.01
duration: 0.03
controllers:
  - name: knows
    type: pd
    gravity_compensation: true
  - name: unaware
    type: pd
    gravity_compensation: true
    model:
      type: planar_arm
      lengths: [1.0, 0.8]
      masses: [2.0, 1.5]
  - name: imagines
    type: pd
    gravity_compensation: true
    model:
      type: planar_arm
      lengths: [1.0, 0.8]
      masses: [2.0, 1.5]
      payload_mass: 2.0
)";

// a model built from a plant node, as the loader builds a plant's or a controller's model
std::unique_ptr<RobotModel> model_of(const std::string& yaml, const Registry& r = registry()) {
  const YamlNode node(YAML::Load(yaml), "plant", "test.yaml");
  auto model = r.plant_type(node).model(node, ".");
  node.reject_unknown_keys();
  return model;
}

std::string model_error(const std::string& yaml) {
  try {
    (void)model_of(yaml);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "built " << yaml;
  return "";
}

class PayloadKeys : public ::testing::Test {
 protected:
  Scenario load(const std::string& text) {
    const std::string path = (scratch_ / "scenario.yaml").string();
    std::ofstream(path) << text;
    return load_scenario(path, registry());
  }
  std::string error(const std::string& text) {
    try {
      (void)load(text);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    ADD_FAILURE() << "loaded";
    return "";
  }
  static std::string edit(const std::string& from, const std::string& to) {
    std::string s = kScenario;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  }
  test::ScratchDir scratch_{"payload_keys"};
};

TEST_F(PayloadKeys, ThePlantsPayloadIsNotTheControllersUnlessItsModelSaysSo) {
  // PD + g(q) of the nominal model at the horizontal start, e = 0: τ(0) = g_nominal(0), i.e.
  // τ1 = g (m1 l1/2 + m2 (l1 + l2/2) + m (l1 + l2 + x)), τ2 = g (m2 l2/2 + m (l2 + x))
  Scenario sc = load(kScenario);
  ASSERT_EQ(sc.controllers.size(), 3u);
  auto tau0 = [&](std::size_t c) {
    const RunResult r = sc.simulator.run(*sc.controllers[c].controller);
    EXPECT_EQ(r.status, RunStatus::ok);
    return Eigen::Vector2d(r.log.data(0, test::log_column(r.log, "tau_1")),
                           r.log.data(0, test::log_column(r.log, "tau_2")));
  };
  const double g = 9.81;
  auto gravity = [g](double m, double x) {
    return Eigen::Vector2d(g * (2.0 * 0.5 + 1.5 * 1.4 + m * (1.8 + x)),
                           g * (1.5 * 0.4 + m * (0.8 + x)));
  };
  EXPECT_TRUE(near(tau0(0), gravity(0.7, 0.1), {1e-12, 0.0}));  // the plant's model
  EXPECT_TRUE(near(tau0(1), gravity(0.0, 0.0), {1e-12, 0.0}));  // its own, without
  EXPECT_TRUE(near(tau0(2), gravity(2.0, 0.0), {1e-12, 0.0}));  // its own, with another
}

TEST_F(PayloadKeys, MujocoPlantGetsThePayloadAndZeroIsNoKey) {
  const std::string base = "type: mujoco\nfile: " + kPanda + "\n";
  auto bare = model_of(base);
  auto zero = model_of(base + "payload_mass: 0\npayload_offset: [0.1, 0.2, 0.3]\n");
  auto loaded = model_of(base +
                         "payload_mass: 2.5\npayload_offset: [0, 0, 0.05]\n"
                         "payload_inertia: [0.004, 0.005, 0.003, 0.0005, -0.0003, 0.0002]\n");
  auto direct = MujocoModel::load(kPanda);
  Payload p;
  p.mass = 2.5;
  p.offset = Eigen::Vector3d(0.0, 0.0, 0.05);
  p.inertia << 0.004, 0.0005, -0.0003, 0.0005, 0.005, 0.0002, -0.0003, 0.0002, 0.003;
  ASSERT_FALSE(direct->attach_payload(p));
  const Vector q = Vector::LinSpaced(7, 0.3, -0.5), qd = Vector::LinSpaced(7, 1.0, -2.0);
  Matrix M0(7, 7), Mz(7, 7), Ml(7, 7), Md(7, 7);
  Vector h0(7), hz(7), hl(7), hd(7);
  for (auto [m, M, h] : {std::tuple{bare.get(), &M0, &h0}, std::tuple{zero.get(), &Mz, &hz},
                         std::tuple{loaded.get(), &Ml, &hl},
                         std::tuple{static_cast<RobotModel*>(direct.get()), &Md, &hd}}) {
    m->mass_matrix(q, *M);
    m->bias(q, qd, *h);
  }
  EXPECT_EQ(M0, Mz);
  EXPECT_EQ(h0, hz);
  EXPECT_EQ(Ml, Md);
  EXPECT_EQ(hl, hd);
  EXPECT_GT((Ml - M0).cwiseAbs().maxCoeff(), 0.01);
  const mjModel* m = static_cast<MujocoModel&>(*loaded).mj_model();
  const mjModel* m0 = static_cast<MujocoModel&>(*bare).mj_model();
  EXPECT_TRUE(near(m->body_subtreemass[0], m0->body_subtreemass[0] + 2.5, {1e-13, 0.0}));
}

TEST_F(PayloadKeys, PlanarArmAndComauGetThePayload) {
  auto arm = model_of(
      "type: planar_arm\nlengths: [1, 0.8]\nmasses: [2, 1.5]\npayload_mass: 0.5\n"
      "payload_offset: [0.2, 0, 0.1]\npayload_inertia: 0.01\n");
  PlanarArmParams p;
  p.lengths = Vector{{1.0, 0.8}};
  p.masses = Vector{{2.0, 1.5}};
  p.payload.mass = 0.5;
  p.payload.offset = Eigen::Vector3d(0.2, 0.0, 0.1);
  p.payload.inertia = 0.01 * Eigen::Matrix3d::Identity();
  EXPECT_EQ(static_cast<PlanarArm&>(*arm).link_inertia(), PlanarArm(p).link_inertia());
  EXPECT_EQ(static_cast<PlanarArm&>(*arm).link_com(), PlanarArm(p).link_com());

  auto comau = model_of("type: comau_smart3\npayload_mass: 3\n");
  ComauSmart3Params c;
  c.payload.mass = 3.0;
  PlanarArm expected(comau_smart3_params(c));
  Vector g1(3), g2(3), g0(3);
  const Vector q{{0.4, -0.3, 0.9}};
  comau->gravity(q, g1);
  expected.gravity(q, g2);
  model_of("type: comau_smart3\n")->gravity(q, g0);
  EXPECT_EQ(g1, g2);
  // 3 kg at the tip, in the paper's frame (gravity along −y): V grows by m g p_y of the tip, so
  // τ_i = ∂V/∂q_i grows by m g ∂p_y/∂q_i = m g times the x extent of the links from joint i on,
  // −l_i sin(q_1 + … + q_i) − … as in (29)
  const Vector l = c.lengths;
  const double x3 = -l[2] * std::sin(q.sum()), x23 = x3 - l[1] * std::sin(q[0] + q[1]);
  const double x123 = x23 - l[0] * std::sin(q[0]);
  EXPECT_TRUE(near(Vector(g1 - g0), Vector{{3 * 9.81 * x123, 3 * 9.81 * x23, 3 * 9.81 * x3}},
                   {1e-12, 0.0}));
}

TEST_F(PayloadKeys, ListShowsTheKeys) {
  for (const char* type : {"mujoco", "planar_arm", "comau_smart3"}) {
    const auto& plants = registry().plants();
    const auto t = std::find_if(plants.begin(), plants.end(),
                                [&](const PlantType& p) { return p.type == type; });
    ASSERT_NE(t, plants.end()) << type;
    const std::vector<KeyDoc> keys = t->keys();
    auto row = [&](const std::string& name) {
      const auto k =
          std::find_if(keys.begin(), keys.end(), [&](const KeyDoc& d) { return d.name == name; });
      EXPECT_NE(k, keys.end()) << type << " " << name;
      return k == keys.end() ? KeyDoc{} : *k;
    };
    EXPECT_EQ(row("payload_mass").value, "0");
    EXPECT_EQ(row("payload_mass").unit, "kg");
    EXPECT_EQ(row("payload_offset").value, "[0, 0, 0]");
    EXPECT_EQ(row("payload_offset").unit, "m");
    EXPECT_EQ(row("payload_inertia").value, "0");
    EXPECT_EQ(row("payload_inertia").unit, "kg m^2");
  }
}

TEST_F(PayloadKeys, BadValuesNameTheFileTheLineTheKeyAndTheRule) {
  auto expect = [](const std::string& message, const std::string& fragment) {
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
  };
  expect(error(edit("payload_mass: 0.7", "payload_mass: -1")),
         "scenario.yaml: line 6: plant: payload_mass = -1 must be >= 0 and finite");
  expect(error(edit("payload_mass: 0.7", "payload_mass: heavy")),
         "line 6: plant.payload_mass: expected a number");
  expect(error(edit("payload_offset: [0.1, 0, 0]", "payload_offset: [0.1, 0]")),
         "line 7: plant.payload_offset: expected 3 numbers (x, y, z in the end-effector frame), "
         "got 2");
  expect(error(edit("payload_offset: [0.1, 0, 0]", "payload_offset: 0.1")),
         "line 7: plant.payload_offset: expected 3 numbers (x, y, z in the end-effector frame), "
         "got 1");
  expect(error(edit("payload_offset: [0.1, 0, 0]", "payload_offset: [0.1, 0.2, 0]")),
         "line 7: plant: payload_offset[1] = 0.2 must be 0 for a planar arm");
  expect(error(edit("payload_offset: [0.1, 0, 0]", "payload_inertia: [1, 2]")),
         "line 7: plant.payload_inertia: expected 1, 3 (the diagonal) or 6 numbers (ixx iyy izz "
         "ixy ixz iyz), got 2");
  expect(error(edit("payload_offset: [0.1, 0, 0]", "payload_inertia: [1, 1, 3]")),
         "line 7: plant: payload_inertia has principal moments (1, 1, 3): each must be >= 0 and "
         "at most the sum of the other two (a rigid body)");
  // in a controller's model
  expect(error(edit("payload_mass: 2.0", "payload_mass: -2")),
         "line 30: controllers[2].model: payload_mass = -2 must be >= 0 and finite");
  expect(error(edit("payload_mass: 2.0", "payload_mas: 2.0")),
         "line 30: controllers[2].model.payload_mas: unknown key 'payload_mas'");
  // mujoco
  const std::string base = "type: mujoco\nfile: " + kPanda + "\n";
  expect(model_error(base + "payload_mass: -1\n"),
         "test.yaml: line 3: plant: payload_mass = -1 must be >= 0 and finite");
  expect(model_error(base + "payload_offset: [1, 2, 3, 4]\n"),
         "line 3: plant.payload_offset: expected 3 numbers (x, y, z in the end-effector frame), "
         "got 4");
  expect(model_error(base + "ee_site: tcp\npayload_mass: 1\n"),
         "line 4: plant: payload_mass = 1 needs an end effector: the model has no site 'tcp' and "
         "no ee_body is given");
}

}  // namespace
}  // namespace robosmc::app
