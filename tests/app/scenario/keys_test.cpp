// The key tables: one table reads a type's YAML keys and documents them (`robosmc list TYPE`), so
// what the documentation says must be what the reader does.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "app/papers/catalog.hpp"
#include "app/scenario/keys.hpp"
#include "robosmc/model/planar_arm.hpp"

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
};

const std::vector<Key<Params>> kKeys = {
    number_key("gain", &Params::gain, "N m", "> 0"),
    joint_key("per_joint", &Params::per_joint, "rad", ">= 0", "empty"),
    bool_key("flag", &Params::flag, ""),
    enum_key("mode", &Params::mode, {{"a", Params::Mode::a}, {"b", Params::Mode::b}}),
    integer_key("count", &Params::count, "", ">= 1", 1L),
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
  ASSERT_EQ(docs.size(), 5u);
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

TEST(Keys, EveryDocumentedControllerKeyIsReadWithItsDocumentedDefault) {
  auto model = [] { return std::make_unique<PlanarArm>(PlanarArmParams::uniform(2, 0.5, 2.0)); };
  for (const auto& type : registry().controllers()) {
    ASSERT_TRUE(type.keys) << type.type << " has no key table";
    for (const KeyDoc& k : type.keys()) {
      if (!is_value(k.value)) continue;
      SCOPED_TRACE(type.type + "." + k.name + " = " + k.value);
      YAML::Node node;
      node["type"] = type.type;
      node[k.name] = YAML::Load(k.value);
      ControllerContext ctx{2, 1e-3, model};
      EXPECT_NO_THROW((void)registry().make_controller(YamlNode(node, "c", "test"), ctx));
    }
  }
}

TEST(Keys, EveryDocumentedPlantKeyIsReadWithItsDocumentedDefault) {
  const std::map<std::string, std::string> base = {
      {"planar_arm", "{type: planar_arm, lengths: [1, 1], masses: [1, 1]}"},
      {"mujoco",
       "{type: mujoco, file: " + std::string(ROBOSMC_SOURCE_DIR) + "/robots/planar2.xml}"}};
  for (const auto& type : registry().plants()) {
    ASSERT_TRUE(type.keys) << type.type << " has no key table";
    for (const KeyDoc& k : type.keys()) {
      if (!is_value(k.value)) continue;
      SCOPED_TRACE(type.type + "." + k.name + " = " + k.value);
      YAML::Node node =
          YAML::Load(base.count(type.type) ? base.at(type.type) : "{type: " + type.type + "}");
      node[k.name] = YAML::Load(k.value);
      const YamlNode plant(node, "plant", "test");
      EXPECT_NO_THROW((void)registry().make_plant(plant, ""));
      EXPECT_NO_THROW(plant.reject_unknown_keys());
    }
  }
}

}  // namespace
}  // namespace robosmc::app
