#include "app/scenario/registry.hpp"

#include "app/scenario/keys.hpp"
#include "app/scenario/payload_keys.hpp"
#include "app/scenario/smc_baselines.hpp"

#include <filesystem>

#include "robosmc/control/computed_torque.hpp"
#include "robosmc/control/pd.hpp"
#include "robosmc/control/switching.hpp"
#include "robosmc/control/zero_torque.hpp"
#include "robosmc/model/coupling_scaled.hpp"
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

const std::vector<Key<PlanarArmParams>>& planar_arm_keys() {
  using P = PlanarArmParams;
  static const std::vector<Key<P>> keys = {
      required(
          Key<P>{"lengths",
                 "m",
                 "> 0; one per link, sets the dof",
                 [](const YamlNode& node, P& p, Eigen::Index) { p.lengths = node.list("lengths"); },
                 {}}),
      required(joint_key("masses", &P::masses, "kg", "> 0")),
      joint_key("com", &P::com, "m", ">= 0, joint to centre of mass", "half the length"),
      joint_key("inertia", &P::inertia, "kg m^2", ">= 0, about the centre of mass", "m l^2/12"),
      joint_key("armature", &P::armature, "kg m^2", ">= 0, added to M_ii", "0"),
      number_key("gravity", &P::gravity, "m/s^2", ">= 0"),
      Key<P>{"gravity_direction", "-", "2 numbers (x, y in the arm's plane), normalised",
             [](const YamlNode& node, P& p, Eigen::Index) {
               if (node.has("gravity_direction")) {
                 const Vector g = node.list("gravity_direction");
                 if (g.size() != 2)
                   node.fail("gravity_direction", "expected 2 numbers (x, y in the arm's plane)");
                 p.gravity_direction = g;
               }
               node.accept("gravity_direction");
             },
             [](const P& p) { return key_text(Vector(p.gravity_direction), ""); }},
      joint_key("viscous_friction", &P::viscous_friction, "N m s/rad", ">= 0", "0"),
      joint_key("coulomb_friction", &P::coulomb_friction, "N m", ">= 0", "0"),
      joint_key("q_min", &P::q_min, "rad", "< q_max; given with q_max", "none (-inf)"),
      joint_key("q_max", &P::q_max, "rad", "> q_min; given with q_min", "none (+inf)"),
      joint_key("torque_limit", &P::torque_limit, "N m", "> 0", ".inf"),
      payload_mass_key(&P::payload),
      payload_offset_key(&P::payload, PayloadFrame::planar),
      payload_inertia_key(&P::payload, PayloadFrame::planar),
  };
  return keys;
}

std::unique_ptr<RobotModel> planar_arm(const YamlNode& node, const std::string&) {
  PlanarArmParams p;
  p.masses = Vector();  // required, like the lengths
  const Eigen::Index n = node.list("lengths").size();
  read_keys(node, planar_arm_keys(), p, n);
  if (auto err = p.validate()) node.fail(*err);
  return std::make_unique<PlanarArm>(p);
}

// the keys of a `mujoco` plant; torque_limit is read after the others, once the model's dof is
// known
struct MujocoPlantKeys {
  std::string file;
  MujocoModelOptions options;
  Vector torque_limit;
  Payload payload;  ///< attached after loading, so that its errors name its key
};

const std::vector<Key<MujocoPlantKeys>>& mujoco_keys() {
  using P = MujocoPlantKeys;
  static const std::vector<Key<P>> keys = {
      required(string_key("file", &P::file, "an MJCF or URDF file, relative to the scenario's")),
      Key<P>{"ee_site", "", "the site whose position is the end effector",
             [](const YamlNode& node, P& p, Eigen::Index) {
               p.options.ee_site = node.string("ee_site", p.options.ee_site);
             },
             [](const P& p) { return p.options.ee_site; }},
      Key<P>{"ee_body", "", "the body whose origin is the end effector when there is no ee_site",
             [](const YamlNode& node, P& p, Eigen::Index) {
               p.options.ee_body = node.string("ee_body", p.options.ee_body);
             },
             [](const P& p) { return p.options.ee_body.empty() ? "none" : p.options.ee_body; }},
      joint_key("torque_limit", &P::torque_limit, "N m", "> 0", "the model's actuator limits"),
      payload_mass_key(&P::payload),
      payload_offset_key(&P::payload, PayloadFrame::mujoco),
      payload_inertia_key(&P::payload, PayloadFrame::mujoco),
  };
  return keys;
}

std::unique_ptr<RobotModel> mujoco_model(const YamlNode& node, const std::string& base_dir) {
  MujocoPlantKeys k;
  const Key<MujocoPlantKeys>* torque_limit = nullptr;
  for (const auto& key : mujoco_keys()) {
    if (key.name == "torque_limit")
      torque_limit = &key;
    else
      key.read(node, k, 0);
  }
  if (auto err = k.payload.validate()) node.fail(*err);
  const std::string file = resolve(k.file, base_dir);
  std::unique_ptr<MujocoModel> model;
  try {
    model = MujocoModel::load(file, k.options);
  } catch (const std::exception& e) {
    node.fail("file", e.what());
  }
  torque_limit->read(node, k, model->dof());
  if (k.torque_limit.size() > 0) {
    if (auto err = require_positive("torque_limit", k.torque_limit)) node.fail(*err);
    if (auto err = model->set_torque_limit(k.torque_limit)) node.fail(*err);
  }
  if (auto err = model->attach_payload(k.payload)) node.fail(*err);
  return model;
}

