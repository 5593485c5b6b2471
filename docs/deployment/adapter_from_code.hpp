// A PD on 7 joints within the Panda's torque limits, built in code.
inline std::unique_ptr<robosmc::TorqueAdapter> make_pd_adapter() {
  auto pd = std::make_unique<robosmc::PdController>();
  if (auto err = pd->configure(robosmc::PdParams::defaults(7)))
    throw std::invalid_argument(err->message);
  const robosmc::Vector torque_limit =
      (robosmc::Vector(7) << 87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0).finished();  // N·m
  return std::make_unique<robosmc::TorqueAdapter>(std::move(pd), torque_limit);
}
