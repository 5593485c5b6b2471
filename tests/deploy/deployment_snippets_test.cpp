// docs/deployment.md's code, compiled and run: the adapter built in code and from a scenario, and
// the ros2_control ChainableController and the libfranka torque callback of docs/deployment/,
// against the framework stand-ins of framework_stand_ins.hpp (not the frameworks), which give the
// adapter's torques bit for bit; and the page shows exactly those files, so its code cannot drift
// from what compiles here.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/papers/registry.hpp"
#include "app/scenario/scenario.hpp"
#include "deploy/framework_stand_ins.hpp"
#include "robosmc/control/pd.hpp"
#include "robosmc/deploy/torque_adapter.hpp"
#include "robosmc/model/planar_arm.hpp"

// what a deployment supplies to the ros2_control wrapper: here a PD with gravity compensation
std::unique_ptr<robosmc::TorqueAdapter> make_robosmc_adapter(std::size_t joints) {
  const auto n = static_cast<Eigen::Index>(joints);
  auto pd = std::make_unique<robosmc::PdController>();
  robosmc::PdParams params = robosmc::PdParams::defaults(n);
  params.gravity_compensation = true;
  if (pd->configure(params, std::make_unique<robosmc::PlanarArm>(
                                robosmc::PlanarArmParams::uniform(n, 0.3, 1.0))))
    return nullptr;
  return std::make_unique<robosmc::TorqueAdapter>(std::move(pd), robosmc::Vector::Constant(n, 5.0));
}

#include "docs/deployment/adapter_from_code.hpp"
#include "docs/deployment/adapter_from_scenario.hpp"
#include "docs/deployment/franka_torque_callback.hpp"
#include "docs/deployment/ros2_control_controller.hpp"

