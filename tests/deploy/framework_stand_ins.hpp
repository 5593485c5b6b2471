#pragma once
/// \file
/// STAND-INS, NOT THE FRAMEWORKS: tiny declarations of the few ros2_control, rclcpp and libfranka
/// names the wrappers of docs/deployment/ use, with the same names, members and call shapes
/// (ros2_control's Humble-era ChainableControllerInterface, libfranka's torque callback), so
/// deployment_snippets_test compiles and runs the documentation's code on a machine without
/// ROS 2 or libfranka. Written for this test from the frameworks' documented interfaces; nothing
/// here is copied from them, and nothing outside tests/ may include it.

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

// ---- rclcpp / rclcpp_lifecycle (stand-in)
// --------------------------------------------------------
namespace rclcpp {
class Time {
 public:
  explicit Time(double seconds = 0.0) : seconds_(seconds) {}
  double seconds() const { return seconds_; }

 private:
  double seconds_;
};
class Duration {
 public:
  explicit Duration(double seconds = 0.0) : seconds_(seconds) {}
  double seconds() const { return seconds_; }

 private:
  double seconds_;
};
class Parameter {
 public:
  explicit Parameter(std::vector<std::string> value = {}) : value_(std::move(value)) {}
  std::vector<std::string> as_string_array() const { return value_; }

 private:
  std::vector<std::string> value_;
};
}  // namespace rclcpp

namespace rclcpp_lifecycle {
class State {};
class LifecycleNode {
 public:
  explicit LifecycleNode(std::string name) : name_(std::move(name)) {}
  const char* get_name() const { return name_.c_str(); }
  rclcpp::Parameter get_parameter(const std::string& name) const { return parameters_.at(name); }
  void set_parameter(const std::string& name, rclcpp::Parameter value) {  // the stand-in's own
    parameters_[name] = std::move(value);
  }

 private:
  std::string name_;
  std::map<std::string, rclcpp::Parameter> parameters_;
};
}  // namespace rclcpp_lifecycle

// ---- hardware_interface (stand-in)
// ---------------------------------------------------------------
namespace hardware_interface {
constexpr char HW_IF_POSITION[] = "position";
constexpr char HW_IF_VELOCITY[] = "velocity";
constexpr char HW_IF_EFFORT[] = "effort";

class CommandInterface {
 public:
  CommandInterface(std::string prefix_name, std::string interface_name, double* value)
      : prefix_(std::move(prefix_name)), name_(std::move(interface_name)), value_(value) {}
  std::string get_name() const { return prefix_ + "/" + name_; }
  double* value_pointer() const { return value_; }  // the stand-in's own, for the test

 private:
  std::string prefix_, name_;
  double* value_;
};
class LoanedStateInterface {
 public:
  explicit LoanedStateInterface(const double* value) : value_(value) {}
  double get_value() const { return *value_; }

 private:
  const double* value_;
};
class LoanedCommandInterface {
 public:
  explicit LoanedCommandInterface(double* value) : value_(value) {}
  bool set_value(double value) {
    *value_ = value;
    return true;
  }
  double get_value() const { return *value_; }

 private:
  double* value_;
};
}  // namespace hardware_interface

// ---- controller_interface (stand-in)
// -------------------------------------------------------------
namespace controller_interface {
enum class return_type { OK, ERROR };
enum class CallbackReturn { SUCCESS, FAILURE, ERROR };
enum class interface_configuration_type { ALL, INDIVIDUAL, NONE };
struct InterfaceConfiguration {
  interface_configuration_type type;
  std::vector<std::string> names = {};
};

class ChainableControllerInterface {
 public:
  virtual ~ChainableControllerInterface() = default;
  virtual CallbackReturn on_init() = 0;
  virtual InterfaceConfiguration command_interface_configuration() const = 0;
  virtual InterfaceConfiguration state_interface_configuration() const = 0;
  virtual CallbackReturn on_configure(const rclcpp_lifecycle::State& previous_state) = 0;
  virtual return_type update_reference_from_subscribers() = 0;
  virtual return_type update_and_write_commands(const rclcpp::Time& time,
                                                const rclcpp::Duration& period) = 0;

  // the stand-in's own: what the controller manager would do
  std::shared_ptr<rclcpp_lifecycle::LifecycleNode> node_ =
      std::make_shared<rclcpp_lifecycle::LifecycleNode>("robosmc_controller");
  std::vector<hardware_interface::CommandInterface> export_reference_interfaces() {
    return on_export_reference_interfaces();
  }

 protected:
  std::shared_ptr<rclcpp_lifecycle::LifecycleNode> get_node() const { return node_; }
  virtual std::vector<hardware_interface::CommandInterface> on_export_reference_interfaces() = 0;

 public:  // filled by the (stand-in) controller manager, as in ros2_control
  std::vector<hardware_interface::LoanedStateInterface> state_interfaces_;
  std::vector<hardware_interface::LoanedCommandInterface> command_interfaces_;

 protected:
  std::vector<double> reference_interfaces_;
};
}  // namespace controller_interface

// ---- libfranka (stand-in)
// ------------------------------------------------------------------------
namespace franka {
struct RobotState {
  std::array<double, 7> q{};   ///< measured joint positions [rad]
  std::array<double, 7> dq{};  ///< measured joint velocities [rad/s]
  std::array<double, 7> q_d{}, dq_d{}, ddq_d{};
  std::array<double, 7> tau_J{};
};
class Duration {
 public:
  explicit Duration(std::uint64_t milliseconds = 0) : ms_(milliseconds) {}
  double toSec() const { return static_cast<double>(ms_) / 1000.0; }
  std::uint64_t toMSec() const { return ms_; }

 private:
  std::uint64_t ms_;
};
struct Torques {
  Torques(const std::array<double, 7>& torques)
      : tau_J(torques) {}  // NOLINT: implicit as in libfranka
  std::array<double, 7> tau_J{};
  bool motion_finished = false;
};
template <typename T>
T MotionFinished(T command) {
  command.motion_finished = true;
  return command;
}
}  // namespace franka
