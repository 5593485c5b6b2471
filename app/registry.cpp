#include "app/registry.hpp"

#include <filesystem>

#include "robosmc/control/computed_torque.hpp"
#include "robosmc/control/pd.hpp"
#include "robosmc/control/zero_torque.hpp"
#include "robosmc/model/mujoco_model.hpp"
#include "robosmc/model/planar_arm.hpp"

namespace robosmc::app {
namespace {

template <typename T>
const T& find_type(const std::vector<T>& types, const YamlNode& node, const std::string& what) {
  const std::string name = node.string("type");
  for (const auto& t : types)
    if (t.type == name) return t;
  std::string known;
  for (const auto& t : types) known += (known.empty() ? "" : ", ") + t.type;
  node.fail("type", "unknown " + what + " '" + name + "' (known: " + known + ")");
}

std::string resolve(const std::string& file, const std::string& base_dir) {
  std::filesystem::path p(file);
  if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
  return p.lexically_normal().string();
}

// ---- plant builders ----------------------------------------------------------------------------

std::unique_ptr<RobotModel> planar_arm(const YamlNode& node, const std::string&) {
  PlanarArmParams p;
  p.lengths = node.list("lengths");
  const Eigen::Index n = p.lengths.size();
  p.masses = node.vector("masses", n);
  p.com = node.vector("com", n, Vector());
  p.inertia = node.vector("inertia", n, Vector());
  p.armature = node.vector("armature", n, Vector());
  p.gravity = node.number("gravity", p.gravity);
  if (node.has("gravity_direction")) {
    const Vector g = node.list("gravity_direction");
    if (g.size() != 2) node.fail("gravity_direction", "expected 2 numbers (x, y in the arm's plane)");
    p.gravity_direction = g;
  }
  node.accept("gravity_direction");
  p.viscous_friction = node.vector("viscous_friction", n, Vector());
  p.coulomb_friction = node.vector("coulomb_friction", n, Vector());
  p.q_min = node.vector("q_min", n, Vector());
  p.q_max = node.vector("q_max", n, Vector());
  p.torque_limit = node.vector("torque_limit", n, Vector());
  if (auto err = p.validate()) node.fail(*err);
  return std::make_unique<PlanarArm>(p);
}

std::unique_ptr<RobotModel> mujoco_model(const YamlNode& node, const std::string& base_dir) {
  MujocoModelOptions options;
  options.ee_site = node.string("ee_site", options.ee_site);
  options.ee_body = node.string("ee_body", options.ee_body);
  const std::string file = resolve(node.string("file"), base_dir);
  std::unique_ptr<MujocoModel> model;
  try {
    model = MujocoModel::load(file, options);
  } catch (const std::exception& e) {
    node.fail("file", e.what());
  }
  if (node.has("torque_limit")) {
    const Vector limit = node.vector("torque_limit", model->dof());
    if (auto err = require_positive("torque_limit", limit)) node.fail(*err);
    if (auto err = model->set_torque_limit(limit)) node.fail(*err);
  }
  node.accept("torque_limit");
  return model;
}

// ---- controller builders -----------------------------------------------------------------------

std::unique_ptr<Controller> configured(std::unique_ptr<Controller> c, MaybeError err,
                                       const YamlNode& node) {
  if (err) node.fail(*err);
  return c;
}

std::unique_ptr<Controller> zero_torque(const YamlNode& node, const ControllerContext& ctx) {
  auto c = std::make_unique<ZeroTorqueController>();
  auto err = c->configure(ctx.dof);
  return configured(std::move(c), err, node);
}

std::unique_ptr<Controller> pd(const YamlNode& node, const ControllerContext& ctx) {
  PdParams p;
  p.kp = node.vector("kp", ctx.dof, Vector::Constant(ctx.dof, 100.0));
  p.kd = node.vector("kd", ctx.dof, Vector::Constant(ctx.dof, 20.0));
  p.gravity_compensation = node.boolean("gravity_compensation", false);
  auto c = std::make_unique<PdController>();
  auto err = c->configure(p, p.gravity_compensation ? ctx.nominal_model() : nullptr);
  return configured(std::move(c), err, node);
}

std::unique_ptr<Controller> computed_torque(const YamlNode& node, const ControllerContext& ctx) {
  ComputedTorqueParams p;
  // default: ω = 20 rad/s, ζ = 1 on every joint
  p.kp = node.vector("kp", ctx.dof, Vector::Constant(ctx.dof, 400.0));
  p.kd = node.vector("kd", ctx.dof, Vector::Constant(ctx.dof, 40.0));
  auto c = std::make_unique<ComputedTorqueController>();
  auto err = c->configure(p, ctx.nominal_model());
  return configured(std::move(c), err, node);
}

}  // namespace

/// The baseline entries followed by each paper's, in a fixed order.
template <typename T>
std::vector<T> with_papers(std::vector<T> base, std::vector<T> RegistryPart::*member) {
  for (auto part : {wang2020_registry(), galicki2015_registry(), ferrara2015_registry()})
    for (auto& entry : part.*member) base.push_back(std::move(entry));
  return base;
}

const std::vector<PlantType>& plant_types() {
  static const std::vector<PlantType> types = with_papers<PlantType>(
      {
          {"planar_arm", "planar n-link revolute arm with uniform links (analytic, RK4)",
           planar_arm, false},
          {"mujoco", "any MJCF or URDF model, simulated by MuJoCo (file: path)", mujoco_model,
           true},
      },
      &RegistryPart::plants);
  return types;
}

const std::vector<Reproduction>& reproductions() {
  static const std::vector<Reproduction> papers =
      with_papers<Reproduction>({}, &RegistryPart::reproductions);
  return papers;
}

const PlantType& plant_type(const YamlNode& node) { return find_type(plant_types(), node, "plant"); }

std::unique_ptr<Plant> make_plant(const YamlNode& node, const std::string& base_dir) {
  const PlantType& type = plant_type(node);
  auto model = type.model(node, base_dir);
  if (type.mujoco) {
    std::unique_ptr<MujocoModel> mj(static_cast<MujocoModel*>(model.release()));
    return std::make_unique<MujocoPlant>(std::move(mj));
  }
  return std::make_unique<AnalyticPlant>(std::move(model));
}

const std::vector<TrajectoryType>& trajectory_types() {
  static const std::vector<TrajectoryType> types = {
      {"constant", "hold q"},
      {"cubic", "rest-to-rest cubic from q0 (default: the initial state) to q1"},
      {"quintic", "rest-to-rest quintic (zero velocity and acceleration at both ends)"},
      {"sinusoid", "offset + amplitude sin(omega t + phase) per joint"},
      {"via_points", "septic segments through points at times, continuous up to jerk"},
  };
  return types;
}

std::unique_ptr<Trajectory> make_trajectory(const YamlNode& node, const Vector& q0) {
  const std::string type = find_type(trajectory_types(), node, "trajectory").type;
  const Eigen::Index n = q0.size();
  try {
    if (type == "constant") {
      ConstantParams p;
      p.q = node.vector("q", n, q0);
      if (auto err = p.validate()) node.fail(*err);
      return std::make_unique<ConstantTrajectory>(p);
    }
    if (type == "cubic" || type == "quintic") {
      PointToPointParams p;
      p.q0 = node.vector("q0", n, q0);
      p.q1 = node.vector("q1", n);
      p.t0 = node.number("t0", 0.0);
      p.duration = node.number("duration");
      if (auto err = p.validate()) node.fail(*err);
      if (type == "cubic") return std::make_unique<CubicTrajectory>(p);
      return std::make_unique<QuinticTrajectory>(p);
    }
    if (type == "sinusoid") {
      SinusoidParams p;
      p.offset = node.vector("offset", n, Vector::Zero(n));
      p.amplitude = node.vector("amplitude", n);
      p.omega = node.vector("omega", n);
      p.phase = node.vector("phase", n, Vector::Zero(n));
      if (auto err = p.validate()) node.fail(*err);
      return std::make_unique<SinusoidTrajectory>(p);
    }
    // via points
    ViaPointParams p;
    const Vector times = node.list("times");
    p.times.assign(times.data(), times.data() + times.size());
    const auto points = node.rows("points", n);
    p.points = Matrix(n, static_cast<Eigen::Index>(points.size()));
    for (std::size_t k = 0; k < points.size(); ++k) p.points.col(static_cast<Eigen::Index>(k)) = points[k];
    if (node.has("velocities")) {
      const auto v = node.rows("velocities", n);
      p.velocities = Matrix(n, static_cast<Eigen::Index>(v.size()));
      for (std::size_t k = 0; k < v.size(); ++k) p.velocities.col(static_cast<Eigen::Index>(k)) = v[k];
    }
    node.accept("velocities");
    if (auto err = p.validate()) node.fail(*err);
    return std::make_unique<ViaPointTrajectory>(p);
  } catch (const std::invalid_argument& e) {
    node.fail(Error{e.what()});
  }
}

const std::vector<ControllerType>& controller_types() {
  static const std::vector<ControllerType> types = with_papers<ControllerType>(
      {
          {"zero_torque", "tau = 0 (for validating a plant model)", zero_torque},
          {"pd", "joint PD, optional gravity compensation from the nominal model", pd},
          {"computed_torque", "inverse dynamics of the nominal model with PD on the acceleration",
           computed_torque},
      },
      &RegistryPart::controllers);
  return types;
}

std::unique_ptr<Controller> make_controller(const YamlNode& node, const ControllerContext& context) {
  const ControllerType& type = find_type(controller_types(), node, "controller");
  node.accept("name");
  node.accept("model");  // read by the scenario loader for the nominal model
  auto controller = type.make(node, context);
  node.reject_unknown_keys();
  return controller;
}

}  // namespace robosmc::app
