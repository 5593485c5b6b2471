#include "app/bench/bench.hpp"

#include <yaml-cpp/yaml.h>



#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/bench/fractional_cost.hpp"
#include "app/bench/sim_loops.hpp"
#include "app/bench/timing.hpp"
#include "app/bench/update_cases.hpp"
#include "app/output/output_folder.hpp"
#include "app/output/table.hpp"
#include "app/papers/catalog.hpp"
#include "app/scenario/bundled_data.hpp"
#include "app/scenario/exit_status.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

using bench_timing::Clock;
using bench_timing::median;
using bench_timing::PinnedThread;
using bench_timing::quantile;
using bench_timing::seconds_since;
using bench_timing::thread_cpu_s;

constexpr double kUpdateTargetUs = 2.0;      // median update() on 7 DOF [µs]
constexpr double kTailTargetUs = 3.0;        // 99.9th percentile of FFOTSMCSPO on 7 DOF [µs]
constexpr double kOverheadTarget = 1.2;      // robosmc / bare MuJoCo [-]
constexpr double kRealTimeTarget = 10000.0;  // simulated s per wall-clock s [-]

using bench_cases::panda_file;

std::string verdict(bool met) {
  return met ? "met" : "NOT met";
}

// ---- update() ----------------------------------------------------------------------------------

using bench_cases::UpdateCase;

/// Call times [µs] and when each call started [ms since the first].
struct CallTimes {
  std::vector<double> us, start_ms;
};

/// Times `calls` calls of `call(k)` after `warmup` untimed ones, each alone (steady_clock).
template <typename Call>
CallTimes time_calls(int warmup, int calls, Call call) {
  CallTimes t;
  t.us.reserve(static_cast<std::size_t>(calls));
  t.start_ms.reserve(static_cast<std::size_t>(calls));
  Clock::time_point first{};
  for (int k = 0; k < warmup + calls; ++k) {
    const Clock::time_point start = Clock::now();
    call(k);
    const Clock::time_point stop = Clock::now();
    if (k < warmup) continue;
    if (k == warmup) first = start;
    t.us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    t.start_ms.push_back(std::chrono::duration<double, std::milli>(start - first).count());
  }
  return t;
}

/// Median, tail and the slow calls (over 5× the median): how many, and the median wall-clock gap
/// between them — a gap of 1 ms (or 4 ms) is the kernel's timer tick interrupting the call.
nlohmann::json tail_figures(const CallTimes& t) {
  const double med = median(t.us);
  std::vector<double> slow_starts, gaps;
  for (std::size_t k = 0; k < t.us.size(); ++k)
    if (t.us[k] > 5.0 * med) slow_starts.push_back(t.start_ms[k]);
  for (std::size_t i = 1; i < slow_starts.size(); ++i)
    gaps.push_back(slow_starts[i] - slow_starts[i - 1]);
  return {{"median_us", med},
          {"p99_us", quantile(t.us, 0.99)},
          {"p999_us", quantile(t.us, 0.999)},
          {"max_us", *std::max_element(t.us.begin(), t.us.end())},
          {"slow_calls", slow_starts.size()},
          {"slow_calls_per_ms", static_cast<double>(slow_starts.size()) / std::max(t.start_ms.back(), 1e-9)},
          {"slow_gap_median_ms", gaps.empty() ? 0.0 : median(gaps)}};
}

/// update() along a sinusoidal reference about `q0` with a small tracking error (the tracking
/// phase of bench_cases::UpdateInput).
CallTimes time_updates(Controller& c, const Vector& q0, double h, int warmup, int calls) {
  bench_cases::UpdateInput in(q0.size());
  Vector tau(q0.size());
  in.x.q = q0;
  c.reset(in.x, 0.0);
  return time_calls(warmup, calls, [&](int k) {
    in.set(q0, h, k, 0.0);
    (void)c.update({in.t, in.x, in.r}, tau);  // timed only: the status is not what is measured
  });
}

