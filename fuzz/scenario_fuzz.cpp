// The scenario loader on arbitrary bytes: a Scenario or one ScenarioError, never another
// exception, a crash, a sanitizer report or a hang (docs/scenarios.md: "exit 2, one message").
// An exception of another type escapes and libFuzzer reports it as a crash. The input's samples
// are capped at 20000 (a --set of limits.max_samples, which the file cannot raise): the loader
// checks the reference at every sample (about 5 us each here, instrumented), and the fuzzer's
// time is better spent on parsing and building than on walking long references; an input over
// the cap gets its ScenarioError like any input over a limit.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/scenario/scenario.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace robosmc;
  static const std::string path = fuzz::scenario_path("basics", "fuzzed.yaml");
  try {
    app::load_scenario_text(std::string(reinterpret_cast<const char*>(data), size), path,
                            fuzz::registry(), {{"limits.max_samples=20000"}, {}});
  } catch (const app::ScenarioError&) {
  }
  return 0;
}
