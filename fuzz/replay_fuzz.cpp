// The replay file reader of `robosmc replay` (app/output/replay_file.hpp) on arbitrary bytes: a
// ReplayFile whose every sample reads back, or one ScenarioError naming the input, never another
// exception, a crash, a sanitizer report, an allocation beyond the stated limits or a hang. The
// scenario inside a valid file is not rebuilt (the scenario fuzzer covers that reader).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "app/output/replay_file.hpp"
#include "app/scenario/yaml_node.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace robosmc::app;
  try {
    const ReplayFile f(std::string(reinterpret_cast<const char*>(data), size), "fuzz.replay");
    robosmc::app::ReplaySample s = f.make_sample();
    for (std::uint64_t k = 0; k < f.samples(); ++k) {
      f.sample(k, s);
      if (static_cast<int>(s.status) >= robosmc::kStatusCount) std::abort();
    }
    if (f.header().dof == 0 || f.header().dof > kMaxReplayDof) std::abort();
  } catch (const ScenarioError& e) {
    if (std::string(e.what()).rfind("fuzz.replay: ", 0) != 0) std::abort();  // names the file
  }
  return 0;
}
