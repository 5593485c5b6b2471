#pragma once
/// \file
/// The controllers `robosmc bench` measures update() on (each registered type on its paper's
/// plant, FFOTSMCSPO on the Panda with each memory, the baselines on the Panda) and the inputs it
/// feeds them, shared by the timed section (bench.cpp) and the instruction counts
/// (instruction_bench.cpp) so both measure the same calls.

#include <memory>
#include <string>
#include <vector>

#include "robosmc/control/controller.hpp"

namespace robosmc::app::bench_cases {

/// One controller on one plant: the registry's defaults plus `keys`.
struct UpdateCase {
  std::string type;
  std::string variant;  ///< what `keys` change, for the table
  std::string plant;    ///< a label
  std::string plant_yaml;
  double sample_time;  ///< [s], the paper's
  std::string keys;    ///< extra YAML keys of the controller node, "" = none
};

/// The cases of the timed section.
std::vector<UpdateCase> update_cases();

/// The Panda's MJCF file (bundled).
std::string panda_file();

/// The case's controller, built through the registry as a scenario would build it.
std::unique_ptr<Controller> make_controller(const UpdateCase& c);

/// Where the inputs start: the Panda's home pose on 7 DOF, zero otherwise.
Vector start_position(Eigen::Index dof);

/// The input of sample k (t = h (k + 1)): a sinusoidal reference about q0 per joint and a
/// measured state `error` rad off it (plus a small oscillation), so every branch of a law is
/// exercised.
struct UpdateInput {
  double t = 0.0;
  JointState x;
  Reference r;
  explicit UpdateInput(Eigen::Index n) : x(n), r(n) {}
  void set(const Vector& q0, double h, int k, double error);
};

}  // namespace robosmc::app::bench_cases
