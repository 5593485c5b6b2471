#pragma once
/// \file
/// Simulation only: signals a controller defines from the plant's TRUE state, which a real
/// controller never sees (e.g. Wang 2020's true perturbation psi_i, to plot against its
/// estimate psi_hat_i). Kept off the real-time Controller interface, which carries only what a
/// robot can give; a controller that defines such signals also derives from TruthSignalSource,
/// and the Simulator finds it with dynamic_cast once per run and logs the signals after the
/// controller's own (the same columns for every sample).
///
/// Usage (a controller):
/// \code
///   class MyController final : public robosmc::Controller, public robosmc::TruthSignalSource {
///     // configure(): set_truth_signal_names({"psi_1"}); override truth_signals()
///   };
/// \endcode

#include <string>
#include <utility>
#include <vector>

#include "robosmc/core/types.hpp"

namespace robosmc {

class TruthSignalSource {
 public:
  virtual ~TruthSignalSource() = default;

  /// Names of the truth signals (e.g. "psi_1"); fixed at configure.
  const std::vector<std::string>& truth_signal_names() const noexcept { return truth_names_; }

  /// The values of truth_signal_names() (same order) given the true state x, the true
  /// acceleration q̈ and the applied torque τ at this sample. No allocation.
  virtual void truth_signals(const JointState& x, const Vector& qddot, const Vector& tau,
                             Eigen::Ref<Vector> out) const noexcept = 0;

 protected:
  /// Called by the deriving controller's configure(). May allocate.
  void set_truth_signal_names(std::vector<std::string> names) { truth_names_ = std::move(names); }

 private:
  std::vector<std::string> truth_names_;
};

}  // namespace robosmc
