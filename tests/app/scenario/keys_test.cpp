// The key tables: one table reads a type's YAML keys and documents them (`robosmc list TYPE`), so
// what the documentation says must be what the reader does.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "app/papers/registry.hpp"
#include "app/scenario/keys.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "support/controller_nodes.hpp"

namespace robosmc::app {
namespace {

TEST(KeyText, SpellsNumbersAsYamlReadsThemBack) {
  EXPECT_EQ(key_text(100.0), "100");
  EXPECT_EQ(key_text(0.35), "0.35");
  EXPECT_EQ(key_text(1e-6), "1e-06");
  EXPECT_EQ(key_text(5.0 / 7.0), "0.7142857142857143");
  EXPECT_EQ(key_text(INFINITY), ".inf");
  EXPECT_EQ(key_text(-INFINITY), "-.inf");
  EXPECT_EQ(key_text(Vector::Constant(3, 20.0), "none"), "20");
  EXPECT_EQ(key_text(Vector{{0.59, 0.66, 0.095}}, "none"), "[0.59, 0.66, 0.095]");
  EXPECT_EQ(key_text(Vector(), "none"), "none");
  for (double v : {0.1, 1.0 / 3.0, 6.02e23, -2.5e-300})
    EXPECT_EQ(YAML::Load(key_text(v)).as<double>(), v) << key_text(v);
}

struct Params {
  double gain = 2.0;
  Vector per_joint;
  bool flag = false;
  enum class Mode { a, b } mode = Mode::a;
  long count = 3;
  int terms = 50;
};

const std::vector<Key<Params>> kKeys = {
    number_key("gain", &Params::gain, "N m", "> 0"),
    joint_key("per_joint", &Params::per_joint, "rad", ">= 0", "empty"),
    bool_key("flag", &Params::flag, ""),
    enum_key("mode", &Params::mode, {{"a", Params::Mode::a}, {"b", Params::Mode::b}}),
    integer_key("count", &Params::count, "", ">= 1", 1L),
    integer_key("terms", &Params::terms, "", ">= 1", 1L),
};

TEST(Keys, AbsentKeysKeepTheStructsDefaultsAndPresentOnesAreRead) {
  Params p;
  read_keys(YamlNode(YAML::Load("{}"), "c", "f.yaml"), kKeys, p, 2);
  EXPECT_EQ(p.gain, 2.0);
  EXPECT_EQ(p.per_joint.size(), 0);
  const YamlNode node(YAML::Load("{gain: 5, per_joint: 0.5, flag: true, mode: b, count: 7}"), "c",
                      "f.yaml");
  read_keys(node, kKeys, p, 2);
  EXPECT_EQ(p.gain, 5.0);
  EXPECT_EQ(p.per_joint, Vector::Constant(2, 0.5));
  EXPECT_TRUE(p.flag);
  EXPECT_EQ(p.mode, Params::Mode::b);
  EXPECT_EQ(p.count, 7);
  EXPECT_NO_THROW(node.reject_unknown_keys());
}

TEST(Keys, DescribeShowsTheDefaultsUnitsAndRules) {
  const auto docs = describe_keys(kKeys, Params{});
  ASSERT_EQ(docs.size(), 6u);
  EXPECT_EQ(docs[0].name, "gain");
  EXPECT_EQ(docs[0].value, "2");
  EXPECT_EQ(docs[0].unit, "N m");
  EXPECT_EQ(docs[1].value, "empty");
  EXPECT_EQ(docs[2].value, "false");
  EXPECT_EQ(docs[3].value, "a");
  EXPECT_EQ(docs[3].rule, "one of a, b");
  EXPECT_EQ(docs[4].value, "3");
}

TEST(Keys, BadValuesFailNamingFileLineKeyAndRule) {
  Params p;
  auto message = [&p](const char* yaml) {
    try {
      read_keys(YamlNode(YAML::Load(yaml), "controllers[0]", "f.yaml"), kKeys, p, 2);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("{mode: c}"), "f.yaml: line 1: controllers[0].mode: expected a or b, got 'c'");
  EXPECT_EQ(message("{count: 0}"), "f.yaml: line 1: controllers[0].count: must be >= 1");
  // an int key reads within an int's range (2^32 + 1 used to wrap to 1)
  EXPECT_EQ(message("{terms: 4294967297}"),
            "f.yaml: line 1: controllers[0].terms: expected a whole number from -2147483648 to "
            "2147483647, got 4294967297");
  EXPECT_NE(message("{per_joint: [1, 2, 3]}").find("expected 2 values"), std::string::npos);
  const auto required_key = required(number_key("gain", &Params::gain, "", ""));
  EXPECT_EQ(required_key.show(Params{}), "required");
}

// A node of `type` with `key` set to its documented default, where that default is a value
// (not "required", "none" or a phrase): the reader must accept the key and the value.
bool is_value(const std::string& text) {
  try {
    const YAML::Node n = YAML::Load(text);
    if (n.IsSequence()) return true;
    if (!n.IsScalar()) return false;
    const std::string s = n.Scalar();
    return s.find(' ') == std::string::npos && s != "required" && s != "none";
  } catch (const YAML::Exception&) {
    return false;
  }
}

// The torques of 200 samples of a controller on a fixed, smooth input sequence (2 joints).
std::vector<Vector> torques(const YAML::Node& node) {
  auto model = [] { return std::make_unique<PlanarArm>(PlanarArmParams::uniform(2, 0.5, 2.0)); };
  const ControllerContext ctx{2, 1e-3, model};
  auto c = registry().make_controller(YamlNode(node, "c", "test"), ctx);
  JointState x(2);
  Reference r(2);
  c->reset(x, 0.0);
  std::vector<Vector> out;
  Vector tau(2);
  for (int k = 0; k < 200; ++k) {
    const double t = 1e-3 * k;
    x.q << 0.1 * std::sin(3.0 * t), -0.05 * std::cos(2.0 * t);
    x.qdot << 0.3 * std::cos(3.0 * t), 0.1 * std::sin(2.0 * t);
    r.q << 0.2 * std::sin(t), 0.1;
    r.qdot << 0.2 * std::cos(t), 0.0;
    r.qddot << -0.2 * std::sin(t), 0.0;
    r.qdddot << -0.2 * std::cos(t), 0.0;
    (void)c->update({t, x, r}, tau);  // the status is compared through the torques
    out.push_back(tau);
  }
  return out;
}

using test::controller_node;

// Writing a key with the default `robosmc list TYPE` prints must change nothing: the same
// torques, bit for bit, as leaving the key out.
TEST(Keys, EveryDocumentedControllerDefaultIsTheDefault) {
  int compared = 0;
  for (const auto& type : registry().controllers()) {
    ASSERT_TRUE(type.keys) << type.type << " has no key table";
    const std::vector<Vector> defaults = torques(controller_node(type.type));
    for (const KeyDoc& k : type.keys()) {
      if (!is_value(k.value)) continue;
      SCOPED_TRACE(type.type + "." + k.name + " = " + k.value);
      YAML::Node node = controller_node(type.type);
      node[k.name] = YAML::Load(k.value);
      std::vector<Vector> written;
      ASSERT_NO_THROW(written = torques(node));
      EXPECT_EQ(written, defaults);
      ++compared;
    }
  }
  EXPECT_GT(compared, 60);  // most keys have a value as their default
}

// The comparison above can fail: a value other than the default changes the torques.
TEST(Keys, AnotherValueThanTheDefaultChangesTheTorques) {
  for (const auto& [type, key, value] : std::vector<std::tuple<std::string, std::string, double>>{
           {"pd", "kp", 150.0}, {"ffotsmc_spo", "k3", 0.02}, {"galicki_tsm", "Lambda", 12.0},
           {"super_twisting", "L", 150.0}, {"boundary_layer_smc", "phi", 1.0}}) {
    SCOPED_TRACE(type + "." + key);
    YAML::Node node = controller_node(type);
    node[key] = value;
    EXPECT_NE(torques(node), torques(controller_node(type)));
  }
}

// The forward dynamics of a plant's model at a few states (n joints).
std::vector<Vector> dynamics(const YAML::Node& node) {
  const YamlNode plant(node, "plant", "test");
  auto model = registry().plant_type(plant).model(plant, "");
  plant.reject_unknown_keys();  // as the loader does: every documented key is a known one
  const Eigen::Index n = model->dof();
  std::vector<Vector> out;
  Vector qddot(n);
  for (int k = 0; k < 5; ++k) {
    const Vector q = Vector::LinSpaced(n, -0.3, 0.4) * (k + 1);
    const Vector qdot = Vector::Constant(n, 0.2 * (k - 2));
    const Vector tau = Vector::Constant(n, 1.0 + k);
    model->forward_dynamics(q, qdot, tau, qddot);
    out.push_back(qddot);
  }
  out.push_back(model->torque_limit());
  return out;
}

TEST(Keys, EveryDocumentedPlantDefaultIsTheDefault) {
  const std::map<std::string, std::string> base = {
      {"planar_arm", "{type: planar_arm, lengths: [1, 1], masses: [1, 1]}"},
      {"mujoco",
       "{type: mujoco, file: " + std::string(ROBOSMC_SOURCE_DIR) + "/robots/planar2.xml}"},
      {"mujoco_rigid_body",
       "{type: mujoco_rigid_body, file: " + std::string(ROBOSMC_SOURCE_DIR) +
           "/robots/planar2.xml}"}};
  auto base_node = [&base](const std::string& type) {
    return YAML::Load(base.count(type) ? base.at(type) : "{type: " + type + "}");
  };
  int compared = 0;
  for (const auto& type : registry().plants()) {
    ASSERT_TRUE(type.keys) << type.type << " has no key table";
    const std::vector<Vector> defaults = dynamics(base_node(type.type));
    for (const KeyDoc& k : type.keys()) {
      if (!is_value(k.value)) continue;
      SCOPED_TRACE(type.type + "." + k.name + " = " + k.value);
      YAML::Node node = base_node(type.type);
      node[k.name] = YAML::Load(k.value);
      std::vector<Vector> written;
      ASSERT_NO_THROW(written = dynamics(node));
      EXPECT_EQ(written, defaults);
      ++compared;
    }
  }
  EXPECT_GE(compared, 20);  // of the 39 plant keys, those whose default is a value
}

}  // namespace
}  // namespace robosmc::app
