// Wang et al. 2020: FFOTSMC family with the sliding perturbation observer: the plants, controllers
// and reproduction this paper adds to the tool.
#include <ostream>
#include <string>

#include "app/registry.hpp"
#include "robosmc/control/ffotsmc_spo.hpp"
#include "robosmc/model/siso_axis.hpp"

namespace robosmc::app {

// app/wang2020_reproduce.cpp
int reproduce_wang2020(const std::string& out_dir, std::ostream& out, std::ostream& err);

namespace {

std::unique_ptr<RobotModel> siso_axis(const YamlNode& node, const std::string&) {
  SisoAxisParams p;
  p.mass = node.number("mass", p.mass);
  p.damping = node.number("damping", p.damping);
  p.torque_limit = node.number("torque_limit", p.torque_limit);
  if (auto err = p.validate()) node.fail(*err);
  return std::make_unique<SisoAxis>(p);
}

std::unique_ptr<Controller> ffotsmc_spo(const YamlNode& node, const ControllerContext& ctx) {
  const Eigen::Index n = ctx.dof;
  const std::string preset = node.string("preset", "FFOTSMCSPO");
  FfotsmcSpoParams p;
  if (auto err = FfotsmcSpoParams::preset(preset, n, p)) node.fail(*err);
  p.beta = node.vector("beta", n, p.beta);
  p.alpha = node.vector("alpha", n, p.alpha);
  p.r1 = node.vector("r1", n, p.r1);
  p.r2 = node.vector("r2", n, p.r2);
  p.lambda1 = node.vector("lambda1", n, p.lambda1);
  p.eta = node.vector("eta", n, p.eta);
  p.k1 = node.vector("k1", n, p.k1);
  p.k2 = node.vector("k2", n, p.k2);
  p.k3 = node.vector("k3", n, p.k3);
  p.m_o = node.vector("m_o", n, p.m_o);
  p.c_o = node.vector("c_o", n, p.c_o);
  p.g1 = node.vector("g1", n, Vector());
  p.g2 = node.vector("g2", n, Vector());
  p.epsilon0 = node.vector("epsilon0", n, Vector());
  p.torque_limit = node.vector("torque_limit", n, Vector());
  const std::string method = node.string("spo_method", "exact");
  if (method == "exact")
    p.spo_method = SpoMethod::exact;
  else if (method == "explicit_euler")
    p.spo_method = SpoMethod::explicit_euler;
  else
    node.fail("spo_method", "expected exact or explicit_euler, got '" + method + "'");
  const std::string feed = node.string("spo_feed", "quadratic");
  if (feed == "hold")
    p.spo_feed = SpoFeed::hold;
  else if (feed == "linear")
    p.spo_feed = SpoFeed::linear;
  else if (feed == "quadratic")
    p.spo_feed = SpoFeed::quadratic;
  else
    node.fail("spo_feed", "expected hold, linear or quadratic, got '" + feed + "'");
  p.spo_substeps = static_cast<int>(node.integer("spo_substeps", 1));
  const std::string memory = node.string("memory", "window");
  if (memory == "window")
    p.memory = FractionalMemory::window;
  else if (memory == "full")
    p.memory = FractionalMemory::full;
  else if (memory == "fast")
    p.memory = FractionalMemory::fast;
  else
    node.fail("memory", "expected window, full or fast, got '" + memory + "'");
  const long terms = node.integer("window_terms", 50);
  if (terms < 1) node.fail("window_terms", "must be >= 1");
  p.window_terms = static_cast<std::size_t>(terms);
  p.memory_duration = node.number("memory_duration", p.memory_duration);
  p.fast_tolerance = node.number("fast_tolerance", p.fast_tolerance);
  p.sample_time = ctx.sample_time;
  auto c = std::make_unique<FfotsmcSpoController>();
  if (auto err = c->configure(p)) node.fail(*err);
  return c;
}

}  // namespace

RegistryPart wang2020_registry() {
  RegistryPart part;
  part.plants.push_back({"siso_axis",
                         "Wang 2020 eq. (36): m x'' + c x' = tau + d, one axis (analytic, RK4)",
                         siso_axis, false});
  part.controllers.push_back(
      {"ffotsmc_spo",
       "Wang 2020 eq. (27) with the SPO; preset SMCSPO | TSMCSPO | FOSMCSPO | FOTSMCSPO | "
       "FFOTSMCSPO (default)",
       ffotsmc_spo});
  part.reproductions.push_back(
      {"wang2020",
       "FFOTSMC family with the SPO: SISO axis (§4.1) and 7-DOF arm Table 2 (§4.2)",
       reproduce_wang2020});
  return part;
}

}  // namespace robosmc::app
