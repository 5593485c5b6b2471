#pragma once
/// \file
/// The controller layer's scalar: `Real` is float when the library is built with
/// `-DROBOSMC_SCALAR=float` (CMake defines ROBOSMC_SCALAR_FLOAT for the library and its users),
/// double otherwise (docs/float.md).
///
/// The controllers, observers, differentiators and fractional operators (control/, estimation/,
/// fractional/) compute and keep their state in Real; their public interface stays double
/// (ControlInput, JointState, Reference, tau and the parameter structs, all robosmc::Vector):
/// the plants, the simulator and the app are double, and the conversions at the boundary are
/// 6·dof per sample on entry and dof on exit. With Real = double every cast is a no-op, so the
/// double build is bit for bit the build without a Real.

#include <Eigen/Core>

namespace robosmc {

#ifdef ROBOSMC_SCALAR_FLOAT
using Real = float;
#else
using Real = double;
#endif

using RealVector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;
using RealMatrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;

/// A double (a parameter, a measurement) rounded to Real: the one explicit narrowing.
constexpr Real real(double x) noexcept { return static_cast<Real>(x); }

}  // namespace robosmc
