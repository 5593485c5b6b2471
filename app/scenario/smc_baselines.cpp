// The standard sliding-mode baselines: their scenario keys and factories.
#include "app/scenario/smc_baselines.hpp"

#include "app/scenario/inner_loop_keys.hpp"
#include "app/scenario/keys.hpp"
#include "robosmc/control/adaptive_smc.hpp"
#include "robosmc/control/adaptive_super_twisting.hpp"
#include "robosmc/control/boundary_layer_smc.hpp"
#include "robosmc/control/super_twisting.hpp"

namespace robosmc::app {
namespace {

template <typename P>
Key<P> discretization_key(SwitchingDiscretization P::*member) {
  return enum_key("discretization", member,
                  {{"explicit", SwitchingDiscretization::explicit_euler},
                   {"implicit", SwitchingDiscretization::implicit_euler}},
                  "the law at the sample s_k, or at the predicted s_{k+1} solved exactly");
}

const std::vector<Key<SuperTwistingParams>>& super_twisting_keys() {
  using P = SuperTwistingParams;
  static const std::vector<Key<P>> keys = with_inner_loop<P>({
      number_key("Lambda", &P::Lambda, "1/s", "> 0, slope of s = e' + Lambda e"),
      joint_key("L", &P::L, "rad/s^3", "> 0, bound on |d rho_i/dt|, rho the perturbation of s'"),
      joint_key("k1", &P::k1, "rad^0.5/s^1.5", "> 0", "2 sqrt(L)"),
      joint_key("k2", &P::k2, "rad/s^3",
                "> L and (k1^2 >= 4 L or > k1^2/8 + 2 L^2/k1^2) (Moreno & Osorio 2012)", "1.1 L"),
      discretization_key(&P::discretization),
  });
  return keys;
}

std::unique_ptr<Controller> super_twisting(const YamlNode& node, const ControllerContext& ctx) {
  SuperTwistingParams p = SuperTwistingParams::defaults(ctx.dof);
  read_keys(node, super_twisting_keys(), p, ctx.dof);
  p.sample_time = ctx.sample_time;
  auto c = std::make_unique<SuperTwistingController>();
  if (auto err = c->configure(p, ctx.nominal_model())) node.fail(*err);
  return c;
}

const std::vector<Key<AdaptiveSuperTwistingParams>>& adaptive_super_twisting_keys() {
  using P = AdaptiveSuperTwistingParams;
  static const std::vector<Key<P>> keys = with_inner_loop<P>({
      number_key("Lambda", &P::Lambda, "1/s", "> 0, slope of s = e' + Lambda e"),
      number_key("mu", &P::mu, "rad/s", "> 0, the boundary |s| <= mu of the adaptation"),
      number_key("alpha0", &P::alpha0, "rad^0.5/s^1.5", ">= alpha_min, alpha(t0)"),
      number_key("alpha_min", &P::alpha_min, "rad^0.5/s^1.5", "> 0, alpha_m"),
      number_key("omega1", &P::omega1, "", "> 0, alpha' = omega1 sqrt(gamma1/2) sign(|s| - mu)"),
      number_key("gamma1", &P::gamma1, "", "> 0"),
      number_key("eta", &P::eta, "", "> 0, alpha' at alpha <= alpha_min"),
      number_key("epsilon", &P::epsilon, "", "> 0, beta = 2 epsilon alpha + lambda + 4 epsilon^2"),
      number_key("lambda", &P::lambda, "", "> 0"),
      discretization_key(&P::discretization),
  });
  return keys;
}

std::unique_ptr<Controller> adaptive_super_twisting(const YamlNode& node,
                                                    const ControllerContext& ctx) {
  AdaptiveSuperTwistingParams p;
  read_keys(node, adaptive_super_twisting_keys(), p, ctx.dof);
  p.sample_time = ctx.sample_time;
  auto c = std::make_unique<AdaptiveSuperTwistingController>();
  if (auto err = c->configure(p, ctx.nominal_model())) node.fail(*err);
  return c;
}

const std::vector<Key<BoundaryLayerSmcParams>>& boundary_layer_smc_keys() {
  using P = BoundaryLayerSmcParams;
  static const std::vector<Key<P>> keys = {
      number_key("Lambda", &P::Lambda, "1/s", "> 0, slope of s = e' + Lambda e"),
      number_key("K", &P::K, "N m", "> 0, switching gain on every joint"),
      number_key("phi", &P::phi, "rad/s", "> 0, boundary-layer half width: -K sat(s/phi)"),
      discretization_key(&P::discretization),
  };
  return keys;
}

std::unique_ptr<Controller> boundary_layer_smc(const YamlNode& node, const ControllerContext& ctx) {
  BoundaryLayerSmcParams p;
  read_keys(node, boundary_layer_smc_keys(), p, ctx.dof);
  p.sample_time = ctx.sample_time;
  auto c = std::make_unique<BoundaryLayerSmcController>();
  if (auto err = c->configure(p, ctx.nominal_model())) node.fail(*err);
  return c;
}

const std::vector<Key<AdaptiveSmcParams>>& adaptive_smc_keys() {
  using P = AdaptiveSmcParams;
  static const std::vector<Key<P>> keys = {
      number_key("Lambda", &P::Lambda, "1/s", "> 0, slope of s = e' + Lambda e"),
      number_key("K0", &P::K0, "N m", ">= mu, K(t0) on every joint"),
      number_key("Kbar", &P::Kbar, "N m/rad", "> 0, K' = Kbar |s| sign(|s| - epsilon)"),
      number_key("epsilon", &P::epsilon, "rad/s", "> 0, the band |s| <= epsilon of the adaptation"),
      number_key("mu", &P::mu, "N m", "> 0, K's floor (and K' there, N m/s)"),
      discretization_key(&P::discretization),
  };
  return keys;
}

std::unique_ptr<Controller> adaptive_smc(const YamlNode& node, const ControllerContext& ctx) {
  AdaptiveSmcParams p;
  read_keys(node, adaptive_smc_keys(), p, ctx.dof);
  p.sample_time = ctx.sample_time;
  auto c = std::make_unique<AdaptiveSmcController>();
  if (auto err = c->configure(p, ctx.nominal_model())) node.fail(*err);
  return c;
}

}  // namespace

void register_smc_baselines(Registry& r) {
  r.add(ControllerType{
      "super_twisting",
      "super-twisting (Levant 1993) on s = e' + Lambda e over the inner loop, gains from L "
      "checked against Moreno & Osorio 2012; explicit or implicit (Brogliato et al. 2020)",
      super_twisting,
      [] { return describe_keys(super_twisting_keys(), SuperTwistingParams::defaults(1)); },
      {{"Lambda"}, {"L"}}});
  r.add(ControllerType{
      "adaptive_super_twisting",
      "adaptive-gain super-twisting (Shtessel, Taleb & Plestan 2012): gains adapted from the "
      "boundary |s| <= mu, no perturbation bound; explicit or implicit",
      adaptive_super_twisting,
      [] { return describe_keys(adaptive_super_twisting_keys(), AdaptiveSuperTwistingParams{}); }});
  r.add(ControllerType{
      "boundary_layer_smc",
      "first_order_smc with a boundary layer: tau = M(qdd_d - Lambda e') + h - K sat(s/phi); "
      "explicit or implicit",
      boundary_layer_smc,
      [] { return describe_keys(boundary_layer_smc_keys(), BoundaryLayerSmcParams{}); }});
  r.add(ControllerType{
      "adaptive_smc",
      "adaptive-gain first-order SMC (Plestan et al. 2010): K' = Kbar |s| sign(|s| - epsilon); "
      "explicit or implicit relay",
      adaptive_smc, [] { return describe_keys(adaptive_smc_keys(), AdaptiveSmcParams{}); }});
}

}  // namespace robosmc::app
