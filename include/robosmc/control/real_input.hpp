#pragma once
/// \file
/// A controller's inputs rounded to Real (core/scalar.hpp) once per sample: q, q̇ and q_d with its
/// three derivatives, the 6·dof conversions at the double boundary of update(). A no-op copy
/// when Real is double.

#include "robosmc/control/controller.hpp"
#include "robosmc/core/scalar.hpp"

namespace robosmc {

/// Scratch sized by resize() in configure(), filled by assign() in compute(). Real-time safe
/// after resize(): the sizes never change, so assign() does not allocate.
struct RealInput {
  RealVector q, qdot;                           ///< measured [rad], [rad/s]
  RealVector q_d, qdot_d, qddot_d, qdddot_d;    ///< reference and its derivatives

  void resize(Eigen::Index n) {
    for (RealVector* v : {&q, &qdot, &q_d, &qdot_d, &qddot_d, &qdddot_d}) *v = RealVector::Zero(n);
  }
  void assign(const ControlInput& in) noexcept {
    q = in.measured.q.cast<Real>();
    qdot = in.measured.qdot.cast<Real>();
    q_d = in.reference.q.cast<Real>();
    qdot_d = in.reference.qdot.cast<Real>();
    qddot_d = in.reference.qddot.cast<Real>();
    qdddot_d = in.reference.qdddot.cast<Real>();
  }
};

}  // namespace robosmc
