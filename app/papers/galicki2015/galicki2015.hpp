#pragma once
/// \file
/// Galicki 2015: finite-time continuous TSM with the uniform robust exact differentiator.

#include <iosfwd>
#include <string>

#include "app/scenario/registry.hpp"

namespace robosmc::app {

/// Adds the paper's types to `registry`: plant edda, controllers galicki_tsm and first_order_smc
/// (registration.cpp).
void register_galicki2015(Registry& registry);

/// `robosmc reproduce galicki2015` into `out_dir` (reproduce.cpp); returns an exit status.
int reproduce_galicki2015(const std::string& out_dir, std::ostream& out, std::ostream& err);

}  // namespace robosmc::app