namespace robosmc {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(DeploymentSnippets, TheDocsShowTheCompiledFilesVerbatim) {
  const std::string page = read_text(ROBOSMC_SOURCE_DIR "/docs/deployment.md");
  ASSERT_FALSE(page.empty());
  for (const char* file : {"adapter_from_code.hpp", "adapter_from_scenario.hpp",
                           "ros2_control_controller.hpp", "franka_torque_callback.hpp"}) {
    const std::string snippet =
        read_text(std::string(ROBOSMC_SOURCE_DIR "/docs/deployment/") + file);
    ASSERT_FALSE(snippet.empty()) << file;
    EXPECT_NE(page.find("```cpp\n" + snippet + "```\n"), std::string::npos)
        << "docs/deployment.md does not show docs/deployment/" << file << " as it is";
  }
}

TEST(DeploymentSnippets, TheAdaptersBuiltInCodeAndFromAScenario) {
  const auto pd = make_pd_adapter();
  EXPECT_EQ(pd->dof(), 7);
  EXPECT_EQ(pd->torque_limit()[4], 12.0);
  const auto ct = adapter_from_scenario(
      ROBOSMC_SOURCE_DIR "/scenarios/basics/planar2_pd_vs_computed_torque.yaml", "computed_torque");
  EXPECT_EQ(ct->controller().type(), "computed_torque");
  EXPECT_EQ(ct->torque_limit(), (Vector(2) << 60.0, 30.0).finished());
  // the model-based law runs after its scenario is gone: it owns its model
  std::array<double, 2> q{0.1, -0.2}, dq{}, q_d{0.11, -0.19}, tau{};
  ct->reset(q.data(), dq.data(), 0.0);
  EXPECT_EQ(ct->update(0.0, q.data(), dq.data(), q_d.data(), nullptr, nullptr, nullptr, tau.data()),
            Status::ok);
  EXPECT_TRUE(std::isfinite(tau[0]) && std::isfinite(tau[1]) && tau[0] != 0.0);
  EXPECT_THROW(adapter_from_scenario(ROBOSMC_SOURCE_DIR "/scenarios/basics/"
                                                        "planar2_pd_vs_computed_torque.yaml",
                                     "pdd"),
               app::ScenarioError);
}

TEST(DeploymentSnippets, Ros2ControlWrapperWritesTheAdaptersTorques) {
  constexpr std::size_t n = 3;
  RobosmcController controller;
  controller.node_->set_parameter("joints", rclcpp::Parameter({"joint_a", "joint_b", "joint_c"}));
  ASSERT_EQ(controller.on_init(), controller_interface::CallbackReturn::SUCCESS);
  ASSERT_EQ(controller.on_configure(rclcpp_lifecycle::State()),
            controller_interface::CallbackReturn::SUCCESS);
  const auto commands = controller.command_interface_configuration().names;
  const auto states = controller.state_interface_configuration().names;
  ASSERT_EQ(commands,
            (std::vector<std::string>{"joint_a/effort", "joint_b/effort", "joint_c/effort"}));
  ASSERT_EQ(states.size(), 2 * n);
  EXPECT_EQ(states[n], "joint_a/velocity");
  auto references = controller.export_reference_interfaces();
  ASSERT_EQ(references.size(), 2 * n);
  EXPECT_EQ(references[1].get_name(), "robosmc_controller/joint_b/position");

  // the controller manager's part: loan the hardware's values to the controller
  std::array<double, 2 * n> hardware_state{};
  std::array<double, n> hardware_effort{};
  for (std::size_t i = 0; i < 2 * n; ++i)
    controller.state_interfaces_.emplace_back(&hardware_state[i]);
  for (std::size_t i = 0; i < n; ++i)
    controller.command_interfaces_.emplace_back(&hardware_effort[i]);

  auto direct = make_robosmc_adapter(n);
  direct->reset(nullptr, nullptr, 0.0);
  for (int k = 0; k < 50; ++k) {
    const double t = 1e-3 * k;
    for (std::size_t i = 0; i < n; ++i) {
      hardware_state[i] = 0.2 * std::sin(t + static_cast<double>(i));
      hardware_state[n + i] = 0.2 * std::cos(t + static_cast<double>(i));
      *references[i].value_pointer() = 0.5 * std::sin(2.0 * t);  // upstream's q_d
      *references[n + i].value_pointer() = std::cos(2.0 * t);    // and q̇_d
    }
    if (k == 20) hardware_state[1] = std::nan("");  // a bad reading: the torque is held
    ASSERT_EQ(controller.update_reference_from_subscribers(),
              controller_interface::return_type::OK);
    ASSERT_EQ(controller.update_and_write_commands(rclcpp::Time(t), rclcpp::Duration(1e-3)),
              controller_interface::return_type::OK);
    std::array<double, n> q_d{}, qd_dot{}, tau{};
    for (std::size_t i = 0; i < n; ++i) {
      q_d[i] = *references[i].value_pointer();
      qd_dot[i] = *references[n + i].value_pointer();
    }
    direct->update(t, hardware_state.data(), hardware_state.data() + n, q_d.data(), qd_dot.data(),
                   nullptr, nullptr, tau.data());
    ASSERT_EQ(std::memcmp(hardware_effort.data(), tau.data(), sizeof tau), 0) << "cycle " << k;
    for (const double v : hardware_effort) ASSERT_TRUE(std::isfinite(v) && std::abs(v) <= 5.0);
  }
}

TEST(DeploymentSnippets, LibfrankaCallbackGivesTheAdaptersTorquesAndFinishes) {
  auto in_callback = make_robosmc_adapter(7);
  auto direct = make_robosmc_adapter(7);
  ConstantParams hold;
  hold.q = Vector::Constant(7, 0.3);
  const ConstantTrajectory reference(hold);
  in_callback->set_trajectory(&reference);
  direct->set_trajectory(&reference);
  in_callback->reset(nullptr, nullptr, 0.0);
  direct->reset(nullptr, nullptr, 0.0);
  auto callback = robosmc_torque_callback(*in_callback, 0.05);

  franka::RobotState state;
  double time = 0.0;
  bool finished = false;
  int calls = 0;
  for (; !finished && calls < 100; ++calls) {  // libfranka's loop: 0 ms first, then 1 ms each
    const franka::Duration period(calls == 0 ? 0 : 1);
    time += period.toSec();
    for (std::size_t i = 0; i < 7; ++i) {
      state.q[i] = 0.1 * std::sin(time + static_cast<double>(i));
      state.dq[i] = 0.1 * std::cos(time + static_cast<double>(i));
    }
    const franka::Torques torques = callback(state, period);
    std::array<double, 7> tau{};
    direct->update(time, state.q, state.dq, tau);
    ASSERT_EQ(std::memcmp(torques.tau_J.data(), tau.data(), sizeof tau), 0) << "call " << calls;
    finished = torques.motion_finished;
  }
  EXPECT_TRUE(finished);
  EXPECT_EQ(calls, 51);  // t = 0, 1 ms, ..., 50 ms: finished at the duration
}

}  // namespace
}  // namespace robosmc
