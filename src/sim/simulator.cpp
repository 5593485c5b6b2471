#include "robosmc/sim/simulator.hpp"

#include <cmath>

#include "robosmc/control/truth_signals.hpp"

namespace robosmc {
namespace {

double quantize(double v, double quantum) noexcept {
  return quantum > 0.0 ? quantum * std::round(v / quantum) : v;
}

double uniform(std::mt19937_64& rng, double bound) noexcept {
  return bound * (2.0 * std::generate_canonical<double, 53>(rng) - 1.0);
}

double gaussian(std::mt19937_64& rng, double std_dev) noexcept {
  // Box–Muller: the same sequence on every standard library
  const double u1 = 1.0 - std::generate_canonical<double, 53>(rng);
  const double u2 = std::generate_canonical<double, 53>(rng);
  return std_dev * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

MaybeError optional_size(std::string_view name, const Vector& v, Eigen::Index n) {
  if (v.size() == 0) return std::nullopt;
  return first_error(require_size(name, v, n), require_nonnegative(name, v));
}

}  // namespace

std::string_view to_string(RunStatus s) noexcept { return s == RunStatus::ok ? "ok" : "diverged"; }

std::optional<Eigen::Index> RunLog::column(std::string_view name) const {
  for (std::size_t j = 0; j < columns.size(); ++j)
    if (columns[j] == name) return static_cast<Eigen::Index>(j);
  return std::nullopt;
}

MaybeError SensorParams::validate(Eigen::Index dof) const {
  return first_error(optional_size("sensors.position_noise_std", position_noise_std, dof),
                     optional_size("sensors.position_noise_bound", position_noise_bound, dof),
                     optional_size("sensors.velocity_noise_std", velocity_noise_std, dof),
                     optional_size("sensors.velocity_noise_bound", velocity_noise_bound, dof),
                     require_nonnegative("sensors.position_quantum", position_quantum),
                     require_nonnegative("sensors.velocity_quantum", velocity_quantum),
                     delay < 0 ? MaybeError(Error{"sensors.delay = " + std::to_string(delay) +
                                                  " must be >= 0"})
                               : std::nullopt);
}

Eigen::Index SimulationParams::samples() const noexcept {
  return static_cast<Eigen::Index>(std::llround(duration / sample_time));
}

MaybeError SimulationParams::validate(Eigen::Index dof) const {
  if (auto err = first_error(require_positive("sample_time", sample_time),
                             require_positive("duration", duration),
                             require_positive("runaway_position", runaway_position),
                             require_positive("runaway_velocity", runaway_velocity)))
    return err;
  if (duration < sample_time)
    return Error{"duration = " + std::to_string(duration) + " is shorter than one sample_time"};
  // the sample count must be a whole number samples() can hold (2^53: exact in a double)
  if (!(duration / sample_time < 9007199254740992.0))
    return Error{"duration = " + format_number(duration) + " s at sample_time = " +
                 format_number(sample_time) + " s is " + format_number(duration / sample_time) +
                 " samples, more than 2^53"};
  if (auto err = with_context(metrics.validate(), "metrics.")) return err;
  if (substeps < 0) return Error{"substeps = " + std::to_string(substeps) + " must be >= 0"};
  if (actuation_delay < 0)
    return Error{"actuation_delay = " + std::to_string(actuation_delay) + " must be >= 0"};
  if (auto err = sensors.validate(dof)) return err;
  for (std::size_t i = 0; i < torque_disturbances.size(); ++i)
    if (auto err = torque_disturbances[i].validate(dof))
      return with_context(err, "torque_disturbances[" + std::to_string(i) + "]: ");
  for (std::size_t i = 0; i < acceleration_perturbations.size(); ++i)
    if (auto err = acceleration_perturbations[i].validate(dof))
      return with_context(err, "acceleration_perturbations[" + std::to_string(i) + "]: ");
  for (std::size_t i = 0; i < faults.size(); ++i)
    if (auto err = faults[i].validate(dof))
      return with_context(err, "faults[" + std::to_string(i) + "]: ");
  if (auto err = guards.validate(dof)) return with_context(err, "guards.");
  return std::nullopt;
}

/// The perturbations as the plant sees them.
class Simulator::External final : public ExternalInput {
 public:
  explicit External(const Simulator& sim) : sim_(sim) {}
  void evaluate(double t, const JointState& x, Eigen::Ref<Vector> torque,
                Eigen::Ref<Vector> acceleration) const noexcept override {
    for (const auto& p : sim_.torque_perturbations_) p.add_to(t, x, torque);
    for (const auto& p : sim_.accel_perturbations_) p.add_to(t, x, acceleration);
  }

