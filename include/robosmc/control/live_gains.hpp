#pragma once
/// \file
/// Gains changed while the controller runs: validated on the thread that asks (a GUI, a ROS
/// parameter callback, a tuning script), handed to the control thread through a lock-free
/// mailbox and set between two updates without allocation, with a bumpless blend from the
/// last command (Controller::blend_from_last_command()).
///
/// A controller offers live gains with a `Gains` struct (the gains that may change during a run:
/// not the structure, such as the number of joints, the fractional orders or an observer's
/// bandwidth, which configure() builds buffers for), `Gains gains() const`, `void
/// set_gains(const Gains&) noexcept` (real-time: assignments of equal sizes) and
/// `MaybeError Gains::validate(Eigen::Index dof) const` (the rules of the law's configure()).
/// PD, Galicki's TSM and Wang's FFOTSMC-SPO family have them (docs/deployment.md).
///
/// \code
///   robosmc::LiveGains<robosmc::PdController> live(pd);  // before the control thread starts
///   // any other thread (one at a time):
///   if (auto err = live.request({kp, kd})) report(err->message);  // nothing changes
///   // the control thread, every sample:
///   live.apply();                  // takes the newest request, if any
///   (void)pd.update(input, tau);   // its first command is the last one, then it blends
/// \endcode

#include <concepts>
#include <mutex>

#include "robosmc/control/controller.hpp"
#include "robosmc/core/error.hpp"
#include "robosmc/core/triple_buffer.hpp"

namespace robosmc {

template <class C>
concept LiveGainsController =
    std::derived_from<C, Controller> &&
    requires(C& c, const C& cc, const typename C::Gains& g, Eigen::Index dof) {
      { cc.gains() } -> std::convertible_to<typename C::Gains>;
      { g.validate(dof) } -> std::same_as<MaybeError>;
      { c.set_gains(g) } noexcept;
    };

template <LiveGainsController C>
class LiveGains {
 public:
  using Gains = typename C::Gains;

  /// The default blend: 0.1 s, 100 samples at 1 kHz; a gain step then changes the command by
  /// 1 % of its jump per millisecond on top of the law's own change.
  static constexpr double kDefaultBlendTime = 0.1;

  /// Takes the configured controller's current gains as the mailbox's first value (sizing its
  /// slots). Not real-time: before the control thread starts, as set_blend_time().
  explicit LiveGains(C& controller) : controller_(controller), box_(controller.gains()) {}

  /// The blend of each change [s], >= 0 (0: the new gains' command at once, with its jump).
  MaybeError set_blend_time(double seconds) {
    if (!(seconds >= 0.0) || !std::isfinite(seconds))
      return Error{"blend_time = " + format_number(seconds) + " must be >= 0 and finite"};
    blend_time_ = seconds;
    return std::nullopt;
  }

  /// From any thread but the control thread (calls from several threads are serialised): checks
  /// `next` against the law's rules for dof() joints and, when it passes, hands it over; the
  /// control thread's next apply() sets it (a newer request before then replaces it). A refused
  /// request changes nothing; its message names the gain and the rule. Not real-time.
  MaybeError request(const Gains& next) {
    if (auto err = next.validate(controller_.dof())) return err;
    const std::lock_guard lock(writer_);
    box_.back() = next;
    box_.publish();
    return std::nullopt;
  }

  /// On the control thread, between two updates: sets the newest requested gains, if any, and
  /// starts the blend. Returns whether it did. Real-time safe: one atomic exchange and
  /// assignments of equal sizes.
  bool apply() noexcept {
    if (!box_.refresh()) return false;
    controller_.set_gains(box_.front());
    controller_.blend_from_last_command(blend_time_);
    ++applied_;
    return true;
  }

  /// How many requests apply() has set (the control thread's count).
  long applied() const noexcept { return applied_; }

 private:
  C& controller_;
  TripleBuffer<Gains> box_;
  std::mutex writer_;  // the mailbox has one writer at a time
  double blend_time_ = kDefaultBlendTime;
  long applied_ = 0;
};

}  // namespace robosmc
