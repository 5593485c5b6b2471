#pragma once
/// \file
/// What a scenario file can name: plant types, trajectory types and controller types, each built
/// from its YAML node. Adding a controller to robosmc = one entry in a Registry (a paper's
/// registration file, app/papers/<paper>/registration.cpp, or Registry::builtin()).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/scenario/keys.hpp"
#include "app/scenario/yaml_node.hpp"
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
  /// Its keys with their defaults, units and rules (`robosmc list TYPE`): the table the model
  /// builder reads with (app/scenario/keys.hpp).
  std::function<std::vector<KeyDoc>()> keys;
};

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
  /// Builds a controller nested in this one's node (`type: switch`'s first and then) with the
  /// same context; set by Registry::make_controller.
  std::function<std::unique_ptr<Controller>(const YamlNode& node)> make_nested = {};
};

/// A gain `robosmc tune` may change (app/tune/tuner.hpp), and its search range: `low`..`high`
/// times the scenario's value of the key (relative), or absolute.
struct TunableGain {
  std::string key;
  double low = 0.1, high = 10.0;
  bool relative = true;
  bool log = true;  ///< searched in log(x); needs low > 0
};

struct ControllerType {
  std::string type;
  std::string description;
  /// Reads the parameters from `node` (defaults for what is absent) and configures.
  std::function<std::unique_ptr<Controller>(const YamlNode& node, const ControllerContext&)> make;
  /// Its keys (besides name, type and model) with defaults, units and rules, as for PlantType.
  std::function<std::vector<KeyDoc>()> keys;
  /// The gains `robosmc tune` searches over (none: the type cannot be tuned).
  std::vector<TunableGain> tunable = {};
};

// ---- the registry ------------------------------------------------------------------------------

/// The plant and controller types a scenario file may name. `builtin()` holds the types every
/// robosmc has (planar_arm, mujoco; zero_torque, pd, computed_torque and the sliding-mode
/// baselines of smc_baselines.hpp); each paper adds its own
/// (app/papers/registry.hpp holds the full set), so the loader never names a paper.
class Registry {
 public:
  static Registry builtin();

  void add(PlantType plant) { plants_.push_back(std::move(plant)); }
  void add(ControllerType controller) { controllers_.push_back(std::move(controller)); }

  const std::vector<PlantType>& plants() const noexcept { return plants_; }
  const std::vector<ControllerType>& controllers() const noexcept { return controllers_; }

  /// The entry named by the node's `type:`; throws ScenarioError naming the known ones.
  const PlantType& plant_type(const YamlNode& plant_node) const;
  /// The plant for simulation: AnalyticPlant or MujocoPlant around a fresh model.
  std::unique_ptr<Plant> make_plant(const YamlNode& plant_node, const std::string& base_dir) const;
  /// Builds one controller from its node (`type:` selects the entry). Throws ScenarioError.
  std::unique_ptr<Controller> make_controller(const YamlNode& node,
                                              const ControllerContext& context) const;

 private:
  std::vector<PlantType> plants_;
  std::vector<ControllerType> controllers_;
};

}  // namespace robosmc::app
