#pragma once
/// \file
/// The sampled-data simulation loop. One control sample k, at t_k = k h:
///
///   1. reference   r_k = trajectory(t_k)
///   2. sense       y_k = quantize(x(t_k) + noise)         (then delayed by `sensors.delay` samples)
///   3. fault       the faults acting at k (sim/faults.hpp) corrupt the delayed reading y_{k−d} the
///                  controller receives, or drop it (sensor_missing: no control step at k)
///   4. control     u_k = controller.update(t_k, y_{k−d}, r_k)
///   5. actuate     the command entering the actuation delay line is c_k = u_k, or c_{k−1} (held)
///                  at a missing or late sample, or u_{k−1} at the sample after a late one;
///                  τ_k = saturate(c_{k−a}) (actuation delay a samples, torque limits), then scaled
///                  by (1 − fraction) on the joints of an acting actuator_loss
///   6. log         t_k, q, q_d, e = q_d − q, τ_k, controller signals; metrics
///   7. perturb     random perturbations draw their value held over [t_k, t_{k+1}); the true
///                  q̈(t_k) then feeds the controller's simulation-only truth signals, if it is a
///                  TruthSignalSource (control/truth_signals.hpp; found once per run)
///   8. integrate   x(t_{k+1}) from x(t_k) with τ_k held (RK4 at h/k or MuJoCo's integrator)
///   9. check       non-finite or runaway state ends the run with status `diverged`
///
/// All randomness of the conditions (sensor noise, random perturbations) comes from one
/// std::mt19937_64 seeded with `seed` at the start of every run: the same seed gives the same run,
/// and every controller of a scenario sees the same noise sequence. The faults' draws come from a
/// second generator seeded from the same `seed` (sim/faults.hpp), so adding a fault changes no
/// noise sequence, and a run without faults is what it was before faults existed.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "robosmc/control/controller.hpp"
#include "robosmc/core/error.hpp"
#include "robosmc/sim/faults.hpp"
#include "robosmc/sim/metrics.hpp"
#include "robosmc/sim/perturbation.hpp"
#include "robosmc/sim/plant.hpp"
#include "robosmc/sim/trajectory.hpp"

namespace robosmc {

/// How the controller's velocity measurement is formed.
enum class VelocitySource {
  state,                ///< the plant's q̇ (plus velocity noise)
  backward_difference,  ///< (y_k − y_{k−1}) / h of the measured positions
};

struct SensorParams {
  Vector position_noise_std;    ///< Gaussian noise on q, per joint [rad] (empty = none)
  Vector position_noise_bound;  ///< uniform noise on q in ±bound, per joint [rad] (empty = none)
  Vector velocity_noise_std;    ///< Gaussian noise on q̇ [rad/s] (empty = none)
  Vector velocity_noise_bound;  ///< uniform noise on q̇ [rad/s] (empty = none)
  double position_quantum = 0.0;  ///< encoder resolution [rad]; 0 = none
  double velocity_quantum = 0.0;  ///< velocity resolution [rad/s]; 0 = none
  VelocitySource velocity = VelocitySource::state;
  int delay = 0;  ///< measurement delay [samples]

  MaybeError validate(Eigen::Index dof) const;
};

struct SimulationParams {
  double sample_time = 1e-3;  ///< controller period h [s]
  double duration = 1.0;      ///< [s]; N = round(duration / h) samples
  int substeps = 0;           ///< integrator steps per sample; 0 = the plant's default
  std::uint64_t seed = 1;     ///< one generator for every random source
  SensorParams sensors;
  int actuation_delay = 0;    ///< [samples]
  bool saturate = true;       ///< clip τ to the plant model's torque limits
  std::vector<PerturbationParams> torque_disturbances;         ///< d(t, x) [N·m]
  std::vector<PerturbationParams> acceleration_perturbations;  ///< added to q̈ [rad/s²]
  std::vector<FaultParams> faults;  ///< injected faults, acting in list order (sim/faults.hpp)
  /// The controller's optional guards (control/controller.hpp): run() sets them with the
  /// expected period sample_time before each run.
  InputGuards guards;
  double runaway_position = 1e3;  ///< |q_i| beyond this [rad] means diverged
  double runaway_velocity = 1e5;  ///< |q̇_i| beyond this [rad/s] means diverged
  MetricsOptions metrics;

