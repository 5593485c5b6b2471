// robosmc tune's evaluations on several threads (the ThreadSanitizer pass runs this): two threads
// give the one-thread search bit for bit, a small search so that it stays cheap under TSan.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "app/papers/registry.hpp"
#include "app/tune/tuner.hpp"
#include "support/one_link.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

TEST(TuneThreads, TwoThreadsGiveTheOneThreadSearch) {
  test::ScratchDir dir("tune_threads");
  const std::string scenario = (dir / "one_link.yaml").string();
  const std::string objective = (dir / "objective.yaml").string();
  std::ofstream(scenario) << test::one_link_scenario(
      "tune_threads", "  - {name: pd, type: pd, kp: 100.0, kd: 10.0}\n", 0.5, 0.5);
  std::ofstream(objective) << "training: {draws: 3, seed: 1}\nheld_out: {draws: 3, seed: 2}\n";
  TuneOptions o;
  o.scenario = scenario;
  o.controller = "pd";
  o.budget = 30;
  o.objective = objective;
  o.quiet = true;
  std::ostringstream err;
  o.out_dir = (dir / "one").string();
  const TuneResult one = tune(registry(), o, err);
  o.out_dir = (dir / "two").string();
  o.jobs = 2;
  const TuneResult two = tune(registry(), o, err);
  EXPECT_EQ(one.evaluations, 10u);
  EXPECT_EQ(two.tuned, one.tuned);
  EXPECT_EQ(two.best_so_far, one.best_so_far);
  EXPECT_EQ(two.tuned_held_out, one.tuned_held_out);
  EXPECT_LT(one.tuned_training, one.start_training);
}

}  // namespace
}  // namespace robosmc::app
