// `--set key=value` on a bundled scenario: each line of the input is one override (at most 8),
// applied to scenarios/basics/planar2_pd_vs_computed_torque.yaml, then limits.max_samples=20000.
// A Scenario or one ScenarioError, never another exception, a crash, a sanitizer report or a hang.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "app/scenario/limits.hpp"
#include "app/scenario/scenario.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace robosmc;
  static const std::string path =
      fuzz::scenario_path("basics", "planar2_pd_vs_computed_torque.yaml");
  static const std::string base = app::read_input_file(path, "scenario file");
  app::LoadOptions options;
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(lines, line) && options.overrides.size() < 8;)
    options.overrides.push_back(line);
  // the samples capped as in scenario_fuzz.cpp (last, so no line can raise it): the load-time
  // reference check walks every sample, ~85 ns each uninstrumented but ~4 us here, and
  // `sample_time=2e-6` alone took 9 s
  options.overrides.push_back("limits.max_samples=20000");
  try {
    app::load_scenario_text(base, path, fuzz::registry(), options);
  } catch (const app::ScenarioError&) {
  }
  return 0;
}
