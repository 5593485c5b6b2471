#include "app/bench/update_cases.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "app/bench/sim_loops.hpp"
#include "app/papers/catalog.hpp"
#include "app/scenario/bundled_data.hpp"

namespace robosmc::app::bench_cases {

std::string panda_file() {
  return bundled_path("robots/panda_arm_torque.xml");
}

std::vector<UpdateCase> update_cases() {
  const std::string panda = "{type: mujoco, file: '" + panda_file() + "'}";
  return {
      {"ffotsmc_spo", "defaults", "siso_axis", "{type: siso_axis}", 1e-3, ""},
      {"ffotsmc_spo", "memory: window (50 terms, the default)", "panda (7)", panda, 2e-3,
       "{memory: window, window_terms: 50}"},
      {"ffotsmc_spo", "memory: fast (SOE)", "panda (7)", panda, 2e-3, "{memory: fast}"},
      {"galicki_tsm", "defaults", "edda (2)", "{type: edda}", 1e-4, ""},
      {"first_order_smc", "defaults", "edda (2)", "{type: edda}", 1e-4, ""},
      {"inner_loop_pd", "defaults", "comau_smart3 (3)", "{type: comau_smart3}", 1e-3, ""},
      {"ssosm", "defaults", "comau_smart3 (3)", "{type: comau_smart3}", 1e-3, ""},
      {"issosm", "defaults", "comau_smart3 (3)", "{type: comau_smart3}", 1e-3, ""},
      {"pd", "gravity_compensation: true", "panda (7)", panda, 1e-3,
       "{gravity_compensation: true}"},
      {"computed_torque", "defaults", "panda (7)", panda, 1e-3, ""},
      {"super_twisting", "discretization: explicit", "panda (7)", panda, 1e-3,
       "{discretization: explicit}"},
      {"super_twisting", "discretization: implicit (the default)", "panda (7)", panda, 1e-3, ""},
      {"adaptive_super_twisting", "defaults", "panda (7)", panda, 1e-3, ""},
      {"boundary_layer_smc", "discretization: implicit (box QP)", "panda (7)", panda, 1e-3,
       "{discretization: implicit}"},
      {"adaptive_smc", "discretization: implicit (box QP)", "panda (7)", panda, 1e-3,
       "{discretization: implicit}"},
  };
}

std::unique_ptr<Controller> make_controller(const UpdateCase& c) {
  const YamlNode plant_node(YAML::Load(c.plant_yaml), "plant", "bench");
  const PlantType& plant = registry().plant_type(plant_node);
  const Eigen::Index n = plant.model(plant_node, "")->dof();
  YAML::Node node = c.keys.empty() ? YAML::Node(YAML::NodeType::Map) : YAML::Load(c.keys);
  node["type"] = c.type;
  ControllerContext ctx{n, c.sample_time, [&] { return plant.model(plant_node, ""); }};
  return registry().make_controller(YamlNode(node, "controller", "bench"), ctx);
}

Vector start_position(Eigen::Index dof) {
  return dof == 7 ? bench::panda_home() : Vector(Vector::Zero(dof));
}

void UpdateInput::set(const Vector& q0, double h, int k, double error) {
  t = h * (k + 1);
  for (Eigen::Index i = 0; i < q0.size(); ++i) {
    const double phase = t + 0.5 * static_cast<double>(i);
    r.q[i] = q0[i] + 0.2 * std::sin(phase);
    r.qdot[i] = 0.2 * std::cos(phase);
    r.qddot[i] = -0.2 * std::sin(phase);
    r.qdddot[i] = -0.2 * std::cos(phase);
    x.q[i] = r.q[i] + error + 0.01 * std::sin(3.0 * t);
    x.qdot[i] = r.qdot[i] + 0.03 * std::cos(3.0 * t);
  }
}

}  // namespace robosmc::app::bench_cases
