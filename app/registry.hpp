#pragma once
/// \file
/// What a scenario file can name: plant types, trajectory types and controller types, each built
/// from its YAML node. Adding a controller to robosmc = one entry in controller_types().

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "app/yaml_node.hpp"
#include "robosmc/control/controller.hpp"
#include "robosmc/model/robot_model.hpp"
#include "robosmc/sim/plant.hpp"
#include "robosmc/sim/trajectory.hpp"

namespace robosmc::app {

// ---- plants ------------------------------------------------------------------------------------

struct PlantType {
  std::string type;
  std::string description;
  /// Builds the model from the plant node (files resolved against `base_dir`).
  std::function<std::unique_ptr<RobotModel>(const YamlNode&, const std::string& base_dir)> model;
  bool mujoco = false;  ///< simulated with MuJoCo's integrator (else RK4)
};
const std::vector<PlantType>& plant_types();
const PlantType& plant_type(const YamlNode& plant_node);
/// The plant for simulation: AnalyticPlant or MujocoPlant around a fresh model.
std::unique_ptr<Plant> make_plant(const YamlNode& plant_node, const std::string& base_dir);

// ---- trajectories ------------------------------------------------------------------------------

struct TrajectoryType {
  std::string type;
  std::string description;
};
const std::vector<TrajectoryType>& trajectory_types();
/// `q0` is the plant's initial position, the default start of point-to-point motions.
std::unique_ptr<Trajectory> make_trajectory(const YamlNode& node, const Vector& q0);

// ---- controllers -------------------------------------------------------------------------------

/// What a controller factory may use besides its own parameters.
struct ControllerContext {
  Eigen::Index dof = 0;
  double sample_time = 0.0;  ///< [s]
  /// The controller's nominal model: the plant's model unless the controller's `model:` key
  /// names another one. Each call gives a fresh copy.
  std::function<std::unique_ptr<RobotModel>()> nominal_model;
};

struct ControllerType {
  std::string type;
  std::string description;
  /// Reads the parameters from `node` (defaults for what is absent) and configures.
  std::function<std::unique_ptr<Controller>(const YamlNode& node, const ControllerContext&)> make;
};
const std::vector<ControllerType>& controller_types();
/// Builds one controller from its node (`type:` selects the entry). Throws ScenarioError.
std::unique_ptr<Controller> make_controller(const YamlNode& node, const ControllerContext& context);

// ---- paper reproductions -----------------------------------------------------------------------

/// `robosmc reproduce PAPER`: runs the paper's bundled scenarios, prints its table with our numbers
/// beside the published ones and a verdict per claim. Returns an exit status.
struct Reproduction {
  std::string paper;  ///< e.g. "wang2020"
  std::string description;
  std::function<int(const std::string& out_dir, std::ostream& out, std::ostream& err)> run;
};
const std::vector<Reproduction>& reproductions();

// ---- what each paper adds ----------------------------------------------------------------------

/// The plants, controllers and reproduction one paper brings; each paper's app/<paper>.cpp defines
/// its function, so adding a paper's pieces never edits another paper's file.
struct RegistryPart {
  std::vector<PlantType> plants;
  std::vector<ControllerType> controllers;
  std::vector<Reproduction> reproductions;
};
RegistryPart wang2020_registry();     ///< app/wang2020.cpp
RegistryPart galicki2015_registry();  ///< app/galicki2015.cpp
RegistryPart ferrara2015_registry();  ///< app/ferrara2015.cpp

}  // namespace robosmc::app
