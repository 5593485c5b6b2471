// Galicki 2015: finite-time continuous TSM with the uniform robust exact differentiator: the
// plants, controllers and reproduction this paper adds to the tool.
#include "app/papers/galicki2015/galicki2015.hpp"
#include "robosmc/control/first_order_smc.hpp"
#include "robosmc/control/galicki_tsm.hpp"
#include "robosmc/model/edda.hpp"

namespace robosmc::app {

namespace {

// plant `edda`: Galicki 2015, Section 4, with the stand-in θ unless `theta` is given
std::unique_ptr<RobotModel> edda(const YamlNode& node, const std::string&) {
  EddaParams p;
  if (node.has("theta")) {
    const Vector theta = node.list("theta");
    if (theta.size() != 4) node.fail("theta", "expected 4 numbers (θ1, θ2, θ3, θ4)");
    p.theta = theta;
  }
  node.accept("theta");
  p.gravity = node.number("gravity", p.gravity);
  p.viscous_friction = node.vector("viscous_friction", 2, Vector());
  p.coulomb_friction = node.vector("coulomb_friction", 2, Vector());
  p.torque_limit = node.vector("torque_limit", 2, Vector());
  if (auto err = p.validate()) node.fail(*err);
  return std::make_unique<EddaModel>(p);
}

template <typename E>
E choice(const YamlNode& node, const std::string& key, E fallback,
         std::initializer_list<std::pair<const char*, E>> options) {
  if (!node.has(key)) return fallback;
  const std::string value = node.string(key);
  std::string known;
  for (const auto& [name, e] : options) {
    if (value == name) return e;
    known += (known.empty() ? "" : ", ") + std::string(name);
  }
  node.fail(key, "expected one of " + known + ", got '" + value + "'");
}

std::unique_ptr<Controller> galicki_tsm(const YamlNode& node, const ControllerContext& ctx) {
  GalickiTsmParams p;
  for (auto [key, field] : std::initializer_list<std::pair<const char*, double*>>{
           {"lambda0", &p.lambda0}, {"lambda1", &p.lambda1}, {"lambda2", &p.lambda2},
           {"Lambda", &p.Lambda}, {"kappa", &p.kappa}, {"beta", &p.beta}, {"c1", &p.c1},
           {"c2", &p.c2}, {"c3", &p.c3}, {"c4", &p.c4}, {"c5", &p.c5},
           {"m_inv_min", &p.m_inv_min}, {"m_inv_max", &p.m_inv_max},
           {"alpha0_const", &p.alpha0_const}, {"alpha0_position", &p.alpha0_position},
           {"alpha0_velocity", &p.alpha0_velocity}, {"alpha1_const", &p.alpha1_const},
           {"alpha1_velocity", &p.alpha1_velocity},
           {"alpha1_acceleration", &p.alpha1_acceleration}, {"gamma", &p.gamma},
           {"lipschitz", &p.lipschitz}, {"switch_time", &p.switch_time}})
    *field = node.number(key, *field);
  p.sample_time = ctx.sample_time;
  p.robust_term = choice(node, "robust_term", p.robust_term,
                         {{"literal", RobustTermDiscretization::literal},
                          {"implicit", RobustTermDiscretization::implicit}});
  p.source = choice(node, "derivatives", p.source,
                    {{"exact", DerivativeSource::exact},
                     {"differentiator", DerivativeSource::differentiator}});
  p.differentiator_gains = choice(node, "differentiator_gains", p.differentiator_gains,
                                  {{"printed", DifferentiatorGains::printed},
                                   {"standard", DifferentiatorGains::standard}});
  p.differentiator_discretization =
      choice(node, "differentiator_discretization", p.differentiator_discretization,
             {{"implicit", DifferentiatorDiscretization::implicit_euler},
              {"explicit", DifferentiatorDiscretization::explicit_euler}});
  p.initial_acceleration = node.vector("initial_acceleration", ctx.dof, Vector());
  p.initial_torque = node.vector("initial_torque", ctx.dof, Vector());
  auto c = std::make_unique<GalickiTsmController>();
  if (auto err = c->configure(p, ctx.nominal_model())) node.fail(*err);
  return c;
}

std::unique_ptr<Controller> first_order_smc(const YamlNode& node, const ControllerContext& ctx) {
  FirstOrderSmcParams p;
  p.Lambda = node.number("Lambda", p.Lambda);
  p.K = node.number("K", p.K);
  auto c = std::make_unique<FirstOrderSmcController>();
  if (auto err = c->configure(p, ctx.nominal_model())) node.fail(*err);
  return c;
}

}  // namespace

void register_galicki2015(Registry& registry) {
  registry.add(PlantType{"edda",
                         "Galicki 2015's EDDA 2-DOF arm (analytic, RK4; theta is a STAND-IN, "
                         "NOTES.md §2)",
                         edda, false});
  registry.add(ControllerType
      {"galicki_tsm",
       "Galicki 2015 continuous finite-time TSM, eq. (12)-(17), (25)-(26): literal or implicit "
       "u_r, exact derivatives or the Levant differentiator",
       galicki_tsm});
  registry.add(ControllerType
      {"first_order_smc",
       "textbook discontinuous SMC: s = e' + Lambda e, tau = M(qdd_d - Lambda e') + h - K sign(s)",
       first_order_smc});
}

}  // namespace robosmc::app
