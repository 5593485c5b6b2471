// The controller `name` of a scenario file, built as `robosmc run` builds it (a model-based one
// gets the plant's model), within the plant's torque limits. Throws ScenarioError on a bad file.
inline std::unique_ptr<robosmc::TorqueAdapter> adapter_from_scenario(const std::string& path,
                                                                     const std::string& name) {
  robosmc::app::Scenario sc =
      robosmc::app::load_scenario(path, robosmc::app::registry(), {{}, {name}});
  const robosmc::Vector limit = sc.simulator.plant().model().torque_limit();
  return std::make_unique<robosmc::TorqueAdapter>(std::move(sc.controllers.front().controller),
                                                  limit);
}
