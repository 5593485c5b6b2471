#pragma once
/// \file
/// The smallest scenario node of each registered controller type, for the tests that build every
/// type: `{type: T}` (its defaults), and for `switch`, which has no default controllers, a PD
/// then computed torque from the fifth sample at 1 kHz on.

#include <yaml-cpp/yaml.h>

#include <string>

namespace robosmc::test {

inline YAML::Node controller_node(const std::string& type) {
  YAML::Node node;
  node["type"] = type;
  if (type == "switch") {
    node["first"]["type"] = "pd";
    node["then"]["type"] = "computed_torque";
    node["at"] = 0.005;
  }
  return node;
}

}  // namespace robosmc::test
