#pragma once
/// \file
/// The field's standard sliding-mode baselines as scenario types (part of Registry::builtin()):
/// super_twisting, adaptive_super_twisting, boundary_layer_smc and adaptive_smc
/// (docs/controllers.md). first_order_smc, their textbook parent, is registered with Galicki
/// 2015, whose baseline it is.

#include "app/scenario/registry.hpp"

namespace robosmc::app {

void register_smc_baselines(Registry& registry);

}  // namespace robosmc::app
