// Galicki 2015: finite-time continuous TSM with the uniform robust exact differentiator: the
// plants, controllers and reproduction this paper adds to the tool.
#include "app/papers/galicki2015/galicki2015.hpp"
#include "app/scenario/anti_windup_keys.hpp"
#include "app/scenario/keys.hpp"
#include "robosmc/control/first_order_smc.hpp"
#include "robosmc/control/galicki_tsm.hpp"
#include "robosmc/model/edda.hpp"

namespace robosmc::app {

namespace {

// plant `edda`: Galicki 2015, Section 4, with the stand-in θ unless `theta` is given
const std::vector<Key<EddaParams>>& edda_keys() {
  using P = EddaParams;
  static const std::vector<Key<P>> keys = {
      Key<P>{"theta", "kg m^2, kg m, kg m^2, kg m",
             "4 numbers theta1..theta4 with theta1 theta3 - theta3^2 - 0.09 theta4^2 > 0 "
             "(STAND-IN default, NOTES.md §2)",
             [](const YamlNode& node, P& p, Eigen::Index) {
               if (node.has("theta")) {
                 const Vector theta = node.list("theta");
                 if (theta.size() != 4) node.fail("theta", "expected 4 numbers (θ1, θ2, θ3, θ4)");
                 p.theta = theta;
               }
               node.accept("theta");
             },
             [](const P& p) { return key_text(Vector(p.theta), ""); }},
      number_key("gravity", &P::gravity, "m/s^2", ">= 0"),
      joint_key("viscous_friction", &P::viscous_friction, "N m s/rad", ">= 0", "0"),
      joint_key("coulomb_friction", &P::coulomb_friction, "N m", ">= 0 (experiment 2: 5)", "0"),
      joint_key("torque_limit", &P::torque_limit, "N m", "> 0"),
  };
  return keys;
}

std::unique_ptr<RobotModel> edda(const YamlNode& node, const std::string&) {
  EddaParams p;
  read_keys(node, edda_keys(), p, 2);
  if (auto err = p.validate()) node.fail(*err);
  return std::make_unique<EddaModel>(p);
}

const std::vector<Key<GalickiTsmParams>>& galicki_tsm_keys() {
  using P = GalickiTsmParams;
  static const std::vector<Key<P>> keys = {
      number_key("lambda0", &P::lambda0, "", "> 0, eq. (12)"),
      number_key("lambda1", &P::lambda1, "", "> 0, eq. (12)"),
      number_key("lambda2", &P::lambda2, "", "> 0, eq. (12)"),
      number_key("Lambda", &P::Lambda, "", "> 0, eq. (15)"),
      number_key("kappa", &P::kappa, "", "> 1, eq. (16)"),
      number_key("beta", &P::beta, "", "in (0, 1), eq. (15)"),
      number_key("c1", &P::c1, "kg m^2", "> 0, bound on |B + C|"),
      number_key("c2", &P::c2, "N m", "> 0, bound on |G|"),
      number_key("c3", &P::c3, "kg m^2", "> 0, bound on |dM/dq| + |B| + |C|"),
      number_key("c4", &P::c4, "kg m^2", "> 0, bound on |dC/dq|"),
      number_key("c5", &P::c5, "N m", "> 0, bound on |dG/dq| (NOTES.md §2)"),
      number_key("m_inv_min", &P::m_inv_min, "1/(kg m^2)", "> 0, lambda_min(M^-1), eq. (9)",
                 "from the nominal model"),
      number_key("m_inv_max", &P::m_inv_max, "1/(kg m^2)", ">= m_inv_min, lambda_max(M^-1)",
                 "from the nominal model"),
      number_key("alpha0_const", &P::alpha0_const, "N m", ">= 0, disturbance bound alpha0"),
      number_key("alpha0_position", &P::alpha0_position, "N m/rad", ">= 0, x |q - q(0)|"),
      number_key("alpha0_velocity", &P::alpha0_velocity, "N m s/rad", ">= 0, x |q'|"),
      number_key("alpha1_const", &P::alpha1_const, "N m/s", ">= 0, its rate's bound alpha1"),
      number_key("alpha1_velocity", &P::alpha1_velocity, "N m/rad", ">= 0, x |q'|"),
      number_key("alpha1_acceleration", &P::alpha1_acceleration, "N m s/rad", ">= 0, x |q''|"),
      number_key("gamma", &P::gamma, "", "> 0, the implicit u_r's layer |s| < gamma h K"),
      number_key("lipschitz", &P::lipschitz, "rad/s^3", "> 0, the differentiator's L",
                 "L' + L'' (the paper's L(t))"),
      number_key("switch_time", &P::switch_time, "s", ">= 0, T' of (26)"),
      enum_key("robust_term", &P::robust_term,
               {{"literal", RobustTermDiscretization::literal},
                {"implicit", RobustTermDiscretization::implicit}},
               "u_r of eq. (17) sampled as printed, or its implicit step"),
      enum_key("derivatives", &P::source,
               {{"exact", DerivativeSource::exact},
                {"differentiator", DerivativeSource::differentiator}},
               "q' and q'' measured, or from the eq. (25) differentiator"),
      enum_key(
          "differentiator_gains", &P::differentiator_gains,
          {{"printed", DifferentiatorGains::printed}, {"standard", DifferentiatorGains::standard}}),
      enum_key("differentiator_discretization", &P::differentiator_discretization,
               {{"implicit", DifferentiatorDiscretization::implicit_euler},
                {"explicit", DifferentiatorDiscretization::explicit_euler}}),
      joint_key("initial_acceleration", &P::initial_acceleration, "rad/s^2", "y2(0)",
                "the nominal model's q'' at the initial state"),
      joint_key("initial_torque", &P::initial_torque, "N m", "v' = v(0)", "0"),
  };
  return keys;
}

// galicki_tsm's keys and the saturation keys
const std::vector<Key<GalickiTsmParams>>& galicki_tsm_all_keys() {
  static const std::vector<Key<GalickiTsmParams>> keys = [] {
    std::vector<Key<GalickiTsmParams>> k = galicki_tsm_keys();
    for (auto& a : anti_windup_keys<GalickiTsmParams>(
             "clamp (default: v of (17) and the integral of (12) hold), back_calculation or none"))
      k.push_back(std::move(a));
    return k;
  }();
  return keys;
}

std::unique_ptr<Controller> galicki_tsm(const YamlNode& node, const ControllerContext& ctx) {
  GalickiTsmParams p;
  auto model = ctx.nominal_model();
  if (wants_plant_torque_limit(node)) p.torque_limit = plant_torque_limit(node, *model);
  read_keys(node, galicki_tsm_all_keys(), p, ctx.dof);
  p.sample_time = ctx.sample_time;
  auto c = std::make_unique<GalickiTsmController>();
  if (auto err = c->configure(p, std::move(model))) node.fail(*err);
  return c;
}

const std::vector<Key<FirstOrderSmcParams>>& first_order_smc_keys() {
  using P = FirstOrderSmcParams;
  static const std::vector<Key<P>> keys = {
      number_key("Lambda", &P::Lambda, "1/s", "> 0, slope of s = e' + Lambda e"),
      number_key("K", &P::K, "N m", "> 0, switching gain on every joint"),
  };
  return keys;
}

std::unique_ptr<Controller> first_order_smc(const YamlNode& node, const ControllerContext& ctx) {
  FirstOrderSmcParams p;
  read_keys(node, first_order_smc_keys(), p, ctx.dof);
  auto c = std::make_unique<FirstOrderSmcController>();
  if (auto err = c->configure(p, ctx.nominal_model())) node.fail(*err);
  return c;
}

}  // namespace

void register_galicki2015(Registry& registry) {
  registry.add(PlantType{"edda",
                         "Galicki 2015's EDDA 2-DOF arm (analytic, RK4; theta is a STAND-IN, "
                         "NOTES.md §2)",
                         edda, false, [] { return describe_keys(edda_keys(), EddaParams{}); }});
  registry.add(ControllerType{
      "galicki_tsm",
      "Galicki 2015 continuous finite-time TSM, eq. (12)-(17), (25)-(26): literal or implicit "
      "u_r, exact derivatives or the Levant differentiator",
      galicki_tsm, [] { return describe_keys(galicki_tsm_all_keys(), GalickiTsmParams{}); },
      // what `robosmc tune` searches: the manifold's lambda0..2 and Lambda over two decades
      // around the scenario's, kappa > 1 (Theorem 1) absolute on a log scale; the model and
      // disturbance bounds are facts about the plant, not gains
      {{"lambda0"}, {"lambda1"}, {"lambda2"}, {"Lambda"}, {"kappa", 1.5, 60.0, false, true}}});
  registry.add(ControllerType{
      "first_order_smc",
      "textbook discontinuous SMC: s = e' + Lambda e, tau = M(qdd_d - Lambda e') + h - K sign(s)",
      first_order_smc,
      [] { return describe_keys(first_order_smc_keys(), FirstOrderSmcParams{}); },
      {{"Lambda"}, {"K"}}});
}

}  // namespace robosmc::app
