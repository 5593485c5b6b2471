// Ferrara & Incremona 2015: ISSOSM, SSOSM and PD with an inverse-dynamics inner loop: the plants,
// controllers and reproduction this paper adds to the tool.
#include "app/papers/ferrara2015/ferrara2015.hpp"
#include "app/scenario/inner_loop_keys.hpp"
#include "app/scenario/anti_windup_keys.hpp"
#include "app/scenario/keys.hpp"
#include "app/scenario/payload_keys.hpp"
#include "robosmc/control/inner_loop.hpp"
#include "robosmc/control/suboptimal.hpp"
#include "robosmc/model/comau_smart3.hpp"

namespace robosmc::app {

namespace {

// the stand-in COMAU SMART3-S2 (NOTES.md §3); every key overrides one stand-in value
struct ComauKeys {
  ComauSmart3Params arm;
  Vector torque_limit;
  Payload payload;  ///< the arm's, ComauSmart3Params::payload
};

const std::vector<Key<ComauKeys>>& comau_keys() {
  using P = ComauKeys;
  auto arm = [](std::string name, Vector ComauSmart3Params::*member, std::string unit,
                std::string rule) {
    Key<ComauSmart3Params> k = joint_key(name, member, std::move(unit), std::move(rule));
    return Key<P>{
        k.name, k.unit, k.rule,
        [read = k.read](const YamlNode& node, P& p, Eigen::Index n) { read(node, p.arm, n); },
        [show = k.show](const P& p) { return show(p.arm); }, k.per_joint};
  };
  static const std::vector<Key<P>> keys = {
      arm("lengths", &ComauSmart3Params::lengths, "m", "> 0 (STAND-IN: Smart SiX geometry)"),
      arm("masses", &ComauSmart3Params::masses, "kg", "> 0 (STAND-IN)"),
      arm("armature", &ComauSmart3Params::armature, "kg m^2",
          ">= 0, reflected rotor inertia (STAND-IN)"),
      arm("viscous_friction", &ComauSmart3Params::viscous_friction, "N m s/rad", ">= 0 (STAND-IN)"),
      arm("coulomb_friction", &ComauSmart3Params::coulomb_friction, "N m", ">= 0 (STAND-IN)"),
      Key<P>{"gravity", "m/s^2", ">= 0, in the vertical plane along the paper's -y",
             [](const YamlNode& node, P& p, Eigen::Index) {
               p.arm.gravity = node.number("gravity", p.arm.gravity);
             },
             [](const P& p) { return key_text(p.arm.gravity); }},
      joint_key("torque_limit", &P::torque_limit, "N m", "> 0"),
      payload_mass_key(&P::payload),
      payload_offset_key(&P::payload, PayloadFrame::planar),
      payload_inertia_key(&P::payload, PayloadFrame::planar),
  };
  return keys;
}

std::unique_ptr<RobotModel> comau_smart3(const YamlNode& node, const std::string&) {
  ComauKeys k;
  read_keys(node, comau_keys(), k, 3);
  k.arm.payload = k.payload;
  PlanarArmParams arm = comau_smart3_params(k.arm);
  arm.torque_limit = k.torque_limit;
  if (auto err = arm.validate()) node.fail(*err);
  return std::make_unique<PlanarArm>(arm);
}

std::unique_ptr<Controller> configured(std::unique_ptr<Controller> c, MaybeError err,
                                       const YamlNode& node) {
  if (err) node.fail(*err);
  return c;
}

const std::vector<Key<InnerLoopPdParams>>& inner_loop_pd_keys() {
  using P = InnerLoopPdParams;
  static const std::vector<Key<P>> keys = with_inner_loop<P>({
      joint_key("kp", &P::kp, "1/s^2", "> 0"),
      joint_key("kd", &P::kd, "1/s", ">= 0"),
      bool_key("feedforward", &P::feedforward, "include q''_d in u"),
  });
  return keys;
}

std::unique_ptr<Controller> inner_loop_pd(const YamlNode& node, const ControllerContext& ctx) {
  InnerLoopPdParams p = InnerLoopPdParams::defaults(ctx.dof);
  read_keys(node, inner_loop_pd_keys(), p, ctx.dof);
  auto c = std::make_unique<InnerLoopPdController>();
  auto err = c->configure(p, ctx.nominal_model());
  return configured(std::move(c), err, node);
}

const std::vector<Key<SuboptimalParams>>& suboptimal_keys() {
  using P = SuboptimalParams;
  static const std::vector<Key<P>> keys = with_inner_loop<P>({
      joint_key("m", &P::m, "1/s", "> 0, s = m e + e' (36)"),
      joint_key("alpha_star", &P::alpha_star, "-", "in (0, 1] and < 3 g1/g2"),
      joint_key("u_max", &P::u_max, "rad/s^3", "> 0, U_max"),
      joint_key("perturbation_bound", &P::perturbation_bound, "rad/s^3",
                "> 0, F0 for checking (13) at configure", "not checked"),
      number_key("g1", &P::g1, "-", "> 0, G1"),
      number_key("g2", &P::g2, "-", ">= g1, G2"),
      number_key("t0", &P::t0, "s", ">= 0, start of the algorithm (u = 0 before)"),
      number_key("tf", &P::tf, "s", "> t0, ISSOSM: end of the transient phi"),
      enum_key("peak_detection", &P::peak_detection,
               {{"derivative_sign", PeakDetection::derivative_sign},
                {"sample_difference", PeakDetection::sample_difference}}),
      joint_key("dead_band", &P::dead_band, "rad/s", ">= 0, sample_difference dead band", "0"),
      joint_key("lipschitz", &P::lipschitz, "rad/s^3", "> 0, the differentiator's L", "2 u_max"),
      enum_key("differentiator", &P::discretization,
               {{"implicit_euler", DifferentiatorDiscretization::implicit_euler},
                {"explicit_euler", DifferentiatorDiscretization::explicit_euler}}),
      enum_key("sdot_start", &P::sdot_start,
               {{"differentiator", SlidingRateAtStart::differentiator},
                {"zero", SlidingRateAtStart::zero},
                {"finite_difference", SlidingRateAtStart::finite_difference}},
               "s'(t0)"),
  });
  return keys;
}

// the suboptimal keys and the saturation keys
const std::vector<Key<SuboptimalParams>>& suboptimal_all_keys() {
  static const std::vector<Key<SuboptimalParams>> keys = [] {
    std::vector<Key<SuboptimalParams>> k = suboptimal_keys();
    for (auto& a : anti_windup_keys<SuboptimalParams>(
             "clamp (default: u = int w of (39) holds), back_calculation or none"))
      k.push_back(std::move(a));
    return k;
  }();
  return keys;
}

std::unique_ptr<Controller> suboptimal(const YamlNode& node, const ControllerContext& ctx,
                                       SuboptimalVariant variant) {
  SuboptimalParams p = SuboptimalParams::uniform(ctx.dof);  // Table I's joint-1 values
  auto model = ctx.nominal_model();
  if (wants_plant_torque_limit(node)) p.torque_limit = plant_torque_limit(node, *model);
  read_keys(node, suboptimal_all_keys(), p, ctx.dof);
  auto c = std::make_unique<SuboptimalController>(variant);
  auto err = c->configure(p, std::move(model), ctx.sample_time);
  return configured(std::move(c), err, node);
}

std::vector<KeyDoc> suboptimal_docs() {
  return describe_keys(suboptimal_all_keys(), SuboptimalParams::uniform(1));
}

// what `robosmc tune` searches for the suboptimal laws: the surface gain m and U_max over two
// decades around the scenario's, alpha* in [0.5, 1] (its rule: (0, 1] and < 3 g1/g2)
std::vector<TunableGain> suboptimal_tunable() {
  return {{"m"}, {"u_max"}, {"alpha_star", 0.5, 1.0, false, false}};
}

}  // namespace

void register_ferrara2015(Registry& registry) {
  registry.add(
      PlantType{"comau_smart3",
                "COMAU SMART3-S2, 3 vertical-plane joints, STAND-IN parameters (Ferrara 2015; RK4)",
                comau_smart3, false, [] { return describe_keys(comau_keys(), ComauKeys{}); }});
  registry.add(ControllerType{
      "inner_loop_pd", "PD on the inverse-dynamics inner loop tau = B u + n_hat (Ferrara 2015)",
      inner_loop_pd,
      [] { return describe_keys(inner_loop_pd_keys(), InnerLoopPdParams::defaults(1)); },
      {{"kp"}, {"kd"}}});
  registry.add(ControllerType{
      "ssosm", "Suboptimal 2-sliding mode on the inner loop, u = int w (Ferrara 2015, Sec. II-B)",
      [](const YamlNode& node, const ControllerContext& ctx) {
        return suboptimal(node, ctx, SuboptimalVariant::plain);
      },
      suboptimal_docs, suboptimal_tunable()});
  registry.add(ControllerType{"issosm",
                              "Integral Suboptimal 2-SM, Sigma = s - phi (Ferrara 2015, Sec. III)",
                              [](const YamlNode& node, const ControllerContext& ctx) {
                                return suboptimal(node, ctx, SuboptimalVariant::integral);
                              },
                              suboptimal_docs, suboptimal_tunable()});
}

}  // namespace robosmc::app
