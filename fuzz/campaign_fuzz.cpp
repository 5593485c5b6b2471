// The campaign file reader on arbitrary bytes, as if the text were a file in scenarios/campaigns
// (so `scenario: ../compare/edda.yaml` finds the bundled scenario): a Campaign or one
// ScenarioError, never another exception, a crash, a sanitizer report or a hang. Planning a run
// of an accepted campaign must not throw anything but ScenarioError either.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/campaign/campaign_file.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace robosmc;
  static const std::string path = fuzz::scenario_path("campaigns", "fuzzed.yaml");
  try {
    const app::Campaign campaign = app::load_campaign_text(
        std::string(reinterpret_cast<const char*>(data), size), path, fuzz::registry());
    app::plan_run(campaign, campaign.runs() - 1);
  } catch (const app::ScenarioError&) {
  }
  return 0;
}
