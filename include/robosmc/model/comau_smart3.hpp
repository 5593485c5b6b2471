#pragma once
/// \file
/// The three vertical-plane joints of the COMAU SMART3-S2 used by Ferrara & Incremona 2015
/// (Sec. IV-A), as a PlanarArm with a **stand-in** parameter set.
///
/// The identified model of the paper (its ref. [35]) is not available. The stand-in (NOTES.md §3):
/// uniform links (l_c = l/2, I = m l²/12) with the successor Comau Smart SiX lengths
/// l = (0.59, 0.66, 0.095) m, masses (20, 12, 3) kg, reflected rotor inertia 1 kg·m² per joint,
/// viscous friction F_v = diag(10, 10, 3) N·m·s/rad and static (Coulomb) friction
/// F_s = diag(10, 10, 3) N·m, both in the plant:
/// \f[ B(q)\ddot q + C(q,\dot q)\dot q + F_v\dot q + F_s\,\mathrm{sgn}(\dot q) + g(q) = \tau
///     \quad\text{(Ferrara 2015, eqs. (30)–(31))}. \f]
///
/// Angle convention. The paper measures q1 from the y axis and q2, q3 relative to the previous
/// link, and writes the direct kinematics (29)
/// \f[ p_x = -l_1 s_1 - l_2 s_{12} - l_3 s_\phi,\quad p_y = l_1 c_1 + l_2 c_{12} + l_3 c_\phi,
///     \quad \phi = q_1 + q_2 + q_3. \f]
/// (The text calls the positive sense "clockwise"; the formulas (29), which are what we
/// implement, turn a positive q1 towards −x.) PlanarArm measures link angles from its own +x' axis.
/// Choosing the arm's frame as the paper's frame rotated by −90°, x' = y, y' = −x, makes the
/// PlanarArm joint angles *equal* to the paper's q (no offset): the arm tip is
/// p' = (Σ l c_a, Σ l s_a) = (p_y, −p_x). Gravity: the paper's tests enable "only vertical planar
/// motions" (Sec. IV), with q = 0 the upright pose along +y, so gravity acts along −y, i.e. along
/// −x' in the arm's frame: `gravity_direction = (−1, 0)`.
///
/// \code
///   robosmc::PlanarArm arm(robosmc::comau_smart3_params());   // the stand-in
///   Eigen::Vector3d x = robosmc::comau_smart3_pose(arm.params().lengths, q);  // (p_x, p_y, φ)
/// \endcode

#include <Eigen/Core>

#include "robosmc/core/types.hpp"
#include "robosmc/model/planar_arm.hpp"

namespace robosmc {

/// The stand-in physical parameters (NOTES.md §3); every field is a stand-in, not a published value.
struct ComauSmart3Params {
  Vector lengths = Vector{{0.59, 0.66, 0.095}};        ///< l_i [m] (Smart SiX geometry)
  Vector masses = Vector{{20.0, 12.0, 3.0}};           ///< m_i [kg]
  Vector armature = Vector{{1.0, 1.0, 1.0}};           ///< reflected rotor inertia [kg·m²]
  Vector viscous_friction = Vector{{10.0, 10.0, 3.0}};  ///< F_v [N·m·s/rad]
  Vector coulomb_friction = Vector{{10.0, 10.0, 3.0}};  ///< F_s [N·m]
  double gravity = 9.81;  ///< [m/s²]; vertical plane, along the paper's −y
  /// A load at the tip of link 3 (PlanarArmParams::payload; the paper has none); default none.
  Payload payload;
};

/// The PlanarArm parameters of the stand-in, in the arm frame x' = y, y' = −x described above.
PlanarArmParams comau_smart3_params(const ComauSmart3Params& p = {});

/// Direct kinematics (29) in the paper's frame: (p_x [m], p_y [m], φ [rad]) for q of size 3.
/// `lengths` = (l1, l2, l3). Real-time safe.
Eigen::Vector3d comau_smart3_pose(const Vector& lengths, const Vector& q) noexcept;

/// The paper-frame position (p_x, p_y) of a point given in the PlanarArm frame (x', y').
inline Eigen::Vector2d comau_from_arm_frame(const Eigen::Vector2d& arm_point) noexcept {
  return {-arm_point.y(), arm_point.x()};
}

}  // namespace robosmc
