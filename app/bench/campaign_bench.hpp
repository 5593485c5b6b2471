#pragma once
/// \file
/// `robosmc bench --campaign`: what a campaign costs beyond its runs, and how it scales.
///
/// - speed-up: a 200-run campaign (the bundled planar arm under noise, delay and disturbance, both
///   controllers, 4 s each) with --jobs 2 against --jobs 1, wall clock. Target: >= 1.85 on 2 cores
///   (only meaningful on an otherwise idle machine).
/// - own cost: the --jobs 1 campaign's wall clock against the time its runs took in it (the sum of
///   its timings: building each run's scenario and simulating it), i.e. what checking the file,
///   seeding, planning, the records and the statistics add. Target: <= 2 % of the runs' cost.
/// - memory: the process's peak resident set (VmHWM, reset through /proc/self/clear_refs) over a
///   10-run and a 10^4-run campaign of the same short runs. Target: within 10 %: nothing per run
///   is kept in memory but its record until written.
///
/// Takes about a minute; writes into a temporary folder it removes.

#include <iosfwd>

#include <nlohmann/json.hpp>

namespace robosmc::app {

/// Runs the measurements into `result` and prints them; returns the exit status.
int run_campaign_bench(bool quick, std::ostream& out, std::ostream& err, nlohmann::json& result);

}  // namespace robosmc::app
