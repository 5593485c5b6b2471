#pragma once
/// \file
/// Core value types shared by every layer: joint state, reference motion, controller status.

#include <Eigen/Core>
#include <cstdint>
#include <string_view>

namespace robosmc {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

/// Joint positions and velocities at one instant (measured or true).
struct JointState {
  Vector q;     ///< joint positions [rad]
  Vector qdot;  ///< joint velocities [rad/s]

  JointState() = default;
  explicit JointState(Eigen::Index n) : q(Vector::Zero(n)), qdot(Vector::Zero(n)) {}
  Eigen::Index dof() const noexcept { return q.size(); }
};

/// Desired motion q_d and its time derivatives up to the third.
/// (Galicki 2015's law needs d³q_d/dt³; Wang 2020's needs q̈_d.)
struct Reference {
  Vector q;       ///< q_d [rad]
  Vector qdot;    ///< dq_d/dt [rad/s]
  Vector qddot;   ///< d²q_d/dt² [rad/s²]
  Vector qdddot;  ///< d³q_d/dt³ [rad/s³]

  Reference() = default;
  explicit Reference(Eigen::Index n)
      : q(Vector::Zero(n)), qdot(Vector::Zero(n)), qddot(Vector::Zero(n)),
        qdddot(Vector::Zero(n)) {}
  Eigen::Index dof() const noexcept { return q.size(); }
};

/// What a controller's update() reports. Ordered by severity.
enum class ControlStatus : std::uint8_t {
  ok = 0,
  saturated,          ///< the controller clipped its own command to a limit it knows
  input_not_finite,   ///< a measurement or reference was NaN/inf: the last finite command is held
  output_not_finite,  ///< the law produced NaN/inf: the last finite command is held
  not_configured,     ///< update() before a successful configure(): command is zero
};

constexpr std::string_view to_string(ControlStatus s) noexcept {
  switch (s) {
    case ControlStatus::ok: return "ok";
    case ControlStatus::saturated: return "saturated";
    case ControlStatus::input_not_finite: return "input_not_finite";
    case ControlStatus::output_not_finite: return "output_not_finite";
    case ControlStatus::not_configured: return "not_configured";
  }
  return "unknown";
}

}  // namespace robosmc
