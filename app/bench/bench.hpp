#pragma once
/// \file
/// `robosmc bench [--json FILE] [--quick]`: robosmc's speed figures beside their targets.
///
/// - update() time of every registered controller type on its paper's plant (built from its
///   defaults through make_controller), and of FFOTSMCSPO on the 7-DOF Panda with the 50-term
///   window and with the fast (sum-of-exponentials) fractional operators: each call timed alone
///   with std::chrono::steady_clock after a warm-up; median and worst case (the worst case on a
///   shared machine includes preemption; both include one clock read, some tens of ns).
///   Target: median under 2 µs on 7 DOF.
/// - the fractional operator of a 7-DOF law (D^0.7 on seven channels at 2 ms after 18,750
///   samples): full-memory GL, the 50-term window, seven SoeOperators and one SoeBank per SIMD
///   kernel, ns per update. Targets: full memory / bank >= 200, bank / window <= 1.5.
/// - simulation overhead: a closed-loop Panda run (robosmc's Simulator, computed torque at 1 kHz,
///   MuJoCo RK4 at 1 ms) against a bare MuJoCo stepping loop of the same length and integrator
///   (bench/sim_loops.hpp, shared with bench/sim_bench.cpp); also with a PD hold (no model in the
///   controller). Target: ratio under 1.2.
/// - real-time factor (simulated s per wall-clock s) of the analytic plants siso_axis, edda,
///   comau_smart3 and planar_arm (3 links), PD hold at 1 kHz, RK4 at 0.1 ms. Target: over 10,000.
///
/// Prints a table to `out`; writes the same figures as JSON to --json FILE when given.

#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

namespace robosmc::app {

struct BenchOptions {
  std::string json_file;  ///< empty = no JSON file
  bool quick = false;     ///< a short run (for tests): fewer calls, shorter simulations
};

/// Runs the measurements; returns the exit status (1 if a measurement could not run, 2 if the
/// JSON file cannot be written). `result` receives the JSON document when non-null.
int run_bench(const BenchOptions& options, std::ostream& out, std::ostream& err,
              nlohmann::json* result = nullptr);

}  // namespace robosmc::app
