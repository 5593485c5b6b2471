#include "app/output/replay.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>
#include <ostream>
#include <sstream>

#include "app/output/output_folder.hpp"
#include "app/output/staged_folder.hpp"
#include "app/scenario/exit_status.hpp"

namespace robosmc::app {

ReplayHeader replay_header(const Scenario& sc, const std::string& controller) {
  ReplayHeader h;
  h.scenario_path = std::filesystem::absolute(sc.loaded_as).lexically_normal().string();
  h.scenario_text = sc.text;
  h.scenario_sha256 = sc.sha256;
  h.overrides = sc.overrides;
  h.controller = controller;
  for (const auto& [name, c] : sc.controllers)
    if (name == controller) h.type = std::string(c->type());
  h.dof = static_cast<std::uint32_t>(sc.dof);
  h.sample_time = sc.simulator.params().sample_time;
  h.q0 = sc.simulator.initial_state().q;
  h.qdot0 = sc.simulator.initial_state().qdot;
  return h;
}

ReplayComparison replay_controller(const Registry& registry, const ReplayFile& file,
                                   const ReplayOptions& options, Matrix* taus,
                                   std::vector<Status>* statuses) {
  const ReplayHeader& h = file.header();
  const std::string name = options.controller.empty() ? h.controller : options.controller;
  std::vector<std::string> overrides = h.overrides;
  overrides.insert(overrides.end(), options.overrides.begin(), options.overrides.end());
  Scenario sc;
  try {
    sc = load_scenario_text(h.scenario_text, h.scenario_path, registry, {overrides, {name}});
  } catch (const ScenarioError& e) {
    throw ScenarioError(options.file + ": the recorded scenario: " + e.what());
  }
  if (sc.dof != static_cast<Eigen::Index>(h.dof))
    throw ScenarioError(options.file + ": the scenario's plant has " + std::to_string(sc.dof) +
                        " joints, the file records " + std::to_string(h.dof));
  Controller& controller = *sc.controllers.front().controller;
  if (auto err = sc.simulator.prepare(controller)) throw ScenarioError(options.file + ": " + err->message);

  ReplayComparison cmp;
  cmp.samples = file.samples();
  ReplaySample s = file.make_sample();
  Vector tau = Vector::Zero(h.dof);
  if (taus) taus->resize(static_cast<Eigen::Index>(file.samples()), h.dof);
  if (statuses) statuses->clear();
  for (std::uint64_t k = 0; k < file.samples(); ++k) {
    file.sample(k, s);
    const Status status = controller.update({s.t, s.measured, s.reference}, tau);
    if (taus) taus->row(static_cast<Eigen::Index>(k)) = tau.transpose();
    if (statuses) statuses->push_back(status);
    const bool same_tau = std::memcmp(tau.data(), s.tau.data(), sizeof(double) * h.dof) == 0;
    if (status != s.status) ++cmp.status_differing;
    if (same_tau && status == s.status) continue;
    if (cmp.differing++ == 0) {
      cmp.first = k;
      cmp.first_t = s.t;
    }
    cmp.max_abs_difference = std::max(cmp.max_abs_difference, (tau - s.tau).cwiseAbs().maxCoeff());
  }
  return cmp;
}

namespace {

void write_comparison_csv(const std::string& path, const ReplayFile& file, const Matrix& taus,
                          const std::vector<Status>& statuses) {
  write_file_atomic(path, [&](std::ostream& out) {
    const std::uint32_t n = file.header().dof;
    out << "t";
    for (std::uint32_t i = 1; i <= n; ++i) out << ",tau_recorded_" << i << ",tau_replayed_" << i;
    out << ",status_recorded,status_replayed\n";
    out.precision(17);
    ReplaySample s = file.make_sample();
    for (std::uint64_t k = 0; k < file.samples(); ++k) {
      file.sample(k, s);
      out << s.t;
      for (std::uint32_t i = 0; i < n; ++i)
        out << ',' << s.tau[i] << ',' << taus(static_cast<Eigen::Index>(k), i);
      out << ',' << to_string(s.status) << ',' << to_string(statuses[k]) << '\n';
    }
  });
}

}  // namespace

int run_replay(const Registry& registry, const ReplayOptions& o, std::ostream& out,
               std::ostream& err) {
  try {
    const ReplayFile file = ReplayFile::read(o.file);
    const ReplayHeader& h = file.header();
    std::optional<StagedFolder> staged;
    if (!o.out_dir.empty()) staged.emplace(o.out_dir);  // checked before anything runs
    Matrix taus;
    std::vector<Status> statuses;
    const ReplayComparison c =
        replay_controller(registry, file, o, staged ? &taus : nullptr, staged ? &statuses : nullptr);
    const std::string name = o.controller.empty() ? h.controller : o.controller;
    out << "replay of " << h.controller << " (" << h.type << ", " << h.dof << " dof, "
        << c.samples << " samples) from " << o.file << " into " << name;
    if (!o.overrides.empty()) out << " with " << o.overrides.size() << " --set";
    out << '\n';
    if (c.differing == 0) {
      out << "reproduced bit for bit: every command and status the same\n";
    } else {
      std::ostringstream diff;
      diff.precision(6);
      diff << c.differing << " of " << c.samples << " samples differ, the first is sample "
           << c.first << " (t = " << c.first_t << " s); max |dtau| = " << c.max_abs_difference
           << " N m; " << c.status_differing << " with another status\n";
      out << diff.str();
    }
    if (staged) {
      const std::string csv = (std::filesystem::path(staged->path()) / ("replay_" + name + ".csv")).string();
      write_comparison_csv(csv, file, taus, statuses);
      staged->commit();
      out << "recorded and replayed tau in " << o.out_dir << "/replay_" << name << ".csv\n";
    }
    return c.differing == 0 ? kExitOk : kExitFailure;
  } catch (const ScenarioError& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitFailure;
  }
}

}  // namespace robosmc::app
