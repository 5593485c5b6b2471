#include "app/scenario/scenario.hpp"

#include <openssl/evp.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "app/scenario/limits.hpp"

namespace robosmc::app {
namespace {

constexpr long kMaxInt = std::numeric_limits<int>::max();

/// The scenario's `limits:` (limits.hpp), each a whole number >= 1.
Limits limits(const YamlNode& root) {
  Limits l;
  if (root.has("limits")) {
    const YamlNode node = root.child("limits");
    constexpr long most = 1'000'000'000'000'000;  // what integer() reads exactly
    l.max_samples = node.integer("max_samples", l.max_samples, 1, most);
    l.max_steps = node.integer("max_steps", l.max_steps, 1, most);
    l.max_delay = node.integer("max_delay", l.max_delay, 1, most);
    l.max_log_values = node.integer("max_log_values", l.max_log_values, 1, most);
    node.reject_unknown_keys();
  }
  root.accept("limits");
  return l;
}

/// The sizes known before the plant and the controllers are built: samples (when the sample time
/// and the duration are valid; validate() says what is wrong with them otherwise) and delays.
void check_sizes(const YamlNode& root, const SimulationParams& sim, const Limits& l) {
  const double samples = std::round(sim.duration / sim.sample_time);  // as samples() counts
  if (sim.sample_time > 0.0 && std::isfinite(sim.duration) &&
      samples > static_cast<double>(l.max_samples))
    root.fail("duration", "duration " + format_number(sim.duration) + " s / sample_time " +
                              format_number(sim.sample_time) + " s = " + format_number(samples) +
                              " samples per run, " + over_the_limit(l.max_samples, "max_samples"));
  if (sim.actuation_delay > l.max_delay)
    root.fail("actuation_delay", std::to_string(sim.actuation_delay) + " samples, " +
                                     over_the_limit(l.max_delay, "max_delay"));
  if (sim.sensors.delay > l.max_delay)
    root.child("sensors").fail("delay", std::to_string(sim.sensors.delay) + " samples, " +
                                            over_the_limit(l.max_delay, "max_delay"));
}

// `integrator:` (docs/scenarios.md "Integrator"): how an analytic plant integrates between
// samples; a MuJoCo plant steps with its model file's integrator and takes no such key
void integrator(const YamlNode& root, Plant& plant) {
  auto* analytic = dynamic_cast<AnalyticPlant*>(&plant);
  AnalyticIntegrator settings;  // default: dopri5 at 1e-10
  settings.type = AnalyticIntegrator::Type::dopri5;
  if (root.has("integrator")) {
    if (!analytic)
      root.fail("integrator", "a MuJoCo plant steps with its model file's integrator (set it "
                              "there, and its step with substeps); remove this key");
    const YamlNode node = root.child("integrator");
    settings.type = node.enumeration("type", AnalyticIntegrator::Type::dopri5,
                                     {{"dopri5", AnalyticIntegrator::Type::dopri5},
                                      {"rk4", AnalyticIntegrator::Type::rk4}});
    settings.tolerance = node.number("tolerance", settings.tolerance);
    if (settings.type == AnalyticIntegrator::Type::rk4 && node.has("tolerance"))
      node.fail("tolerance", "rk4 takes no tolerance (its step is h / substeps)");
    if (auto err = settings.validate()) node.fail("tolerance", err->message);
    node.reject_unknown_keys();
  }
  root.accept("integrator");
  if (analytic) (void)analytic->set_integrator(settings);  // validated above
}

/// The sizes known once it is built: integrator steps and each controller's log.
void check_run_sizes(const YamlNode& root, const Scenario& sc, const Limits& l) {
  const Simulator& sim = sc.simulator;
  const long samples = static_cast<long>(sim.params().samples());
  const long substeps = sim.substeps();
  if (samples > l.max_steps / substeps)
    root.fail(root.has("substeps") ? "substeps" : "duration",
              std::to_string(samples) + " samples × " + std::to_string(substeps) +
                  " substeps = " + format_number(double(samples) * double(substeps)) +
                  " integrator steps per run, " + over_the_limit(l.max_steps, "max_steps"));
  for (const auto& [name, controller] : sc.controllers) {
    const long columns = static_cast<long>(sim.log_columns(*controller).size());
    if (samples > l.max_log_values / columns)
      root.fail("duration", "controller '" + name + "': " + std::to_string(samples) +
                                " samples × " + std::to_string(columns) + " log columns = " +
                                format_number(double(samples) * double(columns)) +
                                " logged values per run, " +
                                over_the_limit(l.max_log_values, "max_log_values"));
  }
}

PerturbationParams perturbation(const YamlNode& node, Eigen::Index n) {
  PerturbationParams p;
  std::vector<std::pair<std::string_view, PerturbationKind>> kinds;
  for (auto k : {PerturbationKind::constant, PerturbationKind::sinusoid, PerturbationKind::uniform,
                 PerturbationKind::gaussian, PerturbationKind::spring_damper})
    kinds.emplace_back(to_string(k), k);
  (void)node.string("kind");  // required
  p.kind = node.enumeration("kind", p.kind, kinds);
  p.amplitude = node.vector("amplitude", n, Vector());
  p.frequency = node.vector("frequency", n, Vector());
  p.phase = node.vector("phase", n, Vector());
  p.stiffness = node.vector("stiffness", n, Vector());
  p.damping = node.vector("damping", n, Vector());
  p.bandwidth = node.number("bandwidth", p.bandwidth);
  p.start_time = node.number("start_time", p.start_time);
  p.end_time = node.number("end_time", p.end_time);
  if (auto err = p.validate(n)) node.fail(*err);
  node.reject_unknown_keys();
  return p;
}

/// A number that may also be spelt as YAML's special values: .nan, .NaN, .NAN and .inf, .Inf,
/// .INF with an optional sign; else what YamlNode::number reads (e.g. 1e30). Only for a key where
/// a non-finite number is a meaningful value.
double special_number(const YamlNode& node, const std::string& key, double fallback) {
  if (node.has(key) && node.raw()[key].IsScalar()) {
    std::string s = node.raw()[key].Scalar();
    if (s == ".nan" || s == ".NaN" || s == ".NAN") {
      node.accept(key);
      return std::numeric_limits<double>::quiet_NaN();
    }
    const double sign = !s.empty() && s[0] == '-' ? -1.0 : 1.0;
    if (!s.empty() && (s[0] == '-' || s[0] == '+')) s.erase(0, 1);
    if (s == ".inf" || s == ".Inf" || s == ".INF") {
      node.accept(key);
      return sign * std::numeric_limits<double>::infinity();
    }
  }
  return node.number(key, fallback);
}

/// One element of `faults:` (sim/faults.hpp has the semantics).
FaultParams fault(const YamlNode& node, Eigen::Index n) {
  FaultParams f;
  std::vector<std::pair<std::string_view, FaultKind>> kinds;
  for (FaultKind k : kFaultKinds) kinds.emplace_back(to_string(k), k);
  (void)node.string("kind");  // required
  f.kind = node.enumeration("kind", f.kind, kinds);
  if (node.has("joints")) {
    const Vector joints = node.list("joints");
    for (Eigen::Index i = 0; i < joints.size(); ++i) {
      if (joints[i] != std::floor(joints[i]) || std::abs(joints[i]) > 1e6)
        node.fail("joints",
                  "expected joint numbers (whole numbers from 1), got " + format_number(joints[i]));
      f.joints.push_back(static_cast<int>(joints[i]));
    }
  }
  node.accept("joints");
  f.start = node.number("start", f.start);
  f.duration = node.number("duration", f.duration);
  f.probability = node.number("probability", f.probability);
  f.value = special_number(node, "value", f.value);
  f.fraction = node.number("fraction", f.fraction);
  if (auto err = f.validate(n)) node.fail(*err);
  node.reject_unknown_keys();
  return f;
}

SensorParams sensors(const YamlNode& node, Eigen::Index n) {
  SensorParams s;
  s.position_noise_std = node.vector("position_noise_std", n, Vector());
  s.position_noise_bound = node.vector("position_noise_bound", n, Vector());
  s.velocity_noise_std = node.vector("velocity_noise_std", n, Vector());
  s.velocity_noise_bound = node.vector("velocity_noise_bound", n, Vector());
  s.position_quantum = node.number("position_quantum", s.position_quantum);
  s.velocity_quantum = node.number("velocity_quantum", s.velocity_quantum);
  s.velocity = node.enumeration("velocity", s.velocity,
                                {{"state", VelocitySource::state},
                                 {"backward_difference", VelocitySource::backward_difference}});
  s.delay = static_cast<int>(node.integer("delay", s.delay, 0, kMaxInt));
  if (auto err = s.validate(n)) node.fail(*err);
  node.reject_unknown_keys();
  return s;
}

// `guards:` (docs/scenarios.md): the controllers' lateness factor and plausibility bounds
InputGuards input_guards(const YamlNode& node, Eigen::Index n, const RobotModel& model) {
  InputGuards g;
  g.late_factor = node.number("late_factor", g.late_factor);
  if (node.has("joint_limit_margin")) {  // the plant's joint range, widened by a margin
    const double margin = node.number("joint_limit_margin");
    if (!(margin >= 0.0)) node.fail("joint_limit_margin", "expected a number >= 0 [rad]");
    g.q_min = model.q_min().array() - margin;
    g.q_max = model.q_max().array() + margin;
  }
  g.q_min = node.vector("q_min", n, g.q_min);
  g.q_max = node.vector("q_max", n, g.q_max);
  g.qdot_max = node.vector("qdot_max", n, Vector());
  if (auto err = g.validate(n)) node.fail(*err);
  node.reject_unknown_keys();
  return g;
}

std::vector<FigureGroup> figure_groups(const YamlNode& root, const std::set<std::string>& names,
                                       double duration) {
  std::vector<FigureGroup> groups;
  std::set<std::string> seen;
  for (const YamlNode& g : root.sequence("figures", false)) {
    FigureGroup group;
    group.name = g.string("name");
    if (group.name.empty() ||
        group.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
      g.fail("name",
             "'" + group.name + "' must be lower-case letters, digits or '_' (it names files)");
    if (!seen.insert(group.name).second)
      g.fail("name", "duplicate figure group name '" + group.name + "'");
    group.title = g.string("title", group.name);
    if (g.has("controllers")) {
      for (const YamlNode& c : g.sequence("controllers")) {
        if (!c.raw().IsScalar()) g.fail("controllers", "expected a list of controller names");
        const std::string name = c.raw().as<std::string>();
        if (!names.count(name)) g.fail("controllers", "no controller named '" + name + "'");
        group.controllers.push_back(name);
      }
    }
    if (g.has("zoom")) {
      const Vector z = g.list("zoom");
      if (z.size() != 2 || !(z[0] >= 0.0 && z[0] < z[1] && std::isfinite(z[1])))
        g.fail("zoom", "expected [begin, end] in seconds with 0 <= begin < end");
      // a shorter run (--set duration=...) keeps what it has of the window
      if (z[0] < duration) {
        group.zoom_begin = z[0];
        group.zoom_end = std::min(z[1], duration);
      }
    }
    g.reject_unknown_keys();
    groups.push_back(std::move(group));
  }
  return groups;
}

LogSettings log_settings(const YamlNode& root) {
  LogSettings log;
  if (root.has("log_rate")) {
    const YAML::Node& node = root.raw()["log_rate"];
    if (node.IsScalar() && node.Scalar() == "full") {
      log.rate = INFINITY;
      root.accept("log_rate");
    } else {
      const char* rule = "expected a rate in Hz > 0, or full (every sample), got ";
      if (!node.IsScalar()) root.fail("log_rate", std::string(rule) + "a list or a map");
      try {
        log.rate = root.number("log_rate");
      } catch (const ScenarioError&) {
        root.fail("log_rate", rule + ("'" + node.Scalar() + "'"));
      }
      if (!(log.rate > 0.0) || !std::isfinite(log.rate))
        root.fail("log_rate", rule + format_number(log.rate));
    }
  }
  log.format = root.enumeration("log_format", log.format,
                                {{"csv.zst", LogFormat::csv_zst}, {"csv", LogFormat::csv}});
  return log;
}

}  // namespace

std::string sha256_hex(const std::string& bytes) {
  Sha256 hash;
  hash.add(bytes);
  return hash.hex();
}

Sha256::Sha256() : context_(EVP_MD_CTX_new()) {
  EVP_DigestInit_ex(static_cast<EVP_MD_CTX*>(context_), EVP_sha256(), nullptr);
}

Sha256::~Sha256() {
  EVP_MD_CTX_free(static_cast<EVP_MD_CTX*>(context_));
}

void Sha256::add(std::string_view bytes) {
  EVP_DigestUpdate(static_cast<EVP_MD_CTX*>(context_), bytes.data(), bytes.size());
}

std::string Sha256::hex() {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_DigestFinal_ex(static_cast<EVP_MD_CTX*>(context_), digest, &length);
  static const char* hexdigits = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < length; ++i) {
    out += hexdigits[digest[i] >> 4];
    out += hexdigits[digest[i] & 15];
  }
  return out;
}

Scenario load_scenario(const std::string& path, const Registry& registry,
                       const LoadOptions& options) {
  return load_scenario_text(read_input_file(path, "scenario file"), path, registry, options);
}

Scenario load_scenario_text(const std::string& text, const std::string& path,
                            const Registry& registry, const LoadOptions& options) {
  Scenario sc;
  sc.file = path;
  sc.loaded_as = path;
  sc.sha256 = sha256_hex(text);
  sc.text = text;
  sc.overrides = options.overrides;
  // text that goes into summary.json must be UTF-8: refused now, not after the runs
  if (auto err = check_utf8(text, true)) throw ScenarioError(path + ": " + err->message);
  for (std::size_t k = 0; k < options.overrides.size(); ++k)
    if (auto err = check_utf8(options.overrides[k], true))
      throw ScenarioError(path + ": --set argument " + std::to_string(k + 1) + ": " + err->message);

  YAML::Node tree = parse_yaml_map(text, path, "scenario");
  auto overrides = std::make_shared<std::vector<OverrideValue>>();
  for (const auto& o : options.overrides) overrides->push_back(apply_override(tree, o, path));
  const YamlNode root(tree, "", path, overrides);
  const std::string base_dir = std::filesystem::path(path).parent_path().string();

  sc.name = root.string("name");
  if (auto err = check_file_name(sc.name, "the output folder out/<name>"))
    root.fail("name", err->message);
  sc.description = root.string("description", "");
  const Limits lim = limits(root);

  // plant (validated once here; controllers' nominal models are built from the same node)
  const YamlNode plant_node = root.child("plant");
  const PlantType& plant_type = registry.plant_type(plant_node);
  sc.plant = plant_type.type;
  std::unique_ptr<Plant> plant = registry.make_plant(plant_node, base_dir);
  plant_node.reject_unknown_keys();
  const Eigen::Index n = plant->dof();
  sc.dof = n;
  sc.plant_name = plant->model().name();
  sc.has_end_effector = plant->model().has_end_effector();

  JointState x0(n);
  if (root.has("initial_state")) {
    const YamlNode init = root.child("initial_state");
    x0.q = init.vector("q", n, x0.q);
    x0.qdot = init.vector("qdot", n, x0.qdot);
    if (auto err = first_error(require_finite("q", x0.q), require_finite("qdot", x0.qdot)))
      init.fail(*err);
    init.reject_unknown_keys();
  }
  root.accept("initial_state");

  // timing, randomness, conditions
  SimulationParams sim;
  sim.sample_time = root.number("sample_time");
  sim.duration = root.number("duration");
  sim.substeps = static_cast<int>(root.integer("substeps", sim.substeps, 0, kMaxInt));
  integrator(root, *plant);
  sim.seed = root.unsigned_integer("seed", sim.seed);
  if (root.has("sensors")) sim.sensors = sensors(root.child("sensors"), n);
  root.accept("sensors");
  sim.actuation_delay =
      static_cast<int>(root.integer("actuation_delay", sim.actuation_delay, 0, kMaxInt));
  sim.saturate = root.boolean("saturate", sim.saturate);
  for (const auto& d : root.sequence("torque_disturbances", false))
    sim.torque_disturbances.push_back(perturbation(d, n));
  for (const auto& a : root.sequence("acceleration_perturbations", false))
    sim.acceleration_perturbations.push_back(perturbation(a, n));
  for (const auto& f : root.sequence("faults", false)) sim.faults.push_back(fault(f, n));
  if (root.has("guards")) sim.guards = input_guards(root.child("guards"), n, plant->model());
  root.accept("guards");
  if (root.has("divergence")) {
    const YamlNode d = root.child("divergence");
    sim.runaway_position = d.number("position", sim.runaway_position);
    sim.runaway_velocity = d.number("velocity", sim.runaway_velocity);
    if (auto err = first_error(require_positive("position", sim.runaway_position),
                               require_positive("velocity", sim.runaway_velocity)))
      d.fail(*err);
    d.reject_unknown_keys();
  }
  root.accept("divergence");
  if (root.has("metrics")) {
    const YamlNode m = root.child("metrics");
    sim.metrics.settling_band = m.number("settling_band", sim.metrics.settling_band);
    if (auto err = sim.metrics.validate()) m.fail(*err);
    m.reject_unknown_keys();
  }
  root.accept("metrics");
  check_sizes(root, sim, lim);
  if (auto err = sim.validate(n)) root.fail(*err);

  // reference, checked against the joint limits
  const YamlNode traj_node = root.child("trajectory");
  std::unique_ptr<Trajectory> trajectory = make_trajectory(traj_node, x0.q);
  traj_node.reject_unknown_keys();
  if (auto err = check_within_limits(*trajectory, plant->model().q_min(), plant->model().q_max(),
                                     sim.duration, sim.sample_time)) {
    const bool position = err->message.rfind("q[", 0) == 0;  // else a derivative not finite
    traj_node.fail(Error{(position ? "leaves the plant's joint limits: " : "") + err->message});
  }
  // a reference beyond the divergence bound would end every run at once
  const Vector bound = Vector::Constant(n, sim.runaway_position);
  if (auto err = check_within_limits(*trajectory, -bound, bound, sim.duration, sim.sample_time))
    traj_node.fail(Error{"leaves the divergence bound (divergence.position): " + err->message});

  // controllers, each with its nominal model
  std::set<std::string> names;
  const std::vector<YamlNode> specs = root.sequence("controllers");
  if (specs.empty()) root.fail("controllers", "expected at least one controller");
  for (const YamlNode& spec : specs) {
    const std::string name = spec.string("name", spec.has("type") ? spec.string("type") : "");
    if (name.empty()) spec.fail("name", "missing key 'name'");
    if (!names.insert(name).second) spec.fail("name", "duplicate controller name '" + name + "'");
    if (auto err = check_file_name(name, "a file")) spec.fail("name", err->message);
    if (name.find(' ') != std::string::npos)
      spec.fail("name", "'" + name + "' must not contain spaces (it names a file)");
    ControllerContext ctx;
    ctx.dof = n;
    ctx.sample_time = sim.sample_time;
    if (spec.has("model")) {
      const YamlNode model_node = spec.child("model");
      const auto build = registry.plant_type(model_node).model;
      auto probe = build(model_node, base_dir);
      model_node.reject_unknown_keys();
      if (probe->dof() != n) model_node.fail("", "the controller's model has a different dof");
      ctx.nominal_model = [model_node, base_dir, build] { return build(model_node, base_dir); };
    } else {
      ctx.nominal_model = [plant_node, base_dir, build = plant_type.model] {
        return build(plant_node, base_dir);
      };
    }
    auto controller = registry.make_controller(spec, ctx);
    const bool selected = options.controllers.empty() ||
                          std::find(options.controllers.begin(), options.controllers.end(), name) !=
                              options.controllers.end();
    if (selected) sc.controllers.push_back({name, std::move(controller)});
  }
  for (const auto& wanted : options.controllers)
    if (!names.count(wanted))
      throw ScenarioError(path + ": --controller " + wanted + ": no controller of that name");

  sc.figures = figure_groups(root, names, sim.duration);
  sc.log = log_settings(root);
  root.reject_unknown_keys();
  if (auto err = sc.simulator.configure(sim, std::move(plant), std::move(trajectory), x0))
    root.fail(*err);
  check_run_sizes(root, sc, lim);
  return sc;
}

}  // namespace robosmc::app
