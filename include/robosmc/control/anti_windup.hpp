#pragma once
/// \file
/// Saturation-aware integrators (anti-windup), shared by the laws that integrate inside: Wang
/// 2020's fractional operators, Galicki 2015's manifold integral and v = ∫v̇, Ferrara 2015's
/// u = ∫w. A law given per-joint torque limits computes its unsaturated command τ_u, applies
/// τ = sat(τ_u) (clipping each joint to ±limit, reporting Status::saturated) and protects its
/// integrator(s) x with ẋ = f by the selected mode:
///  - `none`: x keeps integrating f (the unprotected law; only the command is clipped);
///  - `clamp` (conditional integration): x holds, ẋ = 0, on a joint whose τ_u is beyond its
///    limit while f drives τ_u further out; it integrates as usual otherwise;
///  - `back_calculation` with gain k_aw [1/s]: ẋ = f + k_aw · G⁻¹(τ − τ_u), G the map from the
///    integrator to the torque (each law says which), so x bleeds off the excess with time
///    constant 1/k_aw while saturated and is untouched when not (τ = τ_u).
/// Without limits (an empty vector) every mode is the law as it was, bit for bit.
/// Real-time safe: the helpers below neither allocate nor throw.

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "robosmc/core/error.hpp"
#include "robosmc/core/types.hpp"

namespace robosmc {

enum class AntiWindup : std::uint8_t {
  none,              ///< integrate on; only the command is clipped
  clamp,             ///< conditional integration: hold while saturated and pushing outward
  back_calculation,  ///< ẋ = f + k_aw · G⁻¹(τ − τ_u)
};

inline std::string_view to_string(AntiWindup mode) noexcept {
  switch (mode) {
    case AntiWindup::none: return "none";
    case AntiWindup::clamp: return "clamp";
    case AntiWindup::back_calculation: return "back_calculation";
  }
  return "unknown";
}

/// Checks the settings for `dof` joints and a sample period h [s]: `torque_limit` empty or dof
/// entries each > 0 (+inf: no limit on that joint); back_calculation needs 0 < gain and
/// gain · h <= 1 (a larger step overshoots the correction). A mode without limits does nothing.
/// The message names the field, the index and the rule. Not real-time (it builds messages).
inline MaybeError validate_anti_windup(const Vector& torque_limit, AntiWindup mode, double gain,
                                       double sample_time, Eigen::Index dof) {
  if (torque_limit.size())
    if (auto err = first_error(require_size("torque_limit", torque_limit, dof),
                               require_limit("torque_limit", torque_limit)))
      return err;
  if (mode == AntiWindup::back_calculation) {
    if (auto err = require_positive("anti_windup_gain", gain)) return err;
    if (!(gain * sample_time <= 1.0))
      return Error{"anti_windup_gain = " + format_number(gain) + " must be <= 1/sample_time = " +
                   format_number(1.0 / sample_time) +
                   " (back_calculation: gain * h <= 1, else the correction overshoots)"};
  } else if (!(std::isfinite(gain) && gain >= 0.0)) {
    return Error{"anti_windup_gain = " + format_number(gain) + " must be finite and >= 0"};
  }
  return std::nullopt;
}

/// Clips `tau` to ±limit per joint; true when any joint was clipped. An empty limit: no change.
inline bool saturate(const Vector& limit, Eigen::Ref<Vector> tau) noexcept {
  bool clipped = false;
  for (Eigen::Index i = 0; i < limit.size(); ++i)
    if (std::abs(tau[i]) > limit[i]) {
      tau[i] = std::copysign(limit[i], tau[i]);
      clipped = true;
    }
  return clipped;
}

/// The clamp rule: hold the integrator of a joint whose unsaturated command `tau_u` is beyond
/// `limit` when the integrator's increment moves the command by `push` (its sign is what
/// matters) further out.
template <class T>  // double or Real (core/scalar.hpp)
inline bool clamp_holds(T tau_u, T limit, T push) noexcept {
  return std::abs(tau_u) > limit && push * tau_u > T(0);
}

}  // namespace robosmc