nlohmann::json measure_update(const UpdateCase& u, int warmup, int calls) {
  auto c = bench_cases::make_controller(u);
  const Eigen::Index n = c->dof();
  const Vector q0 = bench_cases::start_position(n);
  const PinnedThread pin;
  nlohmann::json j = {{"controller", u.type}, {"variant", u.variant},
                      {"plant", u.plant},     {"dof", n},
                      {"sample_time_s", u.sample_time}, {"calls", calls},
                      {"pinned", pin.pinned()}};
  j.update(tail_figures(time_updates(*c, q0, u.sample_time, warmup, calls)));
  if (n == 7) {
    j["target_median_us"] = kUpdateTargetUs;
    j["target_met"] = j["median_us"].get<double>() < kUpdateTargetUs;
  }
  if (n == 7 && u.type == "ffotsmc_spo") {
    j["target_p999_us"] = kTailTargetUs;
    j["target_p999_met"] = j["p999_us"].get<double>() <= kTailTargetUs;
  }
  return j;
}

/// The machine's own tail: a fixed arithmetic workload of about the 7-DOF laws' median (no memory
/// traffic, no calls, the same instructions every time) timed as update() is. What its p99.9
/// exceeds its median by, no code path can be blamed for.
nlohmann::json measure_machine_tail(int warmup, int calls) {
  const PinnedThread pin;
  volatile double seed = 1.0;
  double x = seed;
  const CallTimes t = time_calls(warmup, calls, [&](int) {
    for (int i = 0; i < 160; ++i) x = std::sqrt(x + 1.0);  // ~1 µs of dependent square roots
  });
  seed = x;
  nlohmann::json j = {{"workload", "160 dependent square roots"}, {"calls", calls},
                      {"pinned", pin.pinned()}};
  j.update(tail_figures(t));
  return j;
}

// ---- simulation --------------------------------------------------------------------------------

/// Wall-clock seconds of the bare loop and the closed loop, alternated `reps` times (medians).
nlohmann::json measure_overhead(bool computed_torque, double duration, int reps) {
  const std::string file = panda_file();
  bench::BareMujocoLoop bare(file);
  bench::PandaClosedLoop closed;
  if (auto e = closed.configure(file, duration, computed_torque))
    throw std::runtime_error(e->message);
  bare.run(duration);  // warm-up
  const RunResult first = closed.run();
  if (first.status != RunStatus::ok) throw std::runtime_error("Panda closed loop failed");
  // the closed loop's own torques through bare MuJoCo: the same physics, nothing around it
  const Matrix torques = bench::applied_torques(first);
  bare.replay(torques);
  std::vector<double> bare_s, closed_s, bare_cpu, closed_cpu, replay_s, replay_cpu;
  for (int i = 0; i < reps; ++i) {
    Clock::time_point start = Clock::now();
    double cpu = thread_cpu_s();
    bare.run(duration);
    bare_s.push_back(seconds_since(start));
    bare_cpu.push_back(thread_cpu_s() - cpu);
    start = Clock::now();
    cpu = thread_cpu_s();
    bare.replay(torques);
    replay_s.push_back(seconds_since(start));
    replay_cpu.push_back(thread_cpu_s() - cpu);
    start = Clock::now();
    cpu = thread_cpu_s();
    const RunResult r = closed.run();
    closed_s.push_back(seconds_since(start));
    closed_cpu.push_back(thread_cpu_s() - cpu);
    if (r.status != RunStatus::ok) throw std::runtime_error("Panda closed loop: " + r.message);
  }
  const double b = median(bare_s), s = median(closed_s), rp = median(replay_s);
  return {{"controller", computed_torque ? "computed_torque (sinusoid)" : "pd (hold)"},
          {"integrator", "MuJoCo RK4, 1 ms, 1 kHz control"},
          {"simulated_s", duration},
          {"repetitions", reps},
          {"bare_mujoco_s", b},
          {"robosmc_s", s},
          {"ratio", s / b},
          {"bare_mujoco_cpu_s", median(bare_cpu)},
          {"robosmc_cpu_s", median(closed_cpu)},
          {"cpu_ratio", median(closed_cpu) / median(bare_cpu)},
          {"replay_s", rp},
          {"replay_ratio", s / rp},
          {"replay_cpu_ratio", median(closed_cpu) / median(replay_cpu)},
          {"replay_target_met", s / rp < kOverheadTarget},
          {"target_ratio", kOverheadTarget},
          {"target_met", s / b < kOverheadTarget}};
}