  MaybeError validate(Eigen::Index dof) const;
  Eigen::Index samples() const noexcept;
};

enum class RunStatus { ok, diverged };
std::string_view to_string(RunStatus s) noexcept;

/// The logged time series: one row per sample, columns named as in the CSV contract.
struct RunLog {
  std::vector<std::string> columns;
  Matrix data;  ///< rows = samples actually run

  /// The index in `data` of the column named `name` (e.g. "tau_1"), or nullopt if none is.
  std::optional<Eigen::Index> column(std::string_view name) const;
};

struct RunResult {
  RunStatus status = RunStatus::ok;
  std::string message;  ///< why it diverged
  Metrics metrics;
  RunLog log;
  Eigen::VectorXi saturated_samples;  ///< samples at the torque limit, per joint
  long input_not_finite = 0;          ///< samples where the controller held its command (input)
  long output_not_finite = 0;         ///< samples where the controller held its command (law)
  long faults_injected = 0;  ///< (sample, joint) pairs the faults corrupted (sim/faults.hpp)
  /// The controller's Status counts over the run (Controller::status_counts()): its guards'
  /// findings (late samples after a sensor_missing, corrupt readings...) with their first t.
  StatusCounts status_counts{};
  IntegratorCounts integrator;  ///< the plant integrator's steps and events (dopri5; else zeros)
};

/// Runs controllers on one plant, trajectory and set of conditions. Not real-time: it allocates the
/// log at the start of each run; the loop itself does not allocate.
class Simulator {
 public:
  /// `x0` is the true initial state. Checks sizes and parameters.
  MaybeError configure(const SimulationParams& params, std::unique_ptr<Plant> plant,
                       std::unique_ptr<Trajectory> trajectory, const JointState& x0);
  RunResult run(Controller& controller);
  /// What run() does to a controller before its first sample: sets its guards (expected period
  /// sample_time, params().guards) and resets it at the initial state, t = 0. Shared with
  /// `robosmc replay`, which feeds the recorded samples after it.
  MaybeError prepare(Controller& controller) const;
  /// Called by run() after every controller update with what the controller saw and did
  /// (`robosmc run --record`). Real-time: it must not throw; whatever it stores it preallocates
  /// in begin().
  class UpdateObserver {
   public:
    virtual ~UpdateObserver() = default;
    /// Before the run: at most `samples` updates follow.
    virtual void begin(const Controller& controller, Eigen::Index samples) = 0;
    virtual void on_update(const ControlInput& in, const Vector& tau, Status status) noexcept = 0;
  };
  /// run() with an observer of every update (nullptr: none).
  RunResult run(Controller& controller, UpdateObserver* observer);
  /// The log's columns for `controller` (the CSV contract's header); run() logs N = samples()
  /// rows of them. After configure.
  std::vector<std::string> log_columns(const Controller& controller) const;

  Plant& plant() noexcept { return *plant_; }
  const Plant& plant() const noexcept { return *plant_; }
  /// The reference q_d(t) and the true initial state x0 every run starts from (after configure).
  const Trajectory& trajectory() const noexcept { return *trajectory_; }
  const JointState& initial_state() const noexcept { return x0_; }
  const SimulationParams& params() const noexcept { return params_; }
  int substeps() const noexcept { return substeps_; }

 private:
  class External;
  /// What the faults do to one sample beyond corrupting the reading.
  struct SampleFaults {
    bool missing = false;  ///< no measurement: no control step, no new command
    bool late = false;     ///< the command is applied one sample late
  };
  void sense(const JointState& x, JointState& y) noexcept;
  /// The fault step of sample k: draws which faults act, corrupts `y` (the reading the controller
  /// receives; `received` is the one it received last) and counts into `injected`.
  SampleFaults inject_faults(Eigen::Index k, JointState& y, const JointState& received,
                             long& injected) noexcept;

  SimulationParams params_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Trajectory> trajectory_;
  std::unique_ptr<RobotModel> kinematics_;  // separate copy for end-effector positions
  // end-effector position of the reference per sample (rows), the same in every run: computed
  // by the first run that reaches a sample, reused by the next ones
  Matrix desired_ee_;
  Eigen::Index desired_ee_samples_ = 0;
  std::vector<Perturbation> torque_perturbations_, accel_perturbations_;
  JointState x0_;
  int substeps_ = 1;
  std::vector<Fault> faults_;
  std::mt19937_64 rng_;
  std::mt19937_64 fault_rng_;  // the faults' draws only (see the file comment)
  Vector previous_position_;
};

}  // namespace robosmc
