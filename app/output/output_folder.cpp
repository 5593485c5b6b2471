#include "app/output/output_folder.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "app/output/timeseries.hpp"
#include "app/scenario/limits.hpp"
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
  write_file_atomic(path, [&content](std::ostream& out) { out << content; });
}

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path target(path);
  const std::filesystem::path tmp =
      target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    write(out);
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

nlohmann::json log_json(const Scenario& sc) {
  const double h = sc.simulator.params().sample_time;
  const long stride = log_stride(h, sc.log.rate);
  return {{"rate", 1.0 / (h * static_cast<double>(stride))},
          {"stride", stride},
          {"format", sc.log.format == LogFormat::csv_zst ? "csv.zst" : "csv"}};
}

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
          {"log", log_json(sc)},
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

nlohmann::json status_counts_json(const StatusCounts& counts) {
  nlohmann::json j = nlohmann::json::object();
  for (int i = 1; i < kStatusCount; ++i) {  // every Status but ok
    const StatusCount& c = counts[static_cast<std::size_t>(i)];
    if (c.count > 0)
      j[std::string(to_string(static_cast<Status>(i)))] = {{"count", c.count},
                                                            {"first_t", number(c.first_t)}};
  }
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
                      {"faults_injected", r.faults_injected},
                      {"guards", status_counts_json(r.status_counts)}};
  if (r.integrator.steps > 0)  // an error-controlled plant integrator (dopri5)
    j["integrator_counts"] = {{"steps", r.integrator.steps},
                              {"rejected", r.integrator.rejected},
                              {"evaluations", r.integrator.evaluations},
                              {"friction_events", r.integrator.events},
                              {"forced", r.integrator.forced}};
  if (!r.message.empty()) j["message"] = r.message;
  return j;
}

namespace {

// the checks of read_summary_file: each names the file and the key
class SummaryCheck {
 public:
  explicit SummaryCheck(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ScenarioError(file_ + ": " + key + ": " + what);
  }
  void type(const nlohmann::json& j, const std::string& key, nlohmann::json::value_t t,
            const char* expected) const {
    if (j.type() != t && !(t == nlohmann::json::value_t::number_float && j.is_number()))
      fail(key, std::string("expected ") + expected + ", got " + j.type_name());
  }
  // the optional member `key` of object `j`, of type `t`
  void member(const nlohmann::json& j, const std::string& path, const std::string& key,
              nlohmann::json::value_t t, const char* expected) const {
    if (j.contains(key)) type(j[key], join(path, key), t, expected);
  }
  void number_or_null(const nlohmann::json& j, const std::string& key) const {
    if (!j.is_number() && !j.is_null()) fail(key, std::string("expected a number or null, got ") +
                                                      j.type_name());
  }
  void file_name(const nlohmann::json& j, const std::string& key) const {
    type(j, key, nlohmann::json::value_t::string, "a string");
    if (auto err = check_file_name(j.get<std::string>(), "a file")) fail(key, err->message);
  }
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  std::string file_;
};

void check_summary(const nlohmann::json& s, const SummaryCheck& c) {
  using T = nlohmann::json::value_t;
  c.type(s, "(top level)", T::object, "an object");
  for (const char* key : {"scenario", "description", "plant", "integrator"})
    c.member(s, "", key, T::string, "a string");
  for (const char* key : {"dof", "sample_time", "duration", "substeps"})
    c.member(s, "", key, T::number_float, "a number");
  for (const char* key : {"manifest", "log", "campaign", "ensemble", "statistics", "controllers"})
    c.member(s, "", key, T::object, "an object");
  c.member(s, "", "runs", T::array, "a list");
  c.member(s, "", "further_ensembles", T::array, "a list");
  for (std::size_t i = 0; s.contains("further_ensembles") && i < s["further_ensembles"].size(); ++i)
    c.type(s["further_ensembles"][i], "further_ensembles[" + std::to_string(i) + "]", T::object,
           "an object");
  c.member(s, "", "figures", T::array, "a list");
  for (std::size_t i = 0; s.contains("runs") && i < s["runs"].size(); ++i) {
    const std::string at = "runs[" + std::to_string(i) + "]";
    const nlohmann::json& r = s["runs"][i];
    c.type(r, at, T::object, "an object");
    if (r.contains("controller")) c.file_name(r["controller"], at + ".controller");
    if (r.contains("timeseries")) c.file_name(r["timeseries"], at + ".timeseries");
    if (r.contains("replay")) c.file_name(r["replay"], at + ".replay");
    c.member(r, at, "status", T::string, "a string");
    c.member(r, at, "message", T::string, "a string");
    if (r.contains("samples") && !(r["samples"].is_number_integer() && r["samples"] >= 0))
      c.fail(at + ".samples", "expected a whole number >= 0");
    c.member(r, at, "saturated_samples", T::array, "a list");
    for (const auto& v : r.value("saturated_samples", nlohmann::json::array()))
      if (!v.is_number_integer()) c.fail(at + ".saturated_samples", "expected whole numbers");
    for (const char* key : {"metrics", "over_seeds", "paper", "held_commands", "guards"})
      c.member(r, at, key, T::object, "an object");
    const nlohmann::json metrics = r.value("metrics", nlohmann::json::object());
    for (const auto& [key, v] : metrics.items()) {
      const std::string m = at + ".metrics." + key;
      if (v.is_array())
        for (const auto& x : v) c.number_or_null(x, m);
      else
        c.number_or_null(v, m);
    }
  }
  for (std::size_t i = 0; s.contains("figures") && i < s["figures"].size(); ++i) {
    const std::string at = "figures[" + std::to_string(i) + "]";
    const nlohmann::json& g = s["figures"][i];
    c.type(g, at, T::object, "an object");
    if (g.contains("name")) c.file_name(g["name"], at + ".name");
    c.member(g, at, "title", T::string, "a string");
    c.member(g, at, "controllers", T::array, "a list");
    for (const auto& name : g.value("controllers", nlohmann::json::array()))
      c.type(name, at + ".controllers", T::string, "a list of strings");
    if (g.contains("zoom") &&
        !(g["zoom"].is_array() && g["zoom"].size() == 2 && g["zoom"][0].is_number() &&
          g["zoom"][1].is_number()))
      c.fail(at + ".zoom", "expected [begin, end] in seconds");
  }
}

}  // namespace

nlohmann::json read_summary_file(const std::string& path) {
  const std::string text = read_input_file(path, "summary file");
  nlohmann::json s;
  try {
    s = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ScenarioError(path + ": not valid JSON at byte " + std::to_string(e.byte));
  }
  check_summary(s, SummaryCheck(path));
  return s;
}

}  // namespace robosmc::app

namespace robosmc::app {

OutputFolder::OutputFolder(std::string dir, const Scenario& sc)
    : dir_(std::move(dir)),
      summary_(summary_document(sc)),
      log_(sc.log),
      stride_(log_stride(sc.simulator.params().sample_time, sc.log.rate)) {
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
  const std::string file = timeseries_file_name(controller, log_.format);
  // streamed: the CSV text is never held in memory whole
  write_timeseries_file((std::filesystem::path(dir_) / file).string(), result.log, stride_,
                        log_.format);
  summary_["runs"].push_back(run_entry(controller, result, file));
  return summary_["runs"].back();
}

void OutputFolder::finish() {
  write_file_atomic((std::filesystem::path(dir_) / "scenario.yaml").string(), scenario_copy_);
  write_file_atomic((std::filesystem::path(dir_) / "summary.json").string(),
                    summary_.dump(2) + "\n");
}

}  // namespace robosmc::app
