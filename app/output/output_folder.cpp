#include "app/output/output_folder.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "robosmc/version.hpp"

namespace robosmc::app {


namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json array(const Vector& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(number(v[i]));
  return a;
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::filesystem::path target(path);
  const std::filesystem::path tmp =
      target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << content;
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path + ": " + ec.message());
  }
}

std::string to_csv(const RunLog& log) {
  std::ostringstream os;
  os.precision(17);
  for (std::size_t j = 0; j < log.columns.size(); ++j) os << (j ? "," : "") << log.columns[j];
  os << '\n';
  for (Eigen::Index i = 0; i < log.data.rows(); ++i) {
    for (Eigen::Index j = 0; j < log.data.cols(); ++j) os << (j ? "," : "") << log.data(i, j);
    os << '\n';
  }
  return os.str();
}

nlohmann::json manifest(const Scenario& sc) {
  return {{"version", kVersion},
          {"commit", git_commit()},
          {"scenario_sha256", sc.sha256},
          {"seed", sc.simulator.params().seed},
          {"compiler", std::string("g++ ") + __VERSION__},
          {"build_type", ROBOSMC_BUILD_TYPE},
          {"mujoco", mj_versionString()},
          {"overrides", sc.overrides}};
}

namespace {
nlohmann::json figures_json(const std::vector<FigureGroup>& groups) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& g : groups) {
    nlohmann::json j = {{"name", g.name}, {"title", g.title}, {"controllers", g.controllers}};
    if (g.zoom_end > g.zoom_begin) j["zoom"] = {g.zoom_begin, g.zoom_end};
    a.push_back(std::move(j));
  }
  return a;
}
}  // namespace

nlohmann::json summary_document(const Scenario& sc) {
  const SimulationParams& p = sc.simulator.params();
  return {{"scenario", sc.name},
          {"description", sc.description},
          {"plant", sc.plant_name},
          {"dof", sc.dof},
          {"sample_time", p.sample_time},
          {"duration", p.duration},
          {"substeps", sc.simulator.substeps()},
          {"integrator", sc.simulator.plant().integrator()},
          {"manifest", manifest(sc)},
          {"figures", figures_json(sc.figures)},
          {"runs", nlohmann::json::array()}};
}

nlohmann::json metrics_json(const Metrics& m) {
  nlohmann::json j = {{"mae", array(m.mae)},
                      {"rms_norm", number(m.rms_norm)},
                      {"max_abs", array(m.max_abs)},
                      {"final_abs", array(m.final_abs)},
                      {"settling_time", array(m.settling_time)},
                      {"chattering", array(m.chattering)},
                      {"control_energy", number(m.control_energy)}};
  if (m.mae_task) j["mae_task"] = array(*m.mae_task);
  return j;
}

nlohmann::json run_entry(const std::string& controller, const RunResult& r,
                         const std::string& timeseries_file) {
  nlohmann::json saturated = nlohmann::json::array();
  for (Eigen::Index i = 0; i < r.saturated_samples.size(); ++i)
    saturated.push_back(r.saturated_samples[i]);
  nlohmann::json j = {{"controller", controller},
                      {"status", std::string(to_string(r.status))},
                      {"metrics", metrics_json(r.metrics)},
                      {"timeseries", timeseries_file},
                      {"samples", r.log.data.rows()},
                      {"saturated_samples", saturated},
                      {"held_commands", {{"input_not_finite", r.input_not_finite},
                                         {"output_not_finite", r.output_not_finite}}},
                      {"faults_injected", r.faults_injected}};
  if (!r.message.empty()) j["message"] = r.message;
  return j;
}

}  // namespace robosmc::app

namespace robosmc::app {

OutputFolder::OutputFolder(std::string dir, const Scenario& sc)
    : dir_(std::move(dir)), summary_(summary_document(sc)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cannot create the output folder " + dir_ + ": " + ec.message());
  std::ostringstream os;
  os << "# copy of " << std::filesystem::absolute(sc.file).string() << " (sha256 " << sc.sha256
     << ")\n# relative paths in it resolve against that file's folder\n# --set overrides: ";
  if (sc.overrides.empty()) os << "none";
  for (std::size_t i = 0; i < sc.overrides.size(); ++i) os << (i ? ", " : "") << sc.overrides[i];
  os << "\n" << sc.text;
  scenario_copy_ = os.str();
}

nlohmann::json& OutputFolder::add(const std::string& controller, const RunResult& result) {
  const std::string csv = controller + ".csv";
  write_file_atomic((std::filesystem::path(dir_) / csv).string(), to_csv(result.log));
  summary_["runs"].push_back(run_entry(controller, result, csv));
  return summary_["runs"].back();
}

void OutputFolder::finish() {
  write_file_atomic((std::filesystem::path(dir_) / "scenario.yaml").string(), scenario_copy_);
  write_file_atomic((std::filesystem::path(dir_) / "summary.json").string(),
                    summary_.dump(2) + "\n");
}

}  // namespace robosmc::app
