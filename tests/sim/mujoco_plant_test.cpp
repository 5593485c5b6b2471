// MujocoPlant takes mj_step as its parts (checks, mj_forward, the integrator) to read the end
// effector off the step's own kinematics: the same states as mj_step, bit for bit, and a task
// error that is p(q_d) − p(q) of the logged joints, bit for bit.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>

#include "robosmc/control/pd.hpp"
#include "robosmc/model/mujoco_model.hpp"
#include "robosmc/sim/plant.hpp"
#include "robosmc/sim/simulator.hpp"
#include "robosmc/sim/trajectory.hpp"

namespace robosmc {
namespace {

const char* kPanda = ROBOSMC_SOURCE_DIR "/robots/panda_arm_torque.xml";

class NoInput final : public ExternalInput {
  void evaluate(double, const JointState&, Eigen::Ref<Vector>,
                Eigen::Ref<Vector>) const noexcept override {}
};

TEST(MujocoPlant, ItsStepIsMjStepBitForBitAndItsEndEffectorTheModels) {
  auto model = MujocoModel::load(kPanda);
  ASSERT_EQ(model->mj_model()->opt.integrator, mjINT_RK4);  // the Panda file's choice
  // the reference: mj_step on its own mjData of a copy of the same model
  mjModel* m = mj_copyModel(nullptr, model->mj_model());
  mjData* d = mj_makeData(m);
  auto kinematics = MujocoModel::load(kPanda);
  MujocoPlant plant(std::move(model));
  ASSERT_TRUE(plant.end_effector_from_step());
  ASSERT_FALSE(plant.set_timing(1e-3, 2));
  m->opt.timestep = 5e-4;
  JointState x0(7);
  x0.q << 0.1, -0.3, 0.2, -1.6, 0.1, 1.5, -0.7;
  plant.reset(x0);
  for (int i = 0; i < 7; ++i) d->qpos[i] = x0.q[i];
  mj_forward(m, d);
  const NoInput none;
  Vector tau(7);
  for (int k = 0; k < 400; ++k) {
    for (int i = 0; i < 7; ++i) tau[i] = 8.0 * std::sin(0.01 * k * (i + 1));
    const Vector q_start = plant.state().q;
    plant.advance(1e-3 * k, tau, none);
    for (int s = 0; s < 2; ++s) {
      for (int i = 0; i < 7; ++i) d->qfrc_applied[i] = tau[i];
      mj_step(m, d);
    }
    for (int i = 0; i < 7; ++i) {
      ASSERT_EQ(plant.state().q[i], d->qpos[i]) << "sample " << k << " joint " << i;
      ASSERT_EQ(plant.state().qdot[i], d->qvel[i]) << "sample " << k << " joint " << i;
    }
    const Eigen::Vector3d ee = kinematics->end_effector_position(q_start);
    for (int j = 0; j < 3; ++j) ASSERT_EQ(plant.step_start_end_effector()[j], ee[j]) << k;
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(MujocoPlant, TheTaskErrorIsTheKinematicsOfTheLoggedJoints) {
  SinusoidParams sp;
  sp.offset = Vector{{0.0, -0.3, 0.0, -1.8, 0.0, 1.6, -0.8}};
  sp.amplitude = Vector::Constant(7, 0.2);
  sp.omega = Vector::Constant(7, 3.0);
  sp.phase = Vector::Zero(7);
  SimulationParams p;
  p.sample_time = 1e-3;
  p.duration = 0.3;
  Simulator sim;
  JointState x0(7);
  x0.q = sp.offset;
  ASSERT_FALSE(sim.configure(p, std::make_unique<MujocoPlant>(MujocoModel::load(kPanda)),
                             std::make_unique<SinusoidTrajectory>(sp), x0));
  PdParams g;
  g.kp = Vector::Constant(7, 400.0);
  g.kd = Vector::Constant(7, 40.0);
  g.gravity_compensation = true;
  PdController pd;
  ASSERT_FALSE(pd.configure(g, MujocoModel::load(kPanda)));
  auto kinematics = MujocoModel::load(kPanda);
  const RunResult r = sim.run(pd);
  ASSERT_EQ(r.log.data.rows(), p.samples());
  const Eigen::Index ex = r.log.data.cols() - 3;
  ASSERT_EQ(r.log.columns[static_cast<std::size_t>(ex)], "ee_err_x");
  double largest = 0.0;
  for (Eigen::Index k = 0; k < r.log.data.rows(); ++k) {
    Vector q(7), qd(7);
    for (Eigen::Index i = 0; i < 7; ++i) {
      q[i] = r.log.data(k, 1 + 4 * i);
      qd[i] = r.log.data(k, 2 + 4 * i);
    }
    const Eigen::Vector3d expected =
        kinematics->end_effector_position(qd) - kinematics->end_effector_position(q);
    for (Eigen::Index j = 0; j < 3; ++j) ASSERT_EQ(r.log.data(k, ex + j), expected[j]) << k;
    largest = std::max(largest, expected.norm());
  }
  EXPECT_GT(largest, 1e-4);  // the arm tracks with an error, so the check is not of zeros
}

}  // namespace
}  // namespace robosmc
