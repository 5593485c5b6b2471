// The saturation keys of the three papers' laws (app/scenario/anti_windup_keys.hpp): torque_limit
// as numbers or `plant`, anti_windup and anti_windup_gain reach the controller, `robosmc list`
// shows them, and bad values fail naming the key and the rule.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>

#include "app/papers/registry.hpp"
#include "app/scenario/registry.hpp"
#include "robosmc/model/comau_smart3.hpp"
#include "robosmc/model/planar_arm.hpp"

namespace robosmc::app {
namespace {

std::unique_ptr<RobotModel> comau(bool limits) {
  PlanarArmParams p = comau_smart3_params();
  if (limits) p.torque_limit = Vector{{400.0, 250.0, 60.0}};
  return std::make_unique<PlanarArm>(p);
}

std::unique_ptr<Controller> make(const std::string& yaml, bool plant_limits) {
  const ControllerContext ctx{3, 1e-3, [plant_limits] { return comau(plant_limits); }};
  return registry().make_controller(YamlNode(YAML::Load(yaml), "controllers[0]", "test.yaml"), ctx);
}

std::string error_of(const std::string& yaml, bool plant_limits = true) {
  try {
    (void)make(yaml, plant_limits);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// the command after a few samples far from the reference, and the worst status
Status drive(Controller& c, Vector& tau) {
  JointState x(3);
  Reference r(3);
  r.q.setConstant(1.0);
  c.reset(x, 0.0);
  Status st = Status::ok;
  for (int k = 0; k < 300; ++k) st = worst(st, c.update({k * 1e-3, x, r}, tau));
  return st;
}

TEST(AntiWindupKeys, PlantLimitsAndNumbersReachTheController) {
  for (const char* yaml : {"{type: ssosm, torque_limit: plant}",
                           "{type: issosm, torque_limit: [400, 250, 60], anti_windup: none}",
                           "{type: ssosm, torque_limit: plant, anti_windup: back_calculation, "
                           "anti_windup_gain: 50}"}) {
    SCOPED_TRACE(yaml);
    auto c = make(yaml, true);
    Vector tau(3);
    EXPECT_EQ(drive(*c, tau), Status::saturated);
    EXPECT_TRUE((tau.cwiseAbs().array() <= Vector{{400.0, 250.0, 60.0}}.array()).all());
  }
  // without the key: no limit, whatever the plant's
  auto c = make("{type: ssosm}", true);
  Vector tau(3);
  EXPECT_EQ(drive(*c, tau), Status::ok);
  EXPECT_GT(tau.cwiseAbs().maxCoeff(), 400.0);
}

TEST(AntiWindupKeys, BadValuesNameTheKeyAndTheRule) {
  EXPECT_NE(error_of("{type: ssosm, torque_limit: plant}", false).find("no torque limit"),
            std::string::npos);
  const std::string word = error_of("{type: galicki_tsm, anti_windup: hold}");
  EXPECT_NE(word.find("anti_windup"), std::string::npos) << word;
  EXPECT_NE(word.find("back_calculation"), std::string::npos) << word;
  // Wang's law does not offer back_calculation: the word is unknown there
  const std::string wang = error_of("{type: ffotsmc_spo, anti_windup: back_calculation}");
  EXPECT_NE(wang.find("expected none or clamp"), std::string::npos) << wang;
  const std::string gain = error_of(
      "{type: issosm, torque_limit: plant, anti_windup: back_calculation, anti_windup_gain: 2000}");
  EXPECT_NE(gain.find("anti_windup_gain = 2000 must be <= 1/sample_time = 1000"), std::string::npos)
      << gain;
  const std::string sign = error_of("{type: ssosm, torque_limit: [400, -1, 60]}");
  EXPECT_NE(sign.find("torque_limit[1] = -1 must be > 0"), std::string::npos) << sign;
}

TEST(AntiWindupKeys, ListShowsThemWithEachLawsDefault) {
  const std::pair<const char*, const char*> expected[] = {
      {"ffotsmc_spo", "none"}, {"galicki_tsm", "clamp"}, {"ssosm", "clamp"}, {"issosm", "clamp"}};
  for (const auto& [type, mode] : expected) {
    bool limit = false, anti_windup = false;
    for (const auto& t : registry().controllers())
      if (t.type == type)
        for (const KeyDoc& k : t.keys()) {
          limit = limit || (k.name == "torque_limit" && k.value == "none");
          if (k.name == "anti_windup") {
            anti_windup = true;
            EXPECT_EQ(k.value, mode) << type;
          }
        }
    EXPECT_TRUE(limit) << type;
    EXPECT_TRUE(anti_windup) << type;
  }
}

}  // namespace
}  // namespace robosmc::app