 private:
  const Simulator& sim_;
};

MaybeError Simulator::configure(const SimulationParams& params, std::unique_ptr<Plant> plant,
                                std::unique_ptr<Trajectory> trajectory, const JointState& x0) {
  if (!plant || !trajectory) return Error{"the simulator needs a plant and a trajectory"};
  const Eigen::Index n = plant->dof();
  if (auto err = params.validate(n)) return err;
  if (trajectory->dof() != n)
    return Error{"trajectory has " + std::to_string(trajectory->dof()) + " joints, plant has " +
                 std::to_string(n)};
  if (auto err = first_error(require_size("initial q", x0.q, n), require_finite("initial q", x0.q),
                             require_size("initial qdot", x0.qdot, n),
                             require_finite("initial qdot", x0.qdot)))
    return err;
  const int k = params.substeps > 0 ? params.substeps : plant->default_substeps(params.sample_time);
  if (auto err = plant->set_timing(params.sample_time, k)) return err;

  torque_perturbations_.assign(params.torque_disturbances.size(), Perturbation{});
  for (std::size_t i = 0; i < params.torque_disturbances.size(); ++i)
    if (auto err = torque_perturbations_[i].configure(params.torque_disturbances[i], n)) return err;
  accel_perturbations_.assign(params.acceleration_perturbations.size(), Perturbation{});
  for (std::size_t i = 0; i < params.acceleration_perturbations.size(); ++i)
    if (auto err = accel_perturbations_[i].configure(params.acceleration_perturbations[i], n))
      return err;
  faults_.assign(params.faults.size(), Fault{});
  for (std::size_t i = 0; i < params.faults.size(); ++i)
    if (auto err = faults_[i].configure(params.faults[i], n, params.sample_time)) return err;

  params_ = params;
  substeps_ = k;
  plant_ = std::move(plant);
  trajectory_ = std::move(trajectory);
  kinematics_ = plant_->model().has_end_effector() ? plant_->model().clone() : nullptr;
  desired_ee_.resize(kinematics_ ? params.samples() : 0, 3);
  desired_ee_samples_ = 0;
  x0_ = x0;
  previous_position_ = Vector::Zero(n);
  return std::nullopt;
}

void Simulator::sense(const JointState& x, JointState& y) noexcept {
  const SensorParams& s = params_.sensors;
  const Eigen::Index n = x.dof();
  const double h = params_.sample_time;
  for (Eigen::Index i = 0; i < n; ++i) {
    double q = x.q[i];
    if (s.position_noise_std.size()) q += gaussian(rng_, s.position_noise_std[i]);
    if (s.position_noise_bound.size()) q += uniform(rng_, s.position_noise_bound[i]);
    y.q[i] = quantize(q, s.position_quantum);
    double v;
    if (s.velocity == VelocitySource::backward_difference) {
      v = (y.q[i] - previous_position_[i]) / h;
    } else {
      v = x.qdot[i];
      if (s.velocity_noise_std.size()) v += gaussian(rng_, s.velocity_noise_std[i]);
      if (s.velocity_noise_bound.size()) v += uniform(rng_, s.velocity_noise_bound[i]);
    }
    y.qdot[i] = quantize(v, s.velocity_quantum);
    previous_position_[i] = y.q[i];
  }
}

std::vector<std::string> Simulator::log_columns(const Controller& controller) const {
  // t, then per joint q_i, qd_i, e_i, tau_i, then the controller's signals, its truth signals
  // and the task error
  std::vector<std::string> columns = {"t"};
  for (Eigen::Index i = 1; i <= plant_->dof(); ++i)
    for (const char* c : {"q_", "qd_", "e_", "tau_"}) columns.push_back(c + std::to_string(i));
  for (const auto& s : controller.signal_names()) columns.push_back(s);
  if (const auto* truth = dynamic_cast<const TruthSignalSource*>(&controller))
    for (const auto& s : truth->truth_signal_names()) columns.push_back(s);
  if (kinematics_)
    for (const char* c : {"ee_err_x", "ee_err_y", "ee_err_z"}) columns.push_back(c);
  return columns;
}

Simulator::SampleFaults Simulator::inject_faults(Eigen::Index k, JointState& y,
                                                 const JointState& received,
                                                 long& injected) noexcept {
  SampleFaults at;
  for (auto& f : faults_) {
    f.on_sample(k, fault_rng_);  // every fault draws (or not) whatever the others do
    if (!f.active()) continue;
    at.missing = at.missing || f.kind() == FaultKind::sensor_missing;
    at.late = at.late || f.kind() == FaultKind::late_sample;
  }
  if (at.missing) {  // no reading arrives: nothing to corrupt
    ++injected;
    return at;
  }
  for (auto& f : faults_)
    if (f.active()) injected += f.corrupt(y, received);
  return at;
}

MaybeError Simulator::prepare(Controller& controller) const {
  if (auto err = controller.set_guards(params_.sample_time, params_.guards)) return err;
  controller.reset(x0_, 0.0);
  return std::nullopt;
}

RunResult Simulator::run(Controller& controller) { return run(controller, nullptr); }

RunResult Simulator::run(Controller& controller, UpdateObserver* observer) {
  RunResult result;
  const Eigen::Index n = plant_->dof();
  if (controller.dof() != n) {
    result.status = RunStatus::diverged;
    result.message = "controller has " + std::to_string(controller.dof()) + " joints, plant has " +
                     std::to_string(n);
    return result;
  }
  const double h = params_.sample_time;
  const Eigen::Index N = params_.samples();
  const bool has_task = kinematics_ != nullptr;
  if (observer) observer->begin(controller, N);  // before the log: it may refuse the run

  const auto& signal_names = controller.signal_names();
  // simulation-only signals, when the controller defines some: looked up once per run
  static const std::vector<std::string> kNoTruthSignals;
  const auto* truth_source = dynamic_cast<const TruthSignalSource*>(&controller);
  const auto& truth_names = truth_source ? truth_source->truth_signal_names() : kNoTruthSignals;
  result.log.columns = log_columns(controller);
  const Eigen::Index cols = static_cast<Eigen::Index>(result.log.columns.size());
  Matrix& log = result.log.data;
  log.resize(N, cols);
  result.saturated_samples = Eigen::VectorXi::Zero(n);

  MetricsAccumulator metrics;
  if (auto err = metrics.configure(n, h, has_task, params_.metrics)) {
    result.status = RunStatus::diverged;
    result.message = err->message;
    return result;
  }

  // buffers, all sized before the loop
  Reference ref(n);
  JointState measured(n);
  std::vector<JointState> sensor_line(params_.sensors.delay + 1, JointState(n));
  std::vector<Vector> actuator_line(params_.actuation_delay + 1, Vector::Zero(n));
  JointState received = x0_;  // what the controller received at its last update
  Vector command = Vector::Zero(n), tau = Vector::Zero(n), e = Vector::Zero(n);
  Vector issued = Vector::Zero(n);        // the command entering the actuation line
  Vector late_command = Vector::Zero(n);  // a late command, issued at the next sample
  bool late_pending = false;
  Vector signals = Vector::Zero(static_cast<Eigen::Index>(signal_names.size()));
  Vector truth = Vector::Zero(static_cast<Eigen::Index>(truth_names.size()));
  Vector qddot = Vector::Zero(n);
  const Vector& tau_max = plant_->model().torque_limit();
  External external(*this);

  // start of the run: one seed (and the faults' own generator), the plant, the perturbations,
  // the faults, the controller
  rng_.seed(params_.seed);
  fault_rng_.seed(splitmix64(params_.seed ^ kFaultSeedMix));
  plant_->reset(x0_);
  for (auto& p : torque_perturbations_) p.reset(x0_);
  for (auto& p : accel_perturbations_) p.reset(x0_);
  for (auto& f : faults_) f.reset();
  previous_position_ = x0_.q;
  for (auto& y : sensor_line) y = x0_;
  if (auto err = prepare(controller)) {
    log.resize(0, cols);
    result.status = RunStatus::diverged;
    result.message = err->message;
    return result;
  }

  Eigen::Index k = 0;
  for (; k < N; ++k) {
    const double t = static_cast<double>(k) * h;
    const JointState& x = plant_->state();
    // reference and measurement (delayed by whole samples through a ring)
    trajectory_->evaluate(t, ref);
    const std::size_t slot = static_cast<std::size_t>(k) % sensor_line.size();
    const std::size_t read = static_cast<std::size_t>(k + 1) % sensor_line.size();
    sense(x, sensor_line[slot]);
    measured = sensor_line[read];  // written `delay` samples ago
    // faults on the reading the controller receives (or no reading at all)
    const SampleFaults faulted = inject_faults(k, measured, received, result.faults_injected);
    // control, unless the measurement is missing
    if (!faulted.missing) {
      const Status status = controller.update({t, measured, ref}, command);
      if (observer) observer->on_update({t, measured, ref}, command, status);
      if (status == Status::input_not_finite) ++result.input_not_finite;
      if (status == Status::output_not_finite) ++result.output_not_finite;
      received = measured;
    }
    // the command issued: a late one from the last sample, else this sample's unless it is
    // missing or late (the last one is held)
    const bool new_command = !faulted.missing;
    if (late_pending) {
      issued = late_command;
      late_pending = false;
    } else if (new_command && !faulted.late) {
      issued = command;
    }
    if (new_command && faulted.late) {
      late_command = command;
      late_pending = true;
      ++result.faults_injected;
    }
    // actuation delay, saturation, actuator faults
    const std::size_t aslot = static_cast<std::size_t>(k) % actuator_line.size();
    const std::size_t aread = static_cast<std::size_t>(k + 1) % actuator_line.size();
    actuator_line[aslot] = issued;
    tau = actuator_line[aread];  // issued `actuation_delay` samples ago
    if (params_.saturate)
      for (Eigen::Index i = 0; i < n; ++i)
        if (std::abs(tau[i]) >= tau_max[i]) {
          tau[i] = std::copysign(tau_max[i], tau[i]);
          ++result.saturated_samples[i];
        }
    for (const auto& f : faults_)
      if (f.active()) result.faults_injected += f.reduce(tau);
    // log and metrics on the true state
    e = ref.q - x.q;
    log(k, 0) = t;
    for (Eigen::Index i = 0; i < n; ++i) {
      log(k, 1 + 4 * i) = x.q[i];
      log(k, 2 + 4 * i) = ref.q[i];
      log(k, 3 + 4 * i) = e[i];
      log(k, 4 + 4 * i) = tau[i];
    }
    Eigen::Index c = 1 + 4 * n;
    if (signals.size()) {
      controller.signals(signals);
      for (Eigen::Index j = 0; j < signals.size(); ++j) log(k, c++) = signals[j];
    }
    const Eigen::Index truth_column = c;
    c += truth.size();
    const Eigen::Index task_column = c;
    if (has_task && k == desired_ee_samples_) {
      desired_ee_.row(k) = kinematics_->end_effector_position(ref.q).transpose();
      ++desired_ee_samples_;
    }
    // the end effector of x: from the plant's own step where it computes it (MuJoCo), after
    // advance() below; otherwise from the model now, before x moves on
    Eigen::Vector3d actual_ee = Eigen::Vector3d::Zero();
    const bool ee_from_step = has_task && plant_->end_effector_from_step();
    if (has_task && !ee_from_step) actual_ee = kinematics_->end_effector_position(x.q);
    // perturbations for this sample, then integrate with τ held
    for (auto& p : torque_perturbations_) p.on_sample(t, rng_);
    for (auto& p : accel_perturbations_) p.on_sample(t, rng_);
    if (truth.size()) {  // simulation-only signals from the true state and acceleration
      plant_->acceleration(t, tau, external, qddot);
      truth_source->truth_signals(x, qddot, tau, truth);
      for (Eigen::Index j = 0; j < truth.size(); ++j) log(k, truth_column + j) = truth[j];
    }
    plant_->advance(t, tau, external);
    if (has_task) {
      if (ee_from_step) actual_ee = plant_->step_start_end_effector();
      const Eigen::Vector3d task_error = desired_ee_.row(k).transpose() - actual_ee;
      for (int j = 0; j < 3; ++j) log(k, task_column + j) = task_error[j];
      metrics.add(t, e, tau, &task_error);
    } else {
      metrics.add(t, e, tau);
    }
    // divergence: non-finite or runaway state
    const JointState& next = plant_->state();
    if (!next.q.allFinite() || !next.qdot.allFinite() ||
        next.q.cwiseAbs().maxCoeff() > params_.runaway_position ||
        next.qdot.cwiseAbs().maxCoeff() > params_.runaway_velocity) {
      result.status = RunStatus::diverged;
      result.message = "state became " +
                       std::string(next.q.allFinite() && next.qdot.allFinite() ? "runaway"
                                                                               : "non-finite") +
                       " at t = " + std::to_string(t + h) + " s";
      ++k;
      break;
    }
  }
  log.conservativeResize(k, cols);
  result.status_counts = controller.status_counts();
  result.metrics = metrics.result();
  result.integrator = plant_->integrator_counts();
  return result;
}

}  // namespace robosmc
