// Scenario runs from several threads at once, one scenario each (what a `--jobs N` campaign
// does): each thread loads its own copy with the full registry and runs it without an output
// folder; every metric, status and count equals the serial run's bit for bit.
#include <gtest/gtest.h>

#include <latch>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "app/output/run_scenario.hpp"
#include "app/papers/registry.hpp"
#include "app/scenario/bundled_data.hpp"
#include "app/scenario/scenario.hpp"

namespace robosmc::app {
namespace {

constexpr int kThreads = 4;

// short runs: the bundled scenarios cut to 0.2 s
const std::vector<std::string> kShort = {"duration=0.2"};
const char* const kPlanar = "scenarios/basics/planar2_noise_delay_disturbance.yaml";
const char* const kPanda = "scenarios/wang2020/panda_7dof.yaml";
const char* const kComau = "scenarios/ferrara2015/comau_table1_held_noise.yaml";

// one field of one run, as its bytes
struct Field {
  std::string label;
  std::string bytes;
};

template <typename T>
concept Number = std::is_arithmetic_v<T>;

template <Number T>
std::string raw(T v) {
  return std::string(reinterpret_cast<const char*>(&v), sizeof v);
}

template <typename Derived>
std::string raw(const Eigen::DenseBase<Derived>& x) {
  const auto& d = x.derived();
  return raw(d.size()) + std::string(reinterpret_cast<const char*>(d.data()),
                                     sizeof(typename Derived::Scalar) * d.size());
}

// every field of robosmc::Metrics and the run's status, message and counts, per controller
std::vector<Field> fingerprint(const ScenarioRuns& runs) {
  std::vector<Field> f;
  f.push_back({"controllers", raw(runs.runs.size())});
  for (const ControllerRun& run : runs.runs) {
    const std::string c = run.controller + ".";
    const RunResult& r = run.result;
    const Metrics& m = r.metrics;
    f.push_back({c + "status", std::string(to_string(r.status))});
    f.push_back({c + "message", r.message});
    f.push_back({c + "samples", raw(run.samples)});
    f.push_back({c + "mae", raw(m.mae)});
    f.push_back({c + "rms_norm", raw(m.rms_norm)});
    f.push_back({c + "max_abs", raw(m.max_abs)});
    f.push_back({c + "final_abs", raw(m.final_abs)});
    f.push_back({c + "settling_time", raw(m.settling_time)});
    f.push_back({c + "chattering", raw(m.chattering)});
    f.push_back({c + "control_energy", raw(m.control_energy)});
    f.push_back({c + "mae_task", m.mae_task ? raw(*m.mae_task) : std::string("none")});
    f.push_back({c + "metrics.samples", raw(m.samples)});
    f.push_back({c + "invalid_samples", raw(m.invalid_samples)});
    f.push_back({c + "saturated_samples", raw(r.saturated_samples)});
    f.push_back({c + "input_not_finite", raw(r.input_not_finite)});
    f.push_back({c + "output_not_finite", raw(r.output_not_finite)});
  }
  return f;
}

std::vector<Field> load_and_run(const std::string& scenario,
                                const std::vector<std::string>& overrides = kShort) {
  Scenario sc = load_scenario(bundled_path(scenario), registry(), {overrides, {}});
  return fingerprint(run_controllers(sc, nullptr, false));
}

// "" when equal, else the first field that differs
std::string difference(const std::vector<Field>& got, const std::vector<Field>& expected) {
  if (got.size() != expected.size())
    return std::to_string(got.size()) + " fields, expected " + std::to_string(expected.size());
  for (std::size_t i = 0; i < got.size(); ++i)
    if (got[i].label != expected[i].label || got[i].bytes != expected[i].bytes)
      return got[i].label + " differs";
  return "";
}

// thread t loads and runs scenarios[t % size], all released together by a latch
void expect_parallel_equals_serial(const std::vector<std::string>& scenarios) {
  std::vector<std::vector<Field>> expected;
  for (const auto& s : scenarios) expected.push_back(load_and_run(s));
  for (const auto& e : expected) ASSERT_GT(e.size(), 1u);

  std::vector<std::vector<Field>> got(kThreads);
  std::vector<std::string> errors(kThreads);
  std::latch start(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      start.arrive_and_wait();
      try {
        got[t] = load_and_run(scenarios[t % scenarios.size()]);
      } catch (const std::exception& e) {
        errors[t] = e.what();
      }
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    const std::string& s = scenarios[t % scenarios.size()];
    EXPECT_EQ(errors[t], "") << "thread " << t << ", " << s;
    EXPECT_EQ(difference(got[t], expected[t % scenarios.size()]), "")
        << "thread " << t << ", " << s;
  }
}

TEST(ParallelRuns, AnalyticPlanarArmWithNoiseDelayAndDisturbance) {
  expect_parallel_equals_serial({kPlanar});
}

TEST(ParallelRuns, TheFingerprintSeesAnotherSeed) {
  // the comparison is not vacuous: another noise seed changes the metrics' bits
  EXPECT_NE(difference(load_and_run(kPlanar, {"duration=0.2", "seed=43"}), load_and_run(kPlanar)),
            "");
}

TEST(ParallelRuns, MujocoPandaWithEveryWang2020Controller) {
  expect_parallel_equals_serial({kPanda});
}

TEST(ParallelRuns, ComauWithHeldNoise) {
  expect_parallel_equals_serial({kComau});
}

TEST(ParallelRuns, DifferentScenariosAtOnce) {
  // a campaign's mix: MuJoCo loads in one thread while others step analytic plants
  expect_parallel_equals_serial({kPanda, kPlanar, kComau});
}

}  // namespace
}  // namespace robosmc::app
