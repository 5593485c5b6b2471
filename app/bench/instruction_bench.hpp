#pragma once
/// \file
/// `robosmc bench --instructions`: the instructions of every update() call, counted by callgrind,
/// so the worst path of each controller is found and measured without the machine's noise.
///
/// Each controller of the timed section (update_cases.hpp), plus FFOTSMCSPO with a torque limit
/// it reaches, runs along the same inputs in three phases: tracking (the measurement on the
/// sinusoidal reference), disturbed (10 % of the samples with the measurement 0.2 rad off: the
/// observers leave their boundary layers, the laws reach, the limited FFOTSMCSPO saturates) and
/// recovering (the SPO re-enters its layer part way through a step, the differentiators
/// reconverge). callgrind counts each call alone: collection is switched on around the call only
/// and the counts dumped after it. Reported per controller: the median count, the median of each
/// phase, the largest with its sample, phase and status, and largest / median. Target: <= 3.
///
/// Instruction counts do not depend on the load or the interrupts of the machine, so beside the
/// timed section's p99.9 / median they tell a tail the code causes (a path that costs more) from
/// one the machine causes.
///
/// Run outside valgrind, the command starts `executable` under `valgrind --tool=callgrind`
/// (Debian package valgrind) with a temporary folder for the counts, reads what it measured and
/// removes the folder; without valgrind it fails with a message saying so.

#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

namespace robosmc::app {

/// Runs the counts into `result` and prints them; returns the exit status. `executable`: the
/// robosmc program to start under valgrind (the running one: /proc/self/exe).
int run_instruction_bench(bool quick, const std::string& executable, std::ostream& out,
                          std::ostream& err, nlohmann::json& result);

}  // namespace robosmc::app
