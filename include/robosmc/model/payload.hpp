#pragma once
/// \file
/// A rigid payload fixed to a robot's end effector, and the one place where two bodies' mass
/// properties are added (every model that takes a payload uses combine()).
///
/// The payload has mass \f$m\f$, its centre of mass at `offset` in the end-effector frame and the
/// inertia \f$I_p\f$ about that centre, in the end-effector frame (zero: a point mass). Attaching
/// it to a body b of mass \f$m_b\f$, centre \f$c_b\f$ and inertia \f$I_b\f$ about \f$c_b\f$ (all in
/// one frame) gives one rigid body with (Huygens–Steiner, the parallel-axis theorem) \f[ m' = m_b +
/// m,\qquad c' = \frac{m_b c_b + m\,p}{m'},\qquad
///     I' = I_b + m_b S(c_b - c') + I_p + m\,S(p - c'),\qquad S(d) = \lVert d\rVert^2 1 - d d^\top.
/// \f]
/// Which frame is the end-effector frame is the model's: MujocoModel::attach_payload (the frame of
/// the `ee_site`, else of the `ee_body`), PlanarArmParams::payload (the tip of the last link).
///
/// \code
///   robosmc::Payload p;
///   p.mass = 2.0;                                  // kg
///   p.offset = Eigen::Vector3d(0.0, 0.0, 0.05);    // m, in the end-effector frame
///   p.inertia = Eigen::Vector3d(1e-3, 1e-3, 2e-3).asDiagonal();  // kg·m² about its centre
///   if (auto err = p.validate()) { ... }            // "payload_mass = -1 must be >= 0 ..."
/// \endcode

#include <Eigen/Core>

#include "robosmc/core/error.hpp"

namespace robosmc {

/// A rigid body fixed to the end effector. The default (mass 0) is no payload: a model given it is
/// bit for bit the model without one.
struct Payload {
  double mass = 0.0;                                  ///< m [kg], >= 0; 0 = no payload
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();   ///< centre of mass, end-effector frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the centre, same frame [kg·m²]

  /// True when there is nothing to attach (mass 0).
  bool empty() const noexcept { return mass == 0.0; }

  /// mass finite and >= 0; offset finite; inertia finite, symmetric, and that of a rigid body
  /// (principal moments >= 0, each at most the sum of the other two); inertia 0 when the mass is
  /// 0. Messages name the values as the scenario keys spell them (`payload_mass`,
  /// `payload_offset`, `payload_inertia`). Not real-time safe.
  MaybeError validate() const;
};

/// Mass, centre of mass and inertia about that centre, all in one frame.
struct MassProperties {
  double mass = 0.0;                                  ///< [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about `com` [kg·m²]
};

/// The rigid union of two bodies (the formulas of the file comment). `a.mass + b.mass` must be
/// > 0. Real-time safe.
MassProperties combine(const MassProperties& a, const MassProperties& b) noexcept;

}  // namespace robosmc