/// Median wall-clock and CPU seconds of `reps` calls of `run` after one warm-up call.
template <typename Run>
std::pair<double, double> time_runs(int reps, Run run) {
  std::vector<double> wall, cpu;
  for (int i = 0; i < reps + 1; ++i) {
    const Clock::time_point start = Clock::now();
    const double cpu_start = thread_cpu_s();
    run();
    if (i == 0) continue;
    wall.push_back(seconds_since(start));
    cpu.push_back(thread_cpu_s() - cpu_start);
  }
  return {median(wall), median(cpu)};
}

/// Largest |q_i| difference [rad] between two runs' logged joint positions.
double max_q_difference(const RunResult& a, const RunResult& b) {
  const Eigen::Index n = (a.log.data.cols() - 1) / 4, rows = std::min(a.log.data.rows(), b.log.data.rows());
  double worst = 0.0;
  for (Eigen::Index k = 0; k < rows; ++k)
    for (Eigen::Index i = 0; i < n; ++i)
      worst = std::max(worst, std::abs(a.log.data(k, 1 + 4 * i) - b.log.data(k, 1 + 4 * i)));
  return worst;
}

/// The real-time factor of an analytic plant: the closed loop (PD hold at 1 kHz, metrics and log
/// included) and the plant alone (Plant::advance, zero torque), by dopri5 at 1e-10 (the
/// scenarios' default) and by RK4 at its default 10 substeps and at one per 1 ms sample, with
/// each one's accuracy: the largest joint-position difference of the closed loop from a reference
/// by dopri5 at 1e-13 with steps of at most h/50.
nlohmann::json measure_real_time(const std::string& plant_yaml, double duration, int reps) {
  const YamlNode plant_node(YAML::Load(plant_yaml), "plant", "bench");
  const std::string type = plant_node.string("type");
  const Eigen::Index n = registry().make_plant(plant_node, "")->dof();
  using Type = AnalyticIntegrator::Type;
  auto make_plant = [&](const AnalyticIntegrator& integrator) {
    auto plant = registry().make_plant(plant_node, "");
    if (auto* analytic = dynamic_cast<AnalyticPlant*>(plant.get()))
      if (auto e = analytic->set_integrator(integrator))
        throw std::runtime_error(type + ": " + e->message);
    return plant;
  };
  auto closed_loop = [&](const AnalyticIntegrator& integrator, int substeps) {
    auto loop = std::make_unique<bench::PdHoldLoop>();
    if (auto e = loop->configure(make_plant(integrator), JointState(n), Vector::Constant(n, 0.3),
                                 duration, 200.0, 20.0, substeps))
      throw std::runtime_error(type + ": " + e->message);
    return loop;
  };
  auto run_ok = [&](bench::PdHoldLoop& loop) {
    RunResult r = loop.run();
    if (r.status != RunStatus::ok) throw std::runtime_error(type + ": " + r.message);
    return r;
  };
  nlohmann::json j = {{"plant", type},
                      {"dof", n},
                      {"integrator", "dopri5 (1e-10) and RK4, PD hold at 1 kHz"},
                      {"reference", "dopri5 at 1e-13, steps <= h/50"},
                      {"simulated_s", duration},
                      {"repetitions", reps}};
  auto fine_loop = closed_loop({Type::dopri5, 1e-13}, 50);
  const RunResult fine = run_ok(*fine_loop);
  struct Row {
    const char* key;
    AnalyticIntegrator integrator;
    int substeps;
  };
  for (const Row& row :
       {Row{"dopri5", {Type::dopri5, 1e-10}, 1}, Row{"default_substeps", {Type::rk4, 1e-10}, 10},
        Row{"one_substep", {Type::rk4, 1e-10}, 1}}) {
    auto loop = closed_loop(row.integrator, row.substeps);
    const RunResult r = run_ok(*loop);
    const auto [wall, cpu] = time_runs(reps, [&] { run_ok(*loop); });
    bench::PlantAloneLoop alone;
    if (auto e = alone.configure(make_plant(row.integrator), JointState(n), row.substeps))
      throw std::runtime_error(type + ": " + e->message);
    double sink = 0.0;
    const auto [alone_wall, alone_cpu] = time_runs(reps, [&] { sink += alone.run(duration); });
    (void)alone_cpu;
    // derivative evaluations of one run of the plant alone (RK4: 4 per substep)
    const double evaluations =
        row.integrator.type == Type::dopri5
            ? static_cast<double>(alone.plant().integrator_counts().evaluations)
            : 4000.0 * row.substeps * duration;
    j[row.key] = {{"integrator", row.integrator.type == Type::dopri5 ? "dopri5 (1e-10)" : "rk4"},
                  {"substeps", row.substeps},
                  {"wall_s", wall},
                  {"cpu_s", cpu},
                  {"real_time_factor", duration / wall},
                  {"plant_alone_wall_s", alone_wall},
                  {"plant_alone_real_time_factor", duration / alone_wall},
                  {"derivative_evaluations_per_simulated_s", evaluations / duration},
                  {"ns_per_derivative_plant_alone", 1e9 * alone_wall / evaluations},
                  {"max_q_error_vs_reference_rad", max_q_difference(r, fine)},
                  {"sink", std::isfinite(sink)}};
  }
  // the figure with the target: the closed loop as a scenario runs it (dopri5)
  const auto& d = j["dopri5"];
  j["wall_s"] = d["wall_s"];
  j["cpu_s"] = d["cpu_s"];
  j["real_time_factor"] = d["real_time_factor"];
  j["target_real_time_factor"] = kRealTimeTarget;
  j["target_met"] = d["real_time_factor"].get<double>() > kRealTimeTarget;
  return j;
}

