#pragma once
/// \file
/// Perturbations acting on the plant: torque disturbances d(t, x) added to the joint torques, or
/// acceleration-level perturbations added to q̈ (Ferrara 2015's q̈ = u − η).
///
/// Deterministic kinds are evaluated continuously (at every integrator stage). Random kinds draw a
/// new value at every control sample from the simulator's one seeded generator and hold it over
/// the sample (Ferrara 2015's held uniform samples); with `bandwidth` > 0 the held samples pass
/// through a first-order low-pass filter y' = ω_c (u − y), solved exactly over each sample, so the
/// perturbation is continuous and |ẏ| <= 2 ω_c · bound (a band-limited noise).

#include <limits>
#include <random>
#include <string_view>

#include "robosmc/core/error.hpp"
#include "robosmc/core/types.hpp"

namespace robosmc {

enum class PerturbationKind {
  constant,       ///< value = amplitude
  sinusoid,       ///< amplitude · sin(frequency · t + phase)
  uniform,        ///< uniform in [−amplitude, amplitude], held per sample
  gaussian,       ///< N(0, amplitude²), held per sample
  spring_damper,  ///< −stiffness ∘ (q − q(0)) − damping ∘ q̇ (Galicki 2015's unbounded D)
};

std::string_view to_string(PerturbationKind kind) noexcept;

struct PerturbationParams {
  PerturbationKind kind = PerturbationKind::constant;
  Vector amplitude;  ///< per joint: value, amplitude, bound or standard deviation [N·m or rad/s²]
  Vector frequency;  ///< sinusoid: per joint [rad/s]
  Vector phase;      ///< sinusoid: per joint [rad] (empty = 0)
  Vector stiffness;  ///< spring_damper: per joint [N·m/rad or 1/s²]
  Vector damping;    ///< spring_damper: per joint [N·m·s/rad or 1/s]
  double bandwidth = 0.0;  ///< random kinds: low-pass corner ω_c [rad/s]; 0 = held samples
  double start_time = 0.0;                                   ///< active from [s]
  double end_time = std::numeric_limits<double>::infinity();  ///< active until [s]

  MaybeError validate(Eigen::Index dof) const;
};

/// One configured perturbation. Real-time safe after configure().
class Perturbation {
 public:
  MaybeError configure(const PerturbationParams& params, Eigen::Index dof);
  /// Start of a run from state x0 (spring_damper records q(0); filters start at 0).
  void reset(const JointState& x0) noexcept;
  /// At the sample instant t_k: draws the random value held until the next sample.
  void on_sample(double t, std::mt19937_64& rng) noexcept;
  /// Adds the perturbation at time t and state x to `out`.
  void add_to(double t, const JointState& x, Eigen::Ref<Vector> out) const noexcept;
  const PerturbationParams& params() const noexcept { return p_; }

 private:
  bool random() const noexcept {
    return p_.kind == PerturbationKind::uniform || p_.kind == PerturbationKind::gaussian;
  }
  PerturbationParams p_;
  Vector q0_;
  Vector held_;      // u_k: the drawn sample
  Vector filtered_;  // y(t_k): the filter state at the sample instant
  double t_sample_ = 0.0;
};

}  // namespace robosmc
