#pragma once
/// \file
/// Ferrara & Incremona 2015: integral suboptimal second-order sliding mode.

#include <iosfwd>
#include <string>

#include "app/scenario/registry.hpp"

namespace robosmc::app {

/// Adds the paper's types to `registry`: plant comau_smart3, controllers inner_loop_pd, ssosm and
/// issosm (registration.cpp).
void register_ferrara2015(Registry& registry);

/// `robosmc reproduce ferrara2015` into `out_dir` (reproduce.cpp); returns an exit status.
int reproduce_ferrara2015(const std::string& out_dir, std::ostream& out, std::ostream& err);

}  // namespace robosmc::app
