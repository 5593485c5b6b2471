#pragma once
/// \file
/// Everything robosmc knows: the builtin plant and controller types with each paper's
/// (app/papers/registry.hpp), and the papers' reproductions. Adding a paper = a folder
/// app/papers/<paper>/ (its registration and reproduction, declared in <paper>.hpp) and one line
/// in registry.cpp and one in catalog.cpp.

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "app/papers/ensemble.hpp"
#include "app/papers/registry.hpp"

namespace robosmc::app {

/// `robosmc reproduce PAPER`: runs the paper's bundled scenarios, prints its table with our numbers
/// beside the published ones and a verdict per claim, first for one run and then over the paper's
/// bundled ensemble (scenarios/campaigns/, app/papers/ensemble.hpp). Returns an exit status.
struct Reproduction {
  std::string paper;  ///< e.g. "wang2020"
  std::string description;
  std::function<int(const ReproduceOptions& options, std::ostream& out, std::ostream& err)> run;
  /// the study `reproduce PAPER --tuned` runs (a path under the bundled data,
  /// app/papers/fair_gains.hpp)
  std::string fair_gains_study;
};
const std::vector<Reproduction>& reproductions();

}  // namespace robosmc::app
