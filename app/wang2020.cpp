// Wang et al. 2020: FFOTSMC family with the sliding perturbation observer: the plants, controllers and reproduction this paper adds to the tool.
#include "app/registry.hpp"

namespace robosmc::app {

RegistryPart wang2020_registry() {
  RegistryPart part;
  return part;
}

}  // namespace robosmc::app
