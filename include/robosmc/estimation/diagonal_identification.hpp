#pragma once
/// \file
/// Least-squares identification of a diagonal (decoupled) joint model, the nominal model M_o, C_o
/// that Wang 2020's SPO controllers use (eq. (4): M_o q̈ + C_o q̇ = τ + ψ).
///
/// For each joint j separately, from N logged samples k, fit
/// \f[ \tau_{j,k} = M_{o,j}\,\ddot q_{j,k} + C_{o,j}\,\dot q_{j,k} + b_j + r_{j,k} \f]
/// by linear least squares: the regressor rows are \f$[\ddot q_{j,k},\ \dot q_{j,k},\ 1]\f$, the
/// constant \f$b_j\f$ absorbs the mean of gravity and of everything else the diagonal model leaves
/// out, and the system is solved by column-pivoting Householder QR (no normal equations, so the
/// conditioning is that of the regressor, not its square). Reported per joint: the residual
/// rms \f$\sqrt{\tfrac1N\sum_k r_{j,k}^2}\f$ and
/// \f[ R^2_j = 1 - \frac{\sum_k r_{j,k}^2}{\sum_k (\tau_{j,k} - \bar\tau_j)^2}. \f]
///
/// What ends up in the residual (cross-coupling M_jk q̈_k, Coriolis, the part of gravity that
/// varies with q) biases M_o, C_o only as far as it correlates with q̈_j, q̇_j over the run: the
/// excitation decides how diagonal the answer is, and R² says how much the diagonal model explains.
///
/// Offline (not real-time): allocates.

#include "robosmc/core/error.hpp"
#include "robosmc/core/types.hpp"

namespace robosmc {

/// The fitted diagonal model, one entry per joint.
struct DiagonalModel {
  Vector m_o;           ///< inertia [kg·m²] (or [kg] on a prismatic axis)
  Vector c_o;           ///< viscous coefficient [N·m·s/rad]
  Vector b;             ///< constant torque [N·m]
  Vector k;             ///< stiffness [N·m/rad] with DiagonalFit::q, else 0
  Vector residual_rms;  ///< rms of the fit's residual [N·m]
  Vector r_squared;     ///< coefficient of determination [1]; NaN if τ_j is constant
};

/// Two optional changes to the fit, each an N × n matrix like the samples (nullptr: not used):
/// - `q`: the joint positions [rad]; a stiffness column is added, τ_j = M_o q̈_j + C_o q̇_j +
///   K_j q_j + b_j: the linear part of a position-dependent torque (gravity's slope about the run's
///   poses), which would otherwise bias M_o wherever q_j correlates with q̈_j. With one sine per
///   joint q_j − q̄_j = −q̈_j/ω_j² and the two columns are collinear: the fit is rank-deficient (an
///   error) unless the excitation has several frequencies per joint.
/// - `known_torque`: a torque subtracted from τ before the fit (e.g. the gravity g(q) of a CAD
///   model, or the gravity compensation the excitation controller applied).
struct DiagonalFit {
  const Matrix* q = nullptr;
  const Matrix* known_torque = nullptr;
};

/// Fits the model from N × n matrices of samples (row k = sample k, column j = joint j) of q̇
/// [rad/s], q̈ [rad/s²] and τ [N·m]. Errors on mismatched sizes, fewer than 3 samples (4 with a
/// stiffness), non-finite samples, or a joint whose regressor ([q̈, q̇, 1], with `fit.q` [q̈, q̇,
/// q, 1]) is rank-deficient (not excited, or a stiffness the excitation cannot separate).
MaybeError identify_diagonal_model(const Matrix& qdot, const Matrix& qddot, const Matrix& tau,
                                   DiagonalModel& model, const DiagonalFit& fit = {});

}  // namespace robosmc
