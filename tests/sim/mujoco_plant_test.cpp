// MujocoPlant takes mj_step as its parts (checks, mj_forward, the integrator) to read the end
// effector off the step's own kinematics: the same states as mj_step, bit for bit (the task
// error this gives: simulator_test.cpp).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "robosmc/model/coupling_scaled.hpp"
#include "robosmc/model/mujoco_model.hpp"
#include "robosmc/sim/plant.hpp"

namespace robosmc {
namespace {

const char* kPanda = ROBOSMC_SOURCE_DIR "/robots/panda_arm_torque.xml";

class NoInput final : public ExternalInput {
  void evaluate(double, const JointState&, Eigen::Ref<Vector>,
                Eigen::Ref<Vector>) const noexcept override {}
};

// the plant against mj_step on its own mjData of a copy of the same model, with the model's
// integrator set to `integrator`
void expect_mj_step_bit_for_bit(int integrator) {
  auto model = MujocoModel::load(kPanda);
  model->mj_model()->opt.integrator = integrator;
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
  double moved = 0.0;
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
    moved = std::max(moved, (plant.state().q - x0.q).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(moved, 0.01);  // the arm moved: the states compared are not all the initial one
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(MujocoPlant, ItsStepIsMjStepBitForBitAndItsEndEffectorTheModels) {
  ASSERT_EQ(MujocoModel::load(kPanda)->mj_model()->opt.integrator, mjINT_RK4);  // the file's
  expect_mj_step_bit_for_bit(mjINT_RK4);
  expect_mj_step_bit_for_bit(mjINT_EULER);
}

TEST(MujocoPlant, AnImplicitIntegratorStepsByMjStepAndLeavesTheEndEffectorToTheCaller) {
  auto model = MujocoModel::load(kPanda);
  model->mj_model()->opt.integrator = mjINT_IMPLICIT;  // no public mj_implicit in MuJoCo 2.2.2
  const MujocoPlant plant(std::move(model));
  EXPECT_FALSE(plant.end_effector_from_step());
}

// The plant type mujoco_rigid_body at inertial_coupling 1: the same model's rigid-body dynamics
// integrated by AnalyticPlant's dopri5 follows MuJoCo's RK4 at 0.1 ms (its own error ~ h^4) to
// 1e-7 rad over 0.4 s of a moving arm away from its joint limits (MuJoCo's limit constraints are
// the one force the rigid-body plant leaves out)
TEST(MujocoPlant, TheRigidBodyPlantAtFullCouplingFollowsMujoco) {
  auto model = MujocoModel::load(kPanda);
  MujocoPlant mujoco(MujocoModel::load(kPanda));
  AnalyticPlant rigid(std::make_unique<CouplingScaledModel>(std::move(model), 1.0));
  AnalyticIntegrator dopri5;
  dopri5.type = AnalyticIntegrator::Type::dopri5;
  ASSERT_FALSE(rigid.set_integrator(dopri5));
  ASSERT_FALSE(mujoco.set_timing(1e-3, 10));
  ASSERT_FALSE(rigid.set_timing(1e-3, 1));
  JointState x0(7);
  x0.q << 0.1, -0.3, 0.2, -1.6, 0.1, 1.5, -0.7;
  mujoco.reset(x0);
  rigid.reset(x0);
  const NoInput none;
  Vector tau(7);
  double moved = 0.0, apart = 0.0;
  for (int k = 0; k < 400; ++k) {
    for (int i = 0; i < 7; ++i) tau[i] = 8.0 * std::sin(0.01 * k * (i + 1));
    mujoco.advance(1e-3 * k, tau, none);
    rigid.advance(1e-3 * k, tau, none);
    apart = std::max(apart, (mujoco.state().q - rigid.state().q).cwiseAbs().maxCoeff());
    moved = std::max(moved, (rigid.state().q - x0.q).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(apart, 1e-7);
  EXPECT_GT(moved, 0.01);
}

}  // namespace
}  // namespace robosmc
