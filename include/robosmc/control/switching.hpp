#pragma once
/// \file
/// One controller, then another: a PD that homes the arm, then the sliding-mode law. The second
/// takes over (Controller::take_over()) at a set time or at the first sample after
/// request_switch() (from any thread), seeded from the running command where its law has a
/// command integrator and blended from it otherwise, so the torque does not jump
/// (docs/deployment.md, "Bumpless changes"). Scenario files: `type: switch` with `first:`,
/// `then:`, `at:` and `blend_time:` (docs/scenarios.md).
///
/// \code
///   robosmc::SwitchingController c;
///   if (auto err = c.configure(std::move(pd), std::move(ffotsmc), {.at = 1.0})) report(err);
/// \endcode

#include <atomic>
#include <limits>
#include <memory>

#include "robosmc/control/controller.hpp"
#include "robosmc/core/error.hpp"

namespace robosmc {

struct SwitchingParams {
  /// The switch time [s]: the first sample with t >= at - h/2 is the second controller's;
  /// +inf: only on request_switch(). Not NaN.
  double at = std::numeric_limits<double>::infinity();
  double blend_time = 0.1;  ///< the blend from the running command [s], >= 0 (0: none)
  double sample_time = 1e-3;  ///< h [s], > 0: the half-sample tolerance of `at`

  MaybeError validate() const;
};

class SwitchingController final : public Controller {
 public:
  /// Both configured, with the same dof. Signals: "switched" (0 or 1), then the first's signals
  /// as "first.<name>" and the second's as "then.<name>". Not real-time safe.
  MaybeError configure(std::unique_ptr<Controller> first, std::unique_ptr<Controller> then,
                       const SwitchingParams& params);
  std::string_view type() const noexcept override { return "switch"; }

  /// Switches at the next sample. Any thread; lock-free. Real-time safe.
  void request_switch() noexcept { requested_.store(true, std::memory_order_relaxed); }
  /// Whether the second controller is running (since the last reset()).
  bool switched() const noexcept { return switched_; }
  /// The time of the switch [s]; NaN before it.
  double switch_time() const noexcept { return switch_t_; }
  /// Whether the second law was seeded at the switch (take_over()'s answer).
  bool seeded() const noexcept { return seeded_; }

  const Controller& first() const noexcept { return *first_; }
  const Controller& then() const noexcept { return *then_; }

  void signals(Eigen::Ref<Vector> out) const noexcept override;

 protected:
  void do_reset(const JointState& x0, double t0) noexcept override;
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override;

 private:
  std::unique_ptr<Controller> first_, then_;
  SwitchingParams params_;
  std::atomic<bool> requested_{false};
  bool switched_ = false, seeded_ = false;
  double switch_t_ = std::numeric_limits<double>::quiet_NaN();
  Vector last_tau_;  // the running command, for take_over()
  mutable Vector first_signals_, then_signals_;  // scratch of signals()
};

}  // namespace robosmc
