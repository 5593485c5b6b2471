#pragma once
/// \file
/// The loops whose wall-clock times make robosmc's simulation figures, shared by
/// bench/sim_bench.cpp (Google Benchmark) and `robosmc bench` (app/bench/bench.cpp), so both
/// measure the same thing:
/// - BareMujocoLoop: the Panda model stepped by MuJoCo alone (gravity compensation as ctrl,
///   the model's own integrator and step), the reference for the simulation overhead;
/// - PandaClosedLoop: the same length through robosmc's Simulator, computed torque (or PD hold)
///   at 1 kHz on a MuJoCo plant with the same integrator and step, metrics and log included;
/// - PdHoldLoop: a PD hold on any plant, for the real-time factor of the analytic plants;
/// - PlantAloneLoop: Plant::advance alone, the integrator's own share of that figure.
/// The overhead ratio is PandaClosedLoop time / BareMujocoLoop time for the same duration.

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "robosmc/control/computed_torque.hpp"
#include "robosmc/control/pd.hpp"
#include "robosmc/model/mujoco_model.hpp"
#include "robosmc/sim/simulator.hpp"

namespace robosmc::bench {

/// The Panda's home pose [rad] (as scenarios/wang2020/panda_7dof.yaml).
inline Vector panda_home() {
  Vector q(7);
  q << 0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853;
  return q;
}

/// MuJoCo alone: ctrl-free stepping with qfrc_applied = the bias forces (gravity compensation).
class BareMujocoLoop {
 public:
  /// Loads the MJCF file; throws std::runtime_error with MuJoCo's message.
  explicit BareMujocoLoop(const std::string& xml) {
    char error[1000] = "";
    model_ = mj_loadXML(xml.c_str(), nullptr, error, sizeof(error));
    if (!model_) throw std::runtime_error("cannot load " + xml + ": " + error);
    data_ = mj_makeData(model_);
  }
  BareMujocoLoop(const BareMujocoLoop&) = delete;
  BareMujocoLoop& operator=(const BareMujocoLoop&) = delete;
  ~BareMujocoLoop() {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }

  double timestep() const { return model_->opt.timestep; }  ///< [s]

  /// One run of `duration` simulated seconds from the home pose at rest.
  void run(double duration) {
    mj_resetData(model_, data_);
    const Vector q = panda_home();
    for (int i = 0; i < model_->nq && i < q.size(); ++i) data_->qpos[i] = q[i];
    mj_forward(model_, data_);
    const long steps = static_cast<long>(duration / model_->opt.timestep + 0.5);
    for (long k = 0; k < steps; ++k) {
      for (int i = 0; i < model_->nv; ++i) data_->qfrc_applied[i] = data_->qfrc_bias[i];
      mj_step(model_, data_);
    }
  }

  /// The same start, then `tau` (rows: samples, columns: joints) applied as qfrc_applied, one
  /// mj_step per row: a closed loop's torques replayed, so MuJoCo does exactly the closed loop's
  /// physics (the same states bit for bit) without robosmc around it.
  void replay(const Matrix& tau) {
    mj_resetData(model_, data_);
    const Vector q = panda_home();
    for (int i = 0; i < model_->nq && i < q.size(); ++i) data_->qpos[i] = q[i];
    mj_forward(model_, data_);
    for (Eigen::Index k = 0; k < tau.rows(); ++k) {
      for (int i = 0; i < model_->nv; ++i) data_->qfrc_applied[i] = tau(k, i);
      mj_step(model_, data_);
    }
  }

