#pragma once
/// \file
/// Every plant and controller type robosmc knows: the builtin ones (app/scenario/registry.hpp)
/// and each paper's. Its own library (robosmc_app_registry: registry.cpp and each
/// <paper>/registration.cpp, using the scenario room only), so that a program that reads
/// scenarios or runs campaigns links it without the reproductions (the fuzz targets, the
/// sanitizer passes' tests).

#include "app/scenario/registry.hpp"

namespace robosmc::app {

/// Registry::builtin() and every paper's plants and controllers, in a fixed order (builtin,
/// wang2020, galicki2015, ferrara2015). Built once.
const Registry& registry();

}  // namespace robosmc::app
