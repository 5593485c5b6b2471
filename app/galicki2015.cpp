// Galicki 2015: finite-time continuous TSM with the uniform robust exact differentiator: the
// plants, controllers and reproduction this paper adds to the tool.
#include "app/registry.hpp"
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

}  // namespace

RegistryPart galicki2015_registry() {
  RegistryPart part;
  part.plants.push_back({"edda",
                         "Galicki 2015's EDDA 2-DOF arm (analytic, RK4; theta is a STAND-IN, "
                         "NOTES.md §2)",
                         edda, false});
  return part;
}

}  // namespace robosmc::app