// ---- table -------------------------------------------------------------------------------------

void print_table(const nlohmann::json& j, std::ostream& out) {
  char line[256];
  out << "update() time, each call timed alone (steady_clock), " << j["update_calls"].get<int>()
      << " calls after " << j["update_warmup"].get<int>()
      << " warm-up, the thread pinned to one CPU; max includes preemption on a shared machine\n";
  std::snprintf(line, sizeof(line), "  %-23s %-40s %-17s %10s %10s %10s %8s %7s  %s\n",
                "controller", "variant", "plant", "median us", "p99.9 us", "max us", "slow/ms",
                "gap ms", "target (7 DOF: median < 2 us; FFOTSMCSPO p99.9 <= 3 us)");
  out << line;
  auto row = [&](const nlohmann::json& u, const std::string& controller,
                 const std::string& variant, const std::string& plant, const std::string& target) {
    std::snprintf(line, sizeof(line), "  %-23s %-40s %-17s %10s %10s %10s %8s %7s  %s\n",
                  controller.c_str(), variant.c_str(), plant.c_str(),
                  format_fixed(u["median_us"].get<double>(), 3).c_str(),
                  format_fixed(u["p999_us"].get<double>(), 2).c_str(),
                  format_fixed(u["max_us"].get<double>(), 1).c_str(),
                  format_fixed(u["slow_calls_per_ms"].get<double>(), 2).c_str(),
                  format_fixed(u["slow_gap_median_ms"].get<double>(), 3).c_str(), target.c_str());
    out << line;
  };
  for (const auto& u : j["update"]) {
    std::string target = u.contains("target_met") ? verdict(u["target_met"].get<bool>()) : "-";
    if (u.contains("target_p999_met"))
      target += ", p99.9 " + verdict(u["target_p999_met"].get<bool>());
    row(u, u["controller"].get<std::string>(), u["variant"].get<std::string>(),
        u["plant"].get<std::string>(), target);
  }
  const auto& m = j["machine_tail"];
  row(m, "(the machine)", m["workload"].get<std::string>(), "-", "-");
  out << "  slow/ms: calls over 5x their median per ms of wall clock; gap: the median time between "
         "them (1 ms: the kernel's timer tick). The machine row times a workload of the same "
         "instructions every call: its p99.9 is the floor any code's p99.9 meets here\n";
  const auto& f = j["fractional"][0];
  out << "\nfractional operator of a 7-DOF law: " << f["operator"].get<std::string>()
      << "; ns per update of all 7 channels (median of batches); fast memory at 1e-6, "
      << f["exponentials"].get<std::size_t>() << " exponentials per channel\n";
  std::snprintf(line, sizeof(line), "  %12s %10s %15s %15s %11s  %-22s %s\n", "full memory",
                "window 50", "7 SoeOperators", "bank portable",
                ("bank " + f["kernel"].get<std::string>()).c_str(), "full / bank (>= 200)",
                "bank / window (<= 1.5)");
  out << line;
  std::snprintf(line, sizeof(line), "  %12s %10s %15s %15s %11s  %-22s %s\n",
                format_fixed(f["full_memory_ns"].get<double>(), 0).c_str(),
                format_fixed(f["window50_ns"].get<double>(), 1).c_str(),
                format_fixed(f["soe_operators_ns"].get<double>(), 1).c_str(),
                format_fixed(f["soe_bank_portable_ns"].get<double>(), 1).c_str(),
                format_fixed(f["soe_bank_ns"].get<double>(), 1).c_str(),
                (format_fixed(f["full_over_bank"].get<double>(), 0) + " " +
                 verdict(f["target_met"].get<bool>()))
                    .c_str(),
                (format_fixed(f["bank_over_window"].get<double>(), 2) + " " +
                 verdict(f["target_window_met"].get<bool>()))
                    .c_str());
  out << line;
  out << "\nsimulation overhead on the Panda (robosmc closed loop / bare MuJoCo, same length and "
         "integrator; medians of alternated runs; the target is on wall-clock time; the CPU ratio, "
         "from this thread's CPU time, is less disturbed by other processes)\n";
  out << "  bare s: MuJoCo holding the arm at rest (gravity compensation); replay s: MuJoCo alone "
         "stepping the closed loop's own torques (the same states, so the same physics cost)\n";
  std::snprintf(line, sizeof(line), "  %-28s %6s %9s %10s %8s %10s  %-15s %9s %8s  %s\n",
                "closed loop", "sim s", "bare s", "robosmc s", "ratio", "CPU ratio",
                "target (< 1.2)", "replay s", "ratio", "vs replay");
  out << line;
  for (const auto& o : j["simulation_overhead"]) {
    std::snprintf(line, sizeof(line), "  %-28s %6s %9s %10s %8s %10s  %-15s %9s %8s  %s\n",
                  o["controller"].get<std::string>().c_str(),
                  format_fixed(o["simulated_s"].get<double>(), 1).c_str(),
                  format_fixed(o["bare_mujoco_s"].get<double>(), 4).c_str(),
                  format_fixed(o["robosmc_s"].get<double>(), 4).c_str(),
                  format_fixed(o["ratio"].get<double>(), 3).c_str(),
                  format_fixed(o["cpu_ratio"].get<double>(), 3).c_str(),
                  verdict(o["target_met"].get<bool>()).c_str(),
                  format_fixed(o["replay_s"].get<double>(), 4).c_str(),
                  format_fixed(o["replay_ratio"].get<double>(), 3).c_str(),
                  verdict(o["replay_target_met"].get<bool>()).c_str());
    out << line;
  }
  out << "\nreal-time factor of the analytic plants (simulated s / wall-clock s): the closed loop "
         "(PD hold at 1 kHz, metrics and log included; the target is on the dopri5 figure, the "
         "scenarios' default) and the plant alone (Plant::advance, zero torque), by dopri5 at "
         "1e-10 and by RK4 at 10 and 1 substeps per 1 ms sample; q error: largest |q| difference "
         "of the closed loop from dopri5 at 1e-13 with steps <= h/50\n";
  std::snprintf(line, sizeof(line), "  %-14s %4s %-15s %13s %13s %11s %12s  %s\n", "plant", "dof",
                "integrator", "closed loop x", "plant alone x", "ns / deriv.", "q error rad",
                "target (> 10,000x)");
  out << line;
  for (const auto& r : j["real_time_factor"])
    for (const char* key : {"dopri5", "default_substeps", "one_substep"}) {
      const auto& v = r[key];
      const bool main = std::string(key) == "dopri5";
      const std::string integrator = main ? v["integrator"].get<std::string>()
                                          : "rk4 x" + std::to_string(v["substeps"].get<int>());
      std::snprintf(line, sizeof(line), "  %-14s %4d %-15s %13s %13s %11s %12.1e  %s\n",
                    main ? r["plant"].get<std::string>().c_str() : "", r["dof"].get<int>(),
                    integrator.c_str(),
                    format_fixed(v["real_time_factor"].get<double>(), 0).c_str(),
                    format_fixed(v["plant_alone_real_time_factor"].get<double>(), 0).c_str(),
                    format_fixed(v["ns_per_derivative_plant_alone"].get<double>(), 1).c_str(),
                    v["max_q_error_vs_reference_rad"].get<double>(),
                    main ? verdict(r["target_met"].get<bool>()).c_str() : "-");
      out << line;
    }
  out << "\ntargets: " << j["targets_met"].get<int>() << " of " << j["targets"].get<int>() << " met"
      << (j["quick"].get<bool>() ? " (--quick: short run, rough figures)" : "") << '\n';
}

}  // namespace

