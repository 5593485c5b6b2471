#pragma once
/// \file
/// robosmc tune's search space, inside the tune room (tuner.hpp has the command): the dimensions
/// a scenario's controller gives the gains its type declares (TuneDimension), the unit cube the
/// optimizer sees, and the gains written back into a scenario tree.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "app/scenario/registry.hpp"
#include "app/tune/tuner.hpp"

namespace robosmc::app {

/// The dimensions of `o.controller` in `scenario` (a parsed copy): each declared gain's scalar,
/// list elements or list factor (TuneObjective::list_gains), with its checked range. Throws
/// ScenarioError naming the key and the rule.
std::vector<TuneDimension> search_space(const Registry& registry, const TuneOptions& o,
                                        const TuneObjective& objective, YAML::Node scenario);

/// Writes the gains `x` into the scenario tree's controller named `controller`.
void apply_gains(YAML::Node& tree, const std::string& controller,
                 const std::vector<TuneDimension>& dims, const std::vector<double>& x);

/// u in [0, 1] (clamped) to the gain, and back: log(x) or x mapped linearly onto the range.
double to_gain(const TuneDimension& d, double u);
double to_unit(const TuneDimension& d, double x);

/// "[x0, x1, …]" with 17 digits: the records' key of a set of gains.
std::string gains_text(const std::vector<double>& x);

/// A scenario tree as YAML text, doubles with 17 digits.
std::string emit_scenario(const YAML::Node& tree);

}  // namespace robosmc::app
