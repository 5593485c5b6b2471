#pragma once
// The small campaign the campaign tests share: a two-link arm tracked by PD and computed torque
// on a model with the second mass 1.5 instead of 1.8; each draw scales the plant's masses per
// element by uniform(0.8, 1.2), on a grid of two noise levels (2·draws runs).

#include <cstdint>
#include <string>

namespace robosmc::app::test_campaign {

/// tiny.yaml: `duration` [s] of simulation.
inline std::string scenario(const std::string& duration) {
  return R"(name: tiny
plant:
  type: planar_arm
  lengths: [1.0, 0.8]
  masses: [2.0, 1.8]
  torque_limit: [60.0, 30.0]
trajectory:
  type: quintic
  q1: [0.5, 0.5]
  duration: 0.1
sample_time: 0.001
duration: )" + duration + R"(
sensors:
  position_noise_std: 1.0e-4
controllers:
  - name: pd
    type: pd
    kp: 400.0
    kd: 40.0
    gravity_compensation: true
    model: &nominal
      type: planar_arm
      lengths: [1.0, 0.8]
      masses: [2.0, 1.5]
  - name: ct
    type: computed_torque
    kp: 400.0
    kd: 40.0
    model: *nominal
)";
}

/// The campaign of tiny.yaml.
inline std::string campaign(const std::string& name, std::uint64_t seed, int draws,
                            const std::string& error_bound) {
  return "name: " + name + "\nscenario: tiny.yaml\nseed: " + std::to_string(seed) +
         "\ndraws: " + std::to_string(draws) + "\nerror_bound: " + error_bound + R"(
vary:
  - key: plant.masses
    scale: {uniform: [0.8, 1.2]}
    per_element: true
  - key: sensors.position_noise_std
    set: [1.0e-5, 1.0e-3]
)";
}

}  // namespace robosmc::app::test_campaign