  double first_position() const { return data_->qpos[0]; }  ///< keeps the loop observable

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

/// robosmc's closed loop on the Panda: 1 ms sampling, one MuJoCo step per sample (the model
/// file's RK4 at 1 ms, as the bare loop). `computed_torque` follows a 0.2 rad, 1 rad/s sinusoid
/// about home with kp = 400, kd = 40; otherwise a PD (kp = 600, kd = 50) holds home, which
/// leaves the loop's own cost with no model in the controller.
class PandaClosedLoop {
 public:
  MaybeError configure(const std::string& xml, double duration, bool computed_torque = true) {
    SimulationParams p;
    p.sample_time = 1e-3;
    p.duration = duration;
    p.substeps = 1;
    JointState x0(7);
    x0.q = panda_home();
    std::unique_ptr<Trajectory> trajectory;
    if (computed_torque) {
      SinusoidParams s;
      s.offset = panda_home();
      s.amplitude = Vector::Constant(7, 0.2);
      s.omega = Vector::Constant(7, 1.0);
      s.phase = Vector::Zero(7);
      trajectory = std::make_unique<SinusoidTrajectory>(s);
    } else {
      ConstantParams hold;
      hold.q = panda_home();
      trajectory = std::make_unique<ConstantTrajectory>(hold);
    }
    if (auto err = simulator_.configure(p, std::make_unique<MujocoPlant>(MujocoModel::load(xml)),
                                        std::move(trajectory), x0))
      return err;
    if (computed_torque) {
      ComputedTorqueParams g;
      g.kp = Vector::Constant(7, 400.0);
      g.kd = Vector::Constant(7, 40.0);
      auto c = std::make_unique<ComputedTorqueController>();
      if (auto err = c->configure(g, MujocoModel::load(xml))) return err;
      controller_ = std::move(c);
    } else {
      PdParams g;
      g.kp = Vector::Constant(7, 600.0);
      g.kd = Vector::Constant(7, 50.0);
      auto c = std::make_unique<PdController>();
      if (auto err = c->configure(g)) return err;
      controller_ = std::move(c);
    }
    return std::nullopt;
  }

  RunResult run() { return simulator_.run(*controller_); }

 private:
  Simulator simulator_;
  std::unique_ptr<Controller> controller_;
};

/// The torque each sample of a PandaClosedLoop run applied (rows: samples), for
/// BareMujocoLoop::replay.
inline Matrix applied_torques(const RunResult& r) {
  const Eigen::Index n = (r.log.data.cols() - 1) / 4;
  Matrix tau(r.log.data.rows(), std::min<Eigen::Index>(n, 7));
  for (Eigen::Index i = 0; i < tau.cols(); ++i) tau.col(i) = r.log.data.col(4 + 4 * i);
  return tau;
}

/// A PD hold of `q_hold` from rest at `x0` on any plant, 1 ms sampling, `substeps` integrator
/// steps per sample (0: the plant's default, RK4 at 0.1 ms for an analytic plant).
class PdHoldLoop {
 public:
  MaybeError configure(std::unique_ptr<Plant> plant, const JointState& x0, const Vector& q_hold,
                       double duration, double kp, double kd, int substeps = 0) {
    SimulationParams p;
    p.sample_time = 1e-3;
    p.duration = duration;
    p.substeps = substeps;
    ConstantParams hold;
    hold.q = q_hold;
    if (auto err = simulator_.configure(p, std::move(plant),
                                        std::make_unique<ConstantTrajectory>(hold), x0))
      return err;
    PdParams g;
    g.kp = Vector::Constant(q_hold.size(), kp);
    g.kd = Vector::Constant(q_hold.size(), kd);
    return controller_.configure(g);
  }

  RunResult run() { return simulator_.run(controller_); }

 private:
  Simulator simulator_;
  PdController controller_;
};

/// The plant alone: Plant::advance over `duration` at 1 ms samples with `substeps` steps each,
/// zero torque and no perturbation, from `x0`; nothing else (no controller, log or metrics).
class PlantAloneLoop {
 public:
  MaybeError configure(std::unique_ptr<Plant> plant, const JointState& x0, int substeps) {
    plant_ = std::move(plant);
    x0_ = x0;
    tau_ = Vector::Zero(plant_->dof());
    return plant_->set_timing(1e-3, substeps);
  }
  const Plant& plant() const noexcept { return *plant_; }
  /// Returns the final q[0], to keep the loop observable.
  double run(double duration) {
    plant_->reset(x0_);
    const long samples = std::lround(duration / 1e-3);
    for (long k = 0; k < samples; ++k) plant_->advance(1e-3 * static_cast<double>(k), tau_, none_);
    return plant_->state().q[0];
  }

 private:
  struct NoInput final : ExternalInput {
    void evaluate(double, const JointState&, Eigen::Ref<Vector>,
                  Eigen::Ref<Vector>) const noexcept override {}
  };
  std::unique_ptr<Plant> plant_;
  JointState x0_;
  Vector tau_;
  NoInput none_;
};

}  // namespace robosmc::bench
