#pragma once
/// \file
/// What the fuzz targets share: the bundled data's folders (inputs name their files relative to
/// them, as the bundled scenarios do) and the registry of every type robosmc knows.

#include <string>

#include "app/papers/registry.hpp"

namespace robosmc::fuzz {

/// A path in the source tree's scenario folder `folder`, as if the fuzzed text were a file there.
inline std::string scenario_path(const std::string& folder, const std::string& file) {
  return std::string(ROBOSMC_SOURCE_DIR) + "/scenarios/" + folder + "/" + file;
}

/// The registry every command uses (built once: libFuzzer calls a target millions of times).
inline const app::Registry& registry() {
  static const app::Registry& r = app::registry();
  return r;
}

}  // namespace robosmc::fuzz
