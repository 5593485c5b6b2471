// Ferrara & Incremona 2015: ISSOSM, SSOSM and PD with an inverse-dynamics inner loop: the plants,
// controllers and reproduction this paper adds to the tool.
#include "app/registry.hpp"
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

}  // namespace

RegistryPart ferrara2015_registry() {
  RegistryPart part;
  part.plants.push_back(
      {"comau_smart3",
       "COMAU SMART3-S2, 3 vertical-plane joints, STAND-IN parameters (Ferrara 2015; RK4)",
       comau_smart3, false});
  return part;
}

}  // namespace robosmc::app
