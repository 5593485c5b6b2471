#pragma once
// The relay of the sliding-mode laws, shared by the control layer's files (one definition, so that
// a unity build, which compiles several of them as one, sees one).

namespace robosmc::control_detail {

/// sign(x) with sign(0) = 0, and 0 for NaN
inline double sgn(double x) noexcept { return (x > 0.0) - (x < 0.0); }

}  // namespace robosmc::control_detail
