#pragma once
/// \file
/// Core value types shared by every layer: joint state, reference motion (statuses:
/// core/status.hpp).

#include <Eigen/Core>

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

}  // namespace robosmc
