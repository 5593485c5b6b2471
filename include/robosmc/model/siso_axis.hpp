#pragma once
/// \file
/// The single-axis plant of Wang 2020, §4.1, eq. (36): \f$ m\ddot x + c\dot x = \tau + d \f$,
/// a second-order SISO system "assumed as a hydraulic servo system" (m = 6.7 kg·m²,
/// c = 2400 kg·m²/s in the paper). As a RobotModel: M = m, C = 0, g = 0 and viscous friction
/// F_v = c; the disturbance d is the simulator's torque disturbance.
///
/// Usage:
/// \code
///   robosmc::SisoAxisParams p;          // the paper's m and c
///   robosmc::SisoAxis axis(p);           // throws std::invalid_argument on bad parameters
/// \endcode

#include <limits>
#include <memory>
#include <string>

#include "robosmc/core/error.hpp"
#include "robosmc/model/robot_model.hpp"

namespace robosmc {

struct SisoAxisParams {
  double mass = 6.7;       ///< m, inertia [kg·m²], > 0
  double damping = 2400.0;  ///< c, viscous coefficient [kg·m²/s], >= 0
  double torque_limit = std::numeric_limits<double>::infinity();  ///< |τ| bound [N·m], > 0 (inf: none)

  MaybeError validate() const;
};

class SisoAxis final : public RobotModel {
 public:
  explicit SisoAxis(const SisoAxisParams& params);
  std::string name() const override { return "siso_axis"; }
  std::unique_ptr<RobotModel> clone() const override;
  const SisoAxisParams& params() const noexcept { return params_; }

  void mass_matrix(const Vector&, Eigen::Ref<Matrix> M) override { M(0, 0) = params_.mass; }
  void coriolis_matrix(const Vector&, const Vector&, Eigen::Ref<Matrix> C) override {
    C(0, 0) = 0.0;
  }
  void gravity(const Vector&, Eigen::Ref<Vector> g) override { g[0] = 0.0; }
  double potential_energy(const Vector&) override { return 0.0; }

 private:
  SisoAxisParams params_;
};

}  // namespace robosmc
