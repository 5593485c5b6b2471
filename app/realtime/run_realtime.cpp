#include "app/realtime/run_realtime.hpp"

#include <cstdio>
#include <optional>
#include <stdexcept>
#include <ostream>

#include "app/output/output_folder.hpp"
#include "app/output/staged_folder.hpp"
#include "app/output/table.hpp"
#include "app/realtime/latency_stats.hpp"
#include "app/realtime/simulated_robot.hpp"
#include "app/scenario/exit_status.hpp"
#include "app/scenario/scenario.hpp"

namespace robosmc::app {

namespace {

nlohmann::json figures_json(const LatencyFigures& f) {
  return {{"median", f.median},
          {"p99", f.p99},
          {"p99_9", f.p999},
          {"worst", f.worst},
          {"count", f.count}};
}

std::string microseconds(std::int64_t ns) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", static_cast<double>(ns) / 1e3);
  return text;
}

std::string in_effect(bool granted, const std::string& refusal) {
  return granted ? "yes" : "no (" + refusal + ")";
}

}  // namespace

int run_realtime(const Registry& registry, const RealtimeOptions& options, std::ostream& out,
                 std::ostream& err) {
  // the cycles first: the recorded arrays are sized by them
  if (options.cycles <= 0 || options.cycles > kMaxRealtimeCycles) {
    err << "robosmc: --cycles " << options.cycles << ": must be a whole number from 1 to "
        << kMaxRealtimeCycles << " (the recorded times take 24 bytes a cycle)\n";
    return kExitBadInput;
  }
  Scenario sc;
  try {
    LoadOptions load;
    load.overrides = options.overrides;
    if (!options.controller.empty()) load.controllers = {options.controller};
    sc = load_scenario(options.scenario, registry, load);
  } catch (const ScenarioError& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitBadInput;
  }
  if (sc.controllers.empty()) {
    err << "robosmc: " << options.scenario << ": the scenario has no controller to run\n";
    return kExitBadInput;
  }
  NamedController& chosen = sc.controllers.front();
  const std::string dir =
      options.out_dir.empty() ? "out/" + sc.name + "-realtime" : options.out_dir;
  std::optional<StagedFolder> staged;
  std::optional<OutputFolder> folder;
  try {
    staged.emplace(dir);
    folder.emplace(staged->path(), sc);
  } catch (const std::exception& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitBadInput;
  }

  try {
    const double h = sc.simulator.params().sample_time;
    // the scenario's guards and sample period, as a simulated run has them (Simulator::prepare)
    if (auto guard_error = chosen.controller->set_guards(h, sc.simulator.params().guards))
      throw std::runtime_error(guard_error->message);
    SimulatedRobot robot(sc.simulator.plant(), sc.simulator.initial_state(), h,
                         options.wait_for_state);
    ControlCycle cycle(robot, *chosen.controller, sc.simulator.trajectory());
    RealtimeSettings settings;
    settings.cycles = options.cycles;
    settings.sample_time = h;
    settings.request_fifo = options.request_fifo;
    settings.request_lock = options.request_lock;
    // the simulated robot's thread just below the controller's priority, where permitted
    robot.start(options.request_fifo ? settings.fifo_priority - 1 : 0);
    RealtimeRecord record = run_realtime_loop(cycle, settings, err);
    robot.stop();

    const LatencyFigures update = latency_figures(record.update_ns);
    const LatencyFigures wake = latency_figures(record.wake_latency_ns);
    for (auto& e : record.period_error_ns) e = e < 0 ? -e : e;
    const LatencyFigures period = latency_figures(record.period_error_ns);

    nlohmann::json& summary = folder->summary();
    summary["realtime"] = {{"controller", chosen.name},
                           {"guards", status_counts_json(chosen.controller->status_counts())},
                           {"controller_type", std::string(chosen.controller->type())},
                           {"cycles", options.cycles},
                           {"rate_hz", 1.0 / h},
                           {"clock", "CLOCK_MONOTONIC, clock_nanosleep TIMER_ABSTIME"},
                           {"sched_fifo", record.fifo},
                           {"sched_fifo_refusal", record.fifo_refusal},
                           {"plant_thread_sched_fifo", robot.fifo()},
                           {"mlockall", record.memory_locked},
                           {"mlockall_refusal", record.lock_refusal},
                           {"update_ns", figures_json(update)},
                           {"wake_latency_ns", figures_json(wake)},
                           {"period_error_abs_ns", figures_json(period)},
                           {"deadline_misses", record.deadline_misses},
                           {"stale_states", cycle.stale_states()},
                           {"plant_steps", robot.steps()},
                           {"skipped_torques", robot.skipped_torques()},
                           {"plant_diverged_at_step", robot.diverged_at()},
                           {"worst_status", std::string(to_string(cycle.worst_status()))},
                           {"not_ok_cycles", cycle.not_ok_cycles()},
                           {"error_rms_norm", cycle.error_rms()}};
    folder->finish();
    staged->commit();

    if (!options.quiet) {
      out << "realtime: " << sc.name << ", controller " << chosen.name << " ("
          << chosen.controller->type() << "), " << options.cycles << " cycles at " << 1.0 / h
          << " Hz on CLOCK_MONOTONIC\n  SCHED_FIFO: " << in_effect(record.fifo, record.fifo_refusal)
          << ", mlockall: " << in_effect(record.memory_locked, record.lock_refusal) << "\n";
      const Table table({{"[us]", 24},
                         {"median", 10, Align::right},
                         {"p99", 10, Align::right},
                         {"p99.9", 10, Align::right},
                         {"worst", 10, Align::right}},
                        "  ");
      table.header(out);
      const auto row = [&](const char* name, const LatencyFigures& f) {
        table.row(out, {name, microseconds(f.median), microseconds(f.p99), microseconds(f.p999),
                        microseconds(f.worst)});
      };
      row("update()", update);
      row("wake-up - deadline", wake);
      row("|period - nominal|", period);
      out << "  deadline misses: " << record.deadline_misses << " of " << options.cycles
          << "; states not ready at read: " << cycle.stale_states()
          << "; worst status: " << to_string(cycle.worst_status())
          << "; |e| RMS: " << format_scientific(cycle.error_rms(), 3) << " rad\n";
      if (robot.diverged_at() > 0)
        out << "  the plant diverged at step " << robot.diverged_at()
            << " (a non-finite state); it stopped there, the reads after it were stale\n";
      else if (cycle.stale_states() > options.cycles / 100)
        out << "  the plant thread fell behind the loop in " << cycle.stale_states()
            << " cycles: a step of its integrator, or its wake-up, took longer than a period\n";
      out << "outputs in " << dir << "/\n";
    }
  } catch (const ScenarioError& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace robosmc::app
