// Galicki 2015: finite-time continuous TSM with the uniform robust exact differentiator: the plants, controllers and reproduction this paper adds to the tool.
#include "app/registry.hpp"

namespace robosmc::app {

RegistryPart galicki2015_registry() {
  RegistryPart part;
  return part;
}

}  // namespace robosmc::app
