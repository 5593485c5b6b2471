#pragma once
// The relay of the sliding-mode laws, shared by the control layer's files (one definition, so that
// a unity build, which compiles several of them as one, sees one). For Real and double alike.

namespace robosmc::control_detail {

template <class T>
inline T sgn(T x) noexcept {
  return static_cast<T>((x > T(0)) - (x < T(0)));
}

}  // namespace robosmc::control_detail
