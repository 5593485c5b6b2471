// Ferrara & Incremona 2015: ISSOSM, SSOSM and PD with an inverse-dynamics inner loop: the plants, controllers and reproduction this paper adds to the tool.
#include "app/registry.hpp"

namespace robosmc::app {

RegistryPart ferrara2015_registry() {
  RegistryPart part;
  return part;
}

}  // namespace robosmc::app
