#pragma once
/// \file
/// Faults injected by the simulator: corrupt or missing measurements, a lost share of the torque,
/// a command applied one sample late. A fault is plain data (FaultParams) in
/// SimulationParams::faults, so a scenario or a campaign varies it like any other condition.
///
/// When a fault acts. Sample k is at t_k = k h. A fault's window is the samples with
/// start <= t_k < start + duration; with duration = 0 it is the one sample at `start` (the first
/// sample at or after it, when `start` is not on the grid); with duration = inf it runs to the end.
/// (A sample time is compared with a tolerance of 1e-9 samples, so start = 5 h is sample 5.) Each
/// sample of the window is faulted with `probability`: one Bernoulli draw per fault and sample, for
/// all of its joints at once, from the simulator's fault generator (below); probability 1 faults
/// every sample of the window without a draw.
///
/// What a faulted sample k does, per kind (`joints` are 1-based; empty = every joint):
///  - sensor_value:   the joints' measured q and q̇ are replaced by `value` (a corrupt reading:
///                    NaN, ±inf, 1e30...). A non-finite reading makes the controller hold its
///                    last command (Status::input_not_finite, counted in RunResult).
///  - sensor_hold:    a dropout where the previous measurement is repeated: the joints' q and q̇
///                    are those the controller received at its previous update (y_k = y_{k−1};
///                    at k = 0, the initial state).
///  - sensor_missing: a dropout where no measurement arrives: the controller is not updated at k
///                    (no update() call) and the actuator keeps its last command (no new command
///                    enters the actuation delay line at k). Every joint: `joints` must be empty.
///  - sensor_stuck:   from the window's first sample on, the joints' q and q̇ freeze at the values
///                    the controller receives then, until the window ends (the first sample
///                    counts as faulted, its reading unchanged). `probability` must be 1.
///  - actuator_loss:  the applied torque of the joints is multiplied by (1 − fraction), after
///                    saturation (the saturation count sees the commanded torque); the log's tau
///                    is the applied torque.
///  - late_sample:    the command computed at k is applied one sample late: over [t_k, t_{k+1})
///                    the actuator still holds τ_{k−1}, and τ_k is applied at k+1, in place of
///                    τ_{k+1} (which is then never applied, unless sample k+1 is late too and
///                    τ_{k+1} follows at k+2). The actuation delay comes on top: τ_k reaches the
///                    plant at k + actuation_delay + 1. Every joint: `joints` must be empty.
///
/// Sensor faults act on the measurement as the controller receives it at t_k, after the sensor
/// model (noise, quantization, backward difference, `sensors.delay`), so a fault's time is the
/// controller's sample time; several faults act in list order. They change what the controller
/// sees, never the plant's state, the log's q or the sensor's own history (a backward difference
/// after a fault differentiates the true sensed positions). At a sensor_missing sample no reading
/// arrives, so the other sensor faults do nothing there (a sensor_stuck window starting there
/// freezes at the next reading that arrives), and a late_sample has no command to delay.
///
/// RunResult::faults_injected counts the (sample, joint) pairs the faults corrupted, summed over
/// the faults (two faults on one joint at one sample count twice); a sample without a measurement
/// (sensor_missing) or with a late command (late_sample) counts once, however many such faults
/// act on it.
///
/// Randomness: the draws come from a second generator, seeded at the start of every run from the
/// run's seed (splitmix64(seed ^ kFaultSeedMix)) and drawn only for a fault with probability < 1
/// inside its window. The simulator's main generator (noise, random perturbations) never sees
/// them: adding a fault leaves every noise sequence as it was, and the same seed gives the same
/// fault pattern.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string_view>
#include <vector>

#include "robosmc/core/error.hpp"
#include "robosmc/core/types.hpp"

namespace robosmc {

enum class FaultKind {
  sensor_value,    ///< the joints' q and q̇ read `value`
  sensor_hold,     ///< the joints' reading repeats the previous one
  sensor_missing,  ///< no measurement: no controller update, the command is held
  sensor_stuck,    ///< the joints' reading freezes over the window
  actuator_loss,   ///< the joints' applied torque is scaled by (1 − fraction)
  late_sample,     ///< the command is applied one sample late
};

/// Every kind, in declaration order (for readers and tables).
inline constexpr std::array<FaultKind, 6> kFaultKinds = {
    FaultKind::sensor_value, FaultKind::sensor_hold,   FaultKind::sensor_missing,
    FaultKind::sensor_stuck, FaultKind::actuator_loss, FaultKind::late_sample};

/// The kind's name as written above, e.g. "sensor_value".
std::string_view to_string(FaultKind kind) noexcept;
/// The kind named `name`, or nullopt.
std::optional<FaultKind> fault_kind(std::string_view name) noexcept;

struct FaultParams {
  FaultKind kind = FaultKind::sensor_value;
  std::vector<int> joints;   ///< 1-based joint numbers, each once; empty = every joint
  double start = 0.0;        ///< [s] first sample time the fault may act; >= 0
  double duration = 0.0;     ///< [s] window length; 0 = the one sample at `start`; inf = to the end
  double probability = 1.0;  ///< each sample in the window is faulted with this probability (0, 1]
  double value = std::numeric_limits<double>::quiet_NaN();  ///< sensor_value: the reading that
                                                            ///< replaces q and q̇ [rad, rad/s]
  double fraction = 1.0;  ///< actuator_loss: share of the torque lost, in [0, 1]

  /// Names the field, the value and the rule, e.g. "probability = 0 must be in (0, 1]".
  MaybeError validate(Eigen::Index dof) const;
};

/// The constant mixed into the run's seed for the fault generator.
inline constexpr std::uint64_t kFaultSeedMix = 0x6661756c74730000ULL;  // "faults\0\0"

/// SplitMix64's output function: a well-mixed 64-bit value from any 64-bit input.
constexpr std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// One configured fault: its window in samples and its joints. Real-time safe after configure():
/// reset(), on_sample(), corrupt() and reduce() neither allocate nor throw.
class Fault {
 public:
  /// Validates and sizes everything for `dof` joints and sample time `h` [s].
  MaybeError configure(const FaultParams& params, Eigen::Index dof, double h);
  /// Start of a run.
  void reset() noexcept;
  /// At sample k: decides whether the fault acts there (active()): inside the window, and a
  /// draw from `rng` below `probability` (drawn only there, and only when probability < 1).
  void on_sample(Eigen::Index k, std::mt19937_64& rng) noexcept;
  /// Whether the fault acts at the sample of the last on_sample().
  bool active() const noexcept { return active_; }

  /// A sensor kind at a faulted sample: corrupts `y`, the measurement the controller receives;
  /// `previous` is the one it received at its previous update. Returns the joints corrupted.
  long corrupt(JointState& y, const JointState& previous) noexcept;
  /// actuator_loss at a faulted sample: scales the joints' applied torque. Returns the joints.
  long reduce(Eigen::Ref<Vector> tau) const noexcept;

  const FaultParams& params() const noexcept { return p_; }
  FaultKind kind() const noexcept { return p_.kind; }
  /// First sample of the window and one past its last (Eigen::Index max for inf).
  Eigen::Index first_sample() const noexcept { return first_; }
  Eigen::Index end_sample() const noexcept { return end_; }

 private:
  FaultParams p_;
  std::vector<Eigen::Index> joints_;  // 0-based; every joint when the params name none
  Eigen::Index first_ = 0, end_ = 1;
  bool active_ = false;
  bool frozen_ = false;  // sensor_stuck: the reading is captured
  JointState stuck_;     // sensor_stuck: the captured reading
};

}  // namespace robosmc
