// Wang et al. 2020: FFOTSMC family with the sliding perturbation observer: the plants, controllers
// and reproduction this paper adds to the tool.
#include <ostream>
#include <string>

#include "app/papers/wang2020/wang2020.hpp"
#include "app/scenario/anti_windup_keys.hpp"
#include "app/scenario/keys.hpp"
#include "robosmc/control/ffotsmc_spo.hpp"
#include "robosmc/model/siso_axis.hpp"

namespace robosmc::app {

namespace {

const std::vector<Key<SisoAxisParams>>& siso_axis_keys() {
  using P = SisoAxisParams;
  static const std::vector<Key<P>> keys = {
      number_key("mass", &P::mass, "kg m^2", "> 0 (m of eq. (36))"),
      number_key("damping", &P::damping, "kg m^2/s", ">= 0 (c of eq. (36))"),
      number_key("torque_limit", &P::torque_limit, "N m", "> 0, .inf for none"),
  };
  return keys;
}

std::unique_ptr<RobotModel> siso_axis(const YamlNode& node, const std::string&) {
  SisoAxisParams p;
  read_keys(node, siso_axis_keys(), p, 1);
  if (auto err = p.validate()) node.fail(*err);
  return std::make_unique<SisoAxis>(p);
}

// `keys` followed by the saturation keys (control/anti_windup.hpp)
template <typename P>
std::vector<Key<P>> with_anti_windup(std::vector<Key<P>> keys) {
  for (auto& k : anti_windup_keys<P>(
           "none (default: the published law; the SPO is told the clipped command anyway) or "
           "clamp (the reaching operator D^(2-beta-alpha) is fed a held input)",
           false))
    keys.push_back(std::move(k));
  return keys;
}

constexpr const char* kDefaultPreset = "FFOTSMCSPO";  // the paper's proposed law

std::string preset_words() {
  std::string words;
  for (auto k : kWangPresets) words += (words.empty() ? "" : ", ") + std::string(k);
  return words;
}

// the keys after `preset`, whose defaults are the preset's (FFOTSMCSPO when absent)
const std::vector<Key<FfotsmcSpoParams>>& ffotsmc_spo_keys() {
  using P = FfotsmcSpoParams;
  static const std::vector<Key<P>> keys = with_anti_windup<P>({
      joint_key("beta", &P::beta, "-", "in (0.5, 1], order of the reaching law (Table 1)"),
      joint_key("alpha", &P::alpha, "-", "in (0, 1], order of the surface (Table 1)"),
      joint_key("r1", &P::r1, "-", "in (0, 1], terminal exponent of the surface (Table 1)"),
      joint_key("r2", &P::r2, "-", "in (0, 1], exponent of the reaching law (Table 1)"),
      joint_key("lambda1", &P::lambda1, "1/s^alpha", "> 0, surface slope"),
      joint_key("eta", &P::eta, "1/s", "> 0, eq. (14) and the SPO"),
      joint_key("k1", &P::k1, "1/s^beta", "> 0"),
      joint_key("k2", &P::k2, "", "> 0"),
      joint_key("k3", &P::k3, "rad/s^2", "> 0, switching gain"),
      joint_key("m_o", &P::m_o, "kg m^2", "> 0, M_o (identified inertia)"),
      joint_key("c_o", &P::c_o, "N m s/rad", ">= 0, C_o (identified damping)"),
      joint_key("g1", &P::g1, "rad/s", "> 0, SPO gain", "STAND-IN 10 eta^2 epsilon0"),
      joint_key("g2", &P::g2, "rad/s^2", "> 0, SPO gain", "STAND-IN 4 eta^2 g1"),
      joint_key("epsilon0", &P::epsilon0, "rad", "> 0, SPO boundary layer", "STAND-IN 1e-3"),
      enum_key("spo_method", &P::spo_method,
               {{"exact", SpoMethod::exact}, {"explicit_euler", SpoMethod::explicit_euler}},
               "the SPO's discretization"),
      enum_key(
          "spo_feed", &P::spo_feed,
          {{"hold", SpoFeed::hold}, {"linear", SpoFeed::linear}, {"quadratic", SpoFeed::quadratic}},
          "the SPO's input between samples"),
      integer_key("spo_substeps", &P::spo_substeps, "", "in [1, 1000], SPO steps per sample"),
      enum_key("memory", &P::memory,
               {{"window", FractionalMemory::window},
                {"full", FractionalMemory::full},
                {"fast", FractionalMemory::fast}},
               "the fractional operators' memory: the paper's (35) window, full GL, SOE"),
      integer_key("window_terms", &P::window_terms, "samples", ">= 1, N of the window", 1L),
      number_key("memory_duration", &P::memory_duration, "s",
                 "> 0, history full/fast are sized for"),
      number_key("fast_tolerance", &P::fast_tolerance, "-", "> 0, relative error of fast"),
      bool_key("model_feedforward", &P::model_feedforward,
               "NOT IN THE PAPER: tau = M(q) eta ubar + h(q, qdot) from the nominal model "
               "instead of (14); M_o, C_o unused"),
  });
  return keys;
}

std::unique_ptr<Controller> ffotsmc_spo(const YamlNode& node, const ControllerContext& ctx) {
  const Eigen::Index n = ctx.dof;
  const std::string preset = node.string("preset", kDefaultPreset);
  FfotsmcSpoParams p;
  if (auto err = FfotsmcSpoParams::preset(preset, n, p)) node.fail(*err);
  if (wants_plant_torque_limit(node)) p.torque_limit = plant_torque_limit(node, *ctx.nominal_model());
  read_keys(node, ffotsmc_spo_keys(), p, n);
  p.sample_time = ctx.sample_time;
  auto c = std::make_unique<FfotsmcSpoController>();
  if (auto err = c->configure(p, p.model_feedforward ? ctx.nominal_model() : nullptr))
    node.fail(*err);
  return c;
}

std::vector<KeyDoc> ffotsmc_spo_docs() {
  std::vector<KeyDoc> docs = {
      {"preset", kDefaultPreset, "", "one of " + preset_words() + "; sets beta, alpha, r1, r2"}};
  FfotsmcSpoParams defaults;
  (void)FfotsmcSpoParams::preset(kDefaultPreset, 1, defaults);  // a known preset: cannot fail
  for (auto& d : describe_keys(ffotsmc_spo_keys(), defaults)) docs.push_back(std::move(d));
  return docs;
}

}  // namespace

void register_wang2020(Registry& registry) {
  registry.add(PlantType{
      "siso_axis", "Wang 2020 eq. (36): m x'' + c x' = tau + d, one axis (analytic, RK4)",
      siso_axis, false, [] { return describe_keys(siso_axis_keys(), SisoAxisParams{}); }});
  registry.add(ControllerType{
      "ffotsmc_spo",
      "Wang 2020 eq. (27) with the SPO; preset SMCSPO | TSMCSPO | FOSMCSPO | FOTSMCSPO | "
      "FFOTSMCSPO (default)",
      ffotsmc_spo, ffotsmc_spo_docs,
      // what `robosmc tune` searches: the surface, reaching-law and switching gains over two
      // decades around the scenario's (eta also sets the SPO's stand-in g1, g2 when not given);
      // the preset's orders stay, since they are what tells the five laws apart
      {{"lambda1"}, {"eta"}, {"k1"}, {"k2"}, {"k3"}}});
}

}  // namespace robosmc::app
