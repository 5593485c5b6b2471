#pragma once
/// \file
/// The one-link arm the tuning tests search on: inertia m l²/3 = 1/3 kg·m², no gravity, no
/// friction; a rest-to-rest cubic of 1 rad in `move` s, run to `duration` s; encoder noise, a
/// backward-difference velocity and a 10 ms sample, so that gains past a few hundred meet the
/// sampled loop's stability limit and a high kd pays in chattering: cheap, with optima inside
/// the tuner's ranges.

#include <string>

namespace robosmc::test {

/// A scenario file's text: `controllers` is the YAML of the list's entries, one per line
/// starting with "  - ".
inline std::string one_link_scenario(const std::string& name, const std::string& controllers,
                                     double move = 1.0, double duration = 2.0) {
  return "name: " + name + R"(
plant: {type: planar_arm, lengths: [1.0], masses: [1.0], gravity: 0.0}
initial_state: {q: [0.0]}
trajectory: {type: cubic, q1: [1.0], duration: )" +
         std::to_string(move) + R"(}
sensors: {position_noise_std: 1.0e-4, velocity: backward_difference}
sample_time: 0.01
duration: )" + std::to_string(duration) +
         R"(
seed: 1
controllers:
)" + controllers;
}

}  // namespace robosmc::test