int run_bench(const BenchOptions& options, std::ostream& out, std::ostream& err,
              nlohmann::json* result) {
  if (!options.json_file.empty()) {  // checked first: a bad path fails before a minute of measuring
    const fs::path target = fs::absolute(options.json_file);
    std::error_code ec;
    if (!fs::is_directory(target.parent_path(), ec) || fs::is_directory(target, ec)) {
      err << "robosmc bench: cannot write " << options.json_file << '\n';
      return kExitBadInput;
    }
  }
  const int warmup = options.quick ? 200 : 2000;
  const int calls = options.quick ? 2000 : 1'000'000;  // the tail needs 10^6 (issue 13 item 6)
  const double sim_s = options.quick ? 0.5 : 5.0;
  const int reps = options.quick ? 1 : 5;
  nlohmann::json j = {{"quick", options.quick},
                      {"update_warmup", warmup},
                      {"update_calls", calls},
                      {"note",
                       "times as measured on this machine; update() max includes "
                       "preemption and one steady_clock read"}};
  try {
    j["update"] = nlohmann::json::array();
    for (const UpdateCase& u : bench_cases::update_cases())
      j["update"].push_back(measure_update(u, warmup, calls));
    j["machine_tail"] = measure_machine_tail(warmup, calls);
    j["simulation_overhead"] = {measure_overhead(true, sim_s, reps),
                                measure_overhead(false, sim_s, reps)};
    j["real_time_factor"] = nlohmann::json::array();
    j["fractional"] = nlohmann::json::array({measure_fractional_operator(options.quick)});
    const std::string planar = "{type: planar_arm, lengths: [0.5, 0.5, 0.5], masses: [2, 2, 2]}";
    for (const std::string plant :
         {"{type: siso_axis}", "{type: edda}", "{type: comau_smart3}", planar.c_str()})
      j["real_time_factor"].push_back(measure_real_time(plant, options.quick ? 0.5 : 10.0, reps));
  } catch (const std::exception& e) {
    err << "robosmc bench: " << e.what() << '\n';
    return kExitFailure;
  }
  int targets = 0, met = 0;
  for (const char* section : {"update", "fractional", "simulation_overhead", "real_time_factor"})
    for (const auto& entry : j[section])
      for (const char* key : {"target_met", "target_p999_met", "target_window_met"})
        if (entry.contains(key)) {
          ++targets;
          met += entry[key].get<bool>() ? 1 : 0;
        }
  j["targets"] = targets;
  j["targets_met"] = met;
  print_table(j, out);
  if (!options.json_file.empty()) {
    try {  // whole or not at all
      write_file_atomic(options.json_file, j.dump(2) + "\n");
    } catch (const std::exception& e) {
      err << "robosmc bench: cannot write " << options.json_file << ": " << e.what() << '\n';
      return kExitBadInput;
    }
  }
  if (result) *result = j;
  return kExitOk;
}

}  // namespace robosmc::app
