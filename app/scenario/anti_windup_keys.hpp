#pragma once
/// \file
/// The saturation keys of the laws with integrators inside (control/anti_windup.hpp), for any
/// parameter struct P with members `Vector torque_limit`, `AntiWindup anti_windup` and
/// `double anti_windup_gain`: Wang 2020's ffotsmc_spo, Galicki 2015's galicki_tsm, Ferrara 2015's
/// ssosm and issosm.
///
///   torque_limit: [80, 40]      # N m per joint (or one number for all; .inf: none on a joint)
///   torque_limit: plant         # the controller's model's limits (the plant's unless `model:`)
///   anti_windup: clamp          # none | clamp | back_calculation
///   anti_windup_gain: 50        # 1/s, back_calculation's k_aw

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "app/scenario/keys.hpp"
#include "robosmc/control/anti_windup.hpp"
#include "robosmc/model/robot_model.hpp"

namespace robosmc::app {

/// `torque_limit: plant` in `node`.
inline bool wants_plant_torque_limit(const YamlNode& node) {
  if (!node.has("torque_limit")) return false;
  const YAML::Node v = node.raw()["torque_limit"];
  return v.IsScalar() && v.Scalar() == "plant";
}

/// The limits `torque_limit: plant` means: the model's; fails (naming the key) when it has none.
inline Vector plant_torque_limit(const YamlNode& node, const RobotModel& model) {
  const Vector& limit = model.torque_limit();
  if (!(limit.array() < std::numeric_limits<double>::infinity()).any())
    node.fail("torque_limit", "'plant', but the plant model has no torque limit on any joint");
  return limit;
}

/// torque_limit (numbers or `plant`), anti_windup and anti_windup_gain; `why` says the law's
/// default mode and what it protects; `back_calculation`: whether the law offers it.
template <typename P>
std::vector<Key<P>> anti_windup_keys(std::string why, bool back_calculation = true) {
  std::vector<std::pair<std::string_view, AntiWindup>> words = {{"none", AntiWindup::none},
                                                                {"clamp", AntiWindup::clamp}};
  if (back_calculation) words.push_back({"back_calculation", AntiWindup::back_calculation});
  std::vector<Key<P>> keys = {
      Key<P>{"torque_limit", "N m",
             "> 0 per joint (.inf: none), or 'plant': the command is clipped to it",
             [](const YamlNode& node, P& p, Eigen::Index n) {
               if (wants_plant_torque_limit(node)) {
                 node.accept("torque_limit");  // read by the factory from the model
                 return;
               }
               p.torque_limit = node.vector("torque_limit", n, p.torque_limit);
             },
             [](const P& p) { return key_text(p.torque_limit, "none"); }, true},
      enum_key("anti_windup", &P::anti_windup, std::move(words),
               "the integrators while the command is at torque_limit: " + std::move(why)),
  };
  if (back_calculation)
    keys.push_back(number_key("anti_windup_gain", &P::anti_windup_gain, "1/s",
                              "k_aw of back_calculation, > 0 and <= 1/sample_time"));
  return keys;
}

}  // namespace robosmc::app
