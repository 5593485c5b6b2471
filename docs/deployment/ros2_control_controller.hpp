// A robosmc controller as a ros2_control ChainableController: joint position and velocity state
// interfaces in, effort command interfaces out; q_d and q̇_d per joint arrive through the exported
// reference interfaces, written by the controller ahead of it in the chain.
class RobosmcController : public controller_interface::ChainableControllerInterface {
 public:
  controller_interface::CallbackReturn on_init() override {
    return controller_interface::CallbackReturn::SUCCESS;
  }

  controller_interface::InterfaceConfiguration command_interface_configuration() const override {
    return {controller_interface::interface_configuration_type::INDIVIDUAL,
            names(hardware_interface::HW_IF_EFFORT)};
  }
  controller_interface::InterfaceConfiguration state_interface_configuration() const override {
    auto all = names(hardware_interface::HW_IF_POSITION);  // positions first, then velocities
    for (auto& name : names(hardware_interface::HW_IF_VELOCITY)) all.push_back(name);
    return {controller_interface::interface_configuration_type::INDIVIDUAL, all};
  }

  // not real-time: the adapter, its controller and every buffer are built here
  controller_interface::CallbackReturn on_configure(const rclcpp_lifecycle::State&) override {
    joints_ = get_node()->get_parameter("joints").as_string_array();
    adapter_ = make_robosmc_adapter(joints_.size());  // yours: see "Building the adapter"
    if (!adapter_ || adapter_->dof() != static_cast<Eigen::Index>(joints_.size()))
      return controller_interface::CallbackReturn::ERROR;
    q_.assign(joints_.size(), 0.0);
    qdot_.assign(joints_.size(), 0.0);
    tau_.assign(joints_.size(), 0.0);
    reference_interfaces_.assign(2 * joints_.size(), 0.0);  // q_d, then q̇_d
    return controller_interface::CallbackReturn::SUCCESS;
  }

  // real-time: copy the state interfaces out, one adapter cycle, copy the torques in
  controller_interface::return_type update_and_write_commands(
      const rclcpp::Time& time, const rclcpp::Duration& /*period*/) override {
    const std::size_t n = joints_.size();
    for (std::size_t i = 0; i < n; ++i) {
      q_[i] = state_interfaces_[i].get_value();
      qdot_[i] = state_interfaces_[n + i].get_value();
    }
    const double* q_d = reference_interfaces_.data();
    adapter_->update(time.seconds(), q_.data(), qdot_.data(), q_d, q_d + n, nullptr, nullptr,
                     tau_.data());  // a non-finite input holds the last torque
    for (std::size_t i = 0; i < n; ++i) command_interfaces_[i].set_value(tau_[i]);
    return controller_interface::return_type::OK;
  }
  controller_interface::return_type update_reference_from_subscribers() override {
    return controller_interface::return_type::OK;  // chained: the references are written to us
  }

 protected:
  std::vector<hardware_interface::CommandInterface> on_export_reference_interfaces() override {
    std::vector<hardware_interface::CommandInterface> exported;
    const std::size_t n = joints_.size();
    for (std::size_t i = 0; i < n; ++i)
      exported.emplace_back(get_node()->get_name(), joints_[i] + "/position",
                            &reference_interfaces_[i]);
    for (std::size_t i = 0; i < n; ++i)
      exported.emplace_back(get_node()->get_name(), joints_[i] + "/velocity",
                            &reference_interfaces_[n + i]);
    return exported;
  }

 private:
  std::vector<std::string> names(const std::string& interface) const {
    std::vector<std::string> all;
    for (const auto& joint : joints_) all.push_back(joint + "/" + interface);
    return all;
  }

  std::vector<std::string> joints_;
  std::unique_ptr<robosmc::TorqueAdapter> adapter_;
  std::vector<double> q_, qdot_, tau_;
};