// `mujoco_rigid_body`: the same model, integrated by AnalyticPlant, with its inertial coupling
// scaled (model/coupling_scaled.hpp)
struct RigidBodyKeys {
  double inertial_coupling = 1.0;
};

const Key<RigidBodyKeys>& inertial_coupling_key() {
  static const Key<RigidBodyKeys> key =
      number_key("inertial_coupling", &RigidBodyKeys::inertial_coupling, "",
                 "in [0, 1]; scales M(q)'s off-diagonal terms (1: the model's M)");
  return key;
}

std::unique_ptr<RobotModel> mujoco_rigid_body(const YamlNode& node, const std::string& base_dir) {
  RigidBodyKeys k;
  inertial_coupling_key().read(node, k, 0);
  if (auto err = CouplingScaledModel::validate_coupling(k.inertial_coupling))
    node.fail("inertial_coupling", err->message);
  return std::make_unique<CouplingScaledModel>(mujoco_model(node, base_dir), k.inertial_coupling);
}

std::vector<KeyDoc> mujoco_rigid_body_docs() {
  std::vector<KeyDoc> docs = describe_keys(mujoco_keys(), MujocoPlantKeys{});
  const std::vector<Key<RigidBodyKeys>> own = {inertial_coupling_key()};
  for (KeyDoc& d : describe_keys(own, RigidBodyKeys{})) docs.push_back(std::move(d));
  return docs;
}

// ---- controller builders -----------------------------------------------------------------------

std::unique_ptr<Controller> configured(std::unique_ptr<Controller> c, MaybeError err,
                                       const YamlNode& node) {
  if (err) node.fail(*err);
  return c;
}

// `type: switch`: one controller, then another from `at` on (control/switching.hpp)
std::unique_ptr<Controller> switching(const YamlNode& node, const ControllerContext& ctx) {
  for (const char* key : {"first", "then"})
    if (!node.has(key)) node.fail(key, std::string("missing key '") + key + "' (a controller)");
  auto first = ctx.make_nested(node.child("first"));
  auto then = ctx.make_nested(node.child("then"));
  SwitchingParams p;
  p.at = node.number("at");
  p.blend_time = node.number("blend_time", p.blend_time);
  p.sample_time = ctx.sample_time;
  auto c = std::make_unique<SwitchingController>();
  auto err = c->configure(std::move(first), std::move(then), p);
  return configured(std::move(c), err, node);
}

std::vector<KeyDoc> switching_docs() {
  return {{"first", "required", "", "a controller node (type and its keys; no name, no model)"},
          {"then", "required", "", "a controller node, running from `at` on"},
          {"at", "required", "s", "the switch time, not NaN (.inf: never)"},
          {"blend_time", "0.1", "s", ">= 0, the blend from the running command (0: none)"}};
}

std::unique_ptr<Controller> zero_torque(const YamlNode& node, const ControllerContext& ctx) {
  auto c = std::make_unique<ZeroTorqueController>();
  auto err = c->configure(ctx.dof);
  return configured(std::move(c), err, node);
}

const std::vector<Key<PdParams>>& pd_keys() {
  static const std::vector<Key<PdParams>> keys = {
      joint_key("kp", &PdParams::kp, "N m/rad", "> 0"),
      joint_key("kd", &PdParams::kd, "N m s/rad", ">= 0"),
      bool_key("gravity_compensation", &PdParams::gravity_compensation,
               "add g(q) of the nominal model"),
  };
  return keys;
}

std::unique_ptr<Controller> pd(const YamlNode& node, const ControllerContext& ctx) {
  PdParams p = PdParams::defaults(ctx.dof);
  read_keys(node, pd_keys(), p, ctx.dof);
  auto c = std::make_unique<PdController>();
  auto err = c->configure(p, p.gravity_compensation ? ctx.nominal_model() : nullptr);
  return configured(std::move(c), err, node);
}

const std::vector<Key<ComputedTorqueParams>>& computed_torque_keys() {
  static const std::vector<Key<ComputedTorqueParams>> keys = {
      joint_key("kp", &ComputedTorqueParams::kp, "1/s^2", "> 0"),
      joint_key("kd", &ComputedTorqueParams::kd, "1/s", ">= 0"),
  };
  return keys;
}

std::unique_ptr<Controller> computed_torque(const YamlNode& node, const ControllerContext& ctx) {
  ComputedTorqueParams p = ComputedTorqueParams::defaults(ctx.dof);
  read_keys(node, computed_torque_keys(), p, ctx.dof);
  auto c = std::make_unique<ComputedTorqueController>();
  auto err = c->configure(p, ctx.nominal_model());
  return configured(std::move(c), err, node);
}

}  // namespace

