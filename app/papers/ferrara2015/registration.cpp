// Ferrara & Incremona 2015: ISSOSM, SSOSM and PD with an inverse-dynamics inner loop: the plants,
// controllers and reproduction this paper adds to the tool.
#include "app/papers/ferrara2015/ferrara2015.hpp"
#include "robosmc/control/inner_loop.hpp"
#include "robosmc/control/suboptimal.hpp"
#include "robosmc/model/comau_smart3.hpp"

namespace robosmc::app {

namespace {

// the stand-in COMAU SMART3-S2 (NOTES.md §3); every key overrides one stand-in value
std::unique_ptr<RobotModel> comau_smart3(const YamlNode& node, const std::string&) {
  ComauSmart3Params p;
  p.lengths = node.vector("lengths", 3, p.lengths);
  p.masses = node.vector("masses", 3, p.masses);
  p.armature = node.vector("armature", 3, p.armature);
  p.viscous_friction = node.vector("viscous_friction", 3, p.viscous_friction);
  p.coulomb_friction = node.vector("coulomb_friction", 3, p.coulomb_friction);
  p.gravity = node.number("gravity", p.gravity);
  PlanarArmParams arm = comau_smart3_params(p);
  arm.torque_limit = node.vector("torque_limit", 3, Vector());
  if (auto err = arm.validate()) node.fail(*err);
  return std::make_unique<PlanarArm>(arm);
}

// n̂ of the inner loop (33): nhat_* keys shared by the three controllers
InnerLoopParams inner_loop(const YamlNode& node) {
  InnerLoopParams p;
  p.coriolis_gravity = node.boolean("nhat_coriolis_gravity", p.coriolis_gravity);
  p.viscous_friction = node.boolean("nhat_viscous_friction", p.viscous_friction);
  p.static_friction = node.boolean("nhat_static_friction", p.static_friction);
  p.scale = node.number("nhat_scale", p.scale);
  return p;
}

std::unique_ptr<Controller> configured(std::unique_ptr<Controller> c, MaybeError err,
                                       const YamlNode& node) {
  if (err) node.fail(*err);
  return c;
}

std::unique_ptr<Controller> inner_loop_pd(const YamlNode& node, const ControllerContext& ctx) {
  InnerLoopPdParams p;
  // default: a double pole at -10 rad/s, the bandwidth m = 10 of Table I's sliding surfaces
  p.kp = node.vector("kp", ctx.dof, Vector::Constant(ctx.dof, 100.0));
  p.kd = node.vector("kd", ctx.dof, Vector::Constant(ctx.dof, 20.0));
  p.feedforward = node.boolean("feedforward", p.feedforward);
  p.inner_loop = inner_loop(node);
  auto c = std::make_unique<InnerLoopPdController>();
  auto err = c->configure(p, ctx.nominal_model());
  return configured(std::move(c), err, node);
}

template <typename E>
E choice(const YamlNode& node, const std::string& key, E fallback,
         std::initializer_list<std::pair<const char*, E>> options) {
  if (!node.has(key)) return fallback;
  const std::string v = node.string(key);
  std::string known;
  for (const auto& [name, value] : options) {
    if (v == name) return value;
    known += (known.empty() ? "" : ", ") + std::string(name);
  }
  node.fail(key, "unknown value '" + v + "' (known: " + known + ")");
}

std::unique_ptr<Controller> suboptimal(const YamlNode& node, const ControllerContext& ctx,
                                       SuboptimalVariant variant) {
  const Eigen::Index n = ctx.dof;
  SuboptimalParams p = SuboptimalParams::uniform(n);  // Table I's joint-1 values on every joint
  p.m = node.vector("m", n, p.m);
  p.alpha_star = node.vector("alpha_star", n, p.alpha_star);
  p.u_max = node.vector("u_max", n, p.u_max);
  p.perturbation_bound = node.vector("perturbation_bound", n, Vector());
  p.g1 = node.number("g1", p.g1);
  p.g2 = node.number("g2", p.g2);
  p.t0 = node.number("t0", p.t0);
  p.tf = node.number("tf", p.tf);
  p.peak_detection = choice(node, "peak_detection", p.peak_detection,
                            {{"derivative_sign", PeakDetection::derivative_sign},
                             {"sample_difference", PeakDetection::sample_difference}});
  p.dead_band = node.vector("dead_band", n, Vector());
  p.lipschitz = node.vector("lipschitz", n, Vector());
  p.discretization =
      choice(node, "differentiator", p.discretization,
             {{"implicit_euler", DifferentiatorDiscretization::implicit_euler},
              {"explicit_euler", DifferentiatorDiscretization::explicit_euler}});
  p.sdot_start = choice(node, "sdot_start", p.sdot_start,
                        {{"differentiator", SlidingRateAtStart::differentiator},
                         {"zero", SlidingRateAtStart::zero},
                         {"finite_difference", SlidingRateAtStart::finite_difference}});
  p.inner_loop = inner_loop(node);
  auto c = std::make_unique<SuboptimalController>(variant);
  auto err = c->configure(p, ctx.nominal_model(), ctx.sample_time);
  return configured(std::move(c), err, node);
}

}  // namespace

void register_ferrara2015(Registry& registry) {
  registry.add(PlantType
      {"comau_smart3",
       "COMAU SMART3-S2, 3 vertical-plane joints, STAND-IN parameters (Ferrara 2015; RK4)",
       comau_smart3, false});
  registry.add(ControllerType
      {"inner_loop_pd", "PD on the inverse-dynamics inner loop tau = B u + n_hat (Ferrara 2015)",
       inner_loop_pd});
  registry.add(ControllerType
      {"ssosm", "Suboptimal 2-sliding mode on the inner loop, u = int w (Ferrara 2015, Sec. II-B)",
       [](const YamlNode& node, const ControllerContext& ctx) {
         return suboptimal(node, ctx, SuboptimalVariant::plain);
       }});
  registry.add(ControllerType
      {"issosm", "Integral Suboptimal 2-SM, Sigma = s - phi (Ferrara 2015, Sec. III)",
       [](const YamlNode& node, const ControllerContext& ctx) {
         return suboptimal(node, ctx, SuboptimalVariant::integral);
       }});
}

}  // namespace robosmc::app