Registry Registry::builtin() {
  Registry r;
  r.add(PlantType{"planar_arm", "planar n-link revolute arm with uniform links (analytic, RK4)",
                  planar_arm, false,
                  [] { return describe_keys(planar_arm_keys(), PlanarArmParams{}); }});
  r.add(PlantType{"mujoco", "any MJCF or URDF model, simulated by MuJoCo (file: path)",
                  mujoco_model, true,
                  [] { return describe_keys(mujoco_keys(), MujocoPlantKeys{}); }});
  r.add(PlantType{"mujoco_rigid_body",
                  "an MJCF or URDF model's rigid-body dynamics (M(q) with armature, C q_dot + g, "
                  "damping) integrated by robosmc (dopri5, no contacts or joint-limit "
                  "constraints), its inertial coupling scalable",
                  mujoco_rigid_body, false, mujoco_rigid_body_docs});
  r.add(ControllerType{"zero_torque", "tau = 0 (for validating a plant model)", zero_torque,
                       [] { return std::vector<KeyDoc>{}; }});
  r.add(ControllerType{"pd", "joint PD, optional gravity compensation from the nominal model", pd,
                       [] { return describe_keys(pd_keys(), PdParams::defaults(1)); },
                       {{"kp"}, {"kd"}}});
  r.add(ControllerType{
      "computed_torque", "inverse dynamics of the nominal model with PD on the acceleration",
      computed_torque,
      [] { return describe_keys(computed_torque_keys(), ComputedTorqueParams::defaults(1)); },
      {{"kp"}, {"kd"}}});
  register_smc_baselines(r);
  r.add(ControllerType{"switch",
                       "one controller, then another taking over without a jump in torque "
                       "(a homing PD, then a sliding-mode law)",
                       switching, switching_docs});
  return r;
}

const PlantType& Registry::plant_type(const YamlNode& node) const {
  return find_type(plants_, node, "plant");
}

std::unique_ptr<Plant> Registry::make_plant(const YamlNode& node,
                                            const std::string& base_dir) const {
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
      {"multisine", "offset + a sum of sines per joint (amplitude, omega, phase: a row per sine)"},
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
    if (type == "multisine") {
      // each of amplitude, omega, phase a list of rows, one row (a value per joint) per sine
      auto sines = [&node, n](const char* key, const Matrix* fallback) {
        if (fallback && !node.has(key)) return *fallback;
        const auto rows = node.rows(key, n);
        Matrix m(n, static_cast<Eigen::Index>(rows.size()));
        for (std::size_t k = 0; k < rows.size(); ++k) m.col(Eigen::Index(k)) = rows[k];
        return m;
      };
      MultisineParams p;
      p.offset = node.vector("offset", n, Vector::Zero(n));
      p.amplitude = sines("amplitude", nullptr);
      p.omega = sines("omega", nullptr);
      const Matrix zero = Matrix::Zero(n, p.amplitude.cols());
      p.phase = sines("phase", &zero);
      node.accept("phase");
      if (auto err = p.validate()) node.fail(*err);
      return std::make_unique<MultisineTrajectory>(p);
    }
    // via points
    ViaPointParams p;
    const Vector times = node.list("times");
    p.times.assign(times.data(), times.data() + times.size());
    const auto points = node.rows("points", n);
    p.points = Matrix(n, static_cast<Eigen::Index>(points.size()));
    for (std::size_t k = 0; k < points.size(); ++k)
      p.points.col(static_cast<Eigen::Index>(k)) = points[k];
    if (node.has("velocities")) {
      const auto v = node.rows("velocities", n);
      p.velocities = Matrix(n, static_cast<Eigen::Index>(v.size()));
      for (std::size_t k = 0; k < v.size(); ++k)
        p.velocities.col(static_cast<Eigen::Index>(k)) = v[k];
    }
    node.accept("velocities");
    if (auto err = p.validate()) node.fail(*err);
    return std::make_unique<ViaPointTrajectory>(p);
  } catch (const std::invalid_argument& e) {
    node.fail(Error{e.what()});
  }
}

std::unique_ptr<Controller> Registry::make_controller(const YamlNode& node,
                                                      const ControllerContext& context) const {
  const ControllerType& type = find_type(controllers_, node, "controller");
  node.accept("name");
  node.accept("model");  // read by the scenario loader for the nominal model
  ControllerContext ctx = context;
  ctx.make_nested = [this, context](const YamlNode& nested) {
    // the nominal model is the enclosing entry's; a name would name nothing
    for (const char* key : {"name", "model"})
      if (nested.has(key))
        nested.fail(key, std::string("not in a nested controller (give the ") + key +
                             " on the enclosing entry)");
    return make_controller(nested, context);
  };
  auto controller = type.make(node, ctx);
  node.reject_unknown_keys();
  return controller;
}

}  // namespace robosmc::app
