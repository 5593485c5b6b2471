#include "app/papers/fair_gains.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <set>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "app/output/staged_folder.hpp"
#include "app/output/table.hpp"
#include "app/papers/registry.hpp"
#include "app/scenario/bundled_data.hpp"
#include "app/scenario/exit_status.hpp"
#include "app/scenario/limits.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/yaml_node.hpp"
#include "app/tune/tuner.hpp"

namespace robosmc::app {
namespace fs = std::filesystem;
namespace {

std::string resolved(const std::string& file, const std::string& against) {
  const fs::path p(file);
  return p.is_absolute() ? file : (fs::path(against).parent_path() / p).lexically_normal().string();
}

std::vector<std::string> names_at(const YamlNode& node, const std::string& key, bool required) {
  std::vector<std::string> names;
  for (const YamlNode& n : node.sequence(key, required)) {
    if (!n.raw().IsScalar()) n.fail("", "expected a controller's name");
    names.push_back(n.raw().Scalar());
  }
  return names;
}

YAML::Node controller_of(const YAML::Node& tree, const std::string& name) {
  for (const YAML::Node& c : tree["controllers"])
    if (c["name"] && c["name"].as<std::string>() == name) return c;
  throw ScenarioError("no controller named '" + name + "' in the scenario");
}

std::string emit(const YAML::Node& tree) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << tree;
  return std::string(e.c_str()) + "\n";
}

// the scenario's model files made absolute, so that the copy written elsewhere loads the same
// models (plant.file, and a controller's own nominal model: controllers[i].model.file)
void anchor_model_files(YAML::Node tree, const std::string& scenario_file) {
  auto anchor = [&scenario_file](YAML::Node node) {
    if (node && node.IsMap() && node["file"] && node["file"].IsScalar())
      node["file"] = fs::absolute(resolved(node["file"].Scalar(), scenario_file)).string();
  };
  anchor(tree["plant"]);
  for (YAML::Node c : tree["controllers"]) anchor(c["model"]);
}

// "kp 100 -> 1000", or "eta x 3.2" for a factor on the scenario's list
std::string gains_change(const TuneResult& r) {
  std::string text;
  for (std::size_t i = 0; i < r.dimensions.size(); ++i) {
    const TuneDimension& d = r.dimensions[i];
    text += (i ? "; " : "");
    if (d.element == TuneDimension::kWholeList)
      text += d.key + " x " + format_general(r.tuned[i], 3);
    else
      text += d.label() + " " + format_general(r.start[i], 4) + " -> " +
              format_general(r.tuned[i], 4);
  }
  return text;
}

DrawVerdicts decide(const FairGainsClaim& claim, const Ensemble& e, const std::string& suffix) {
  std::vector<std::vector<double>> values;
  for (const auto& c : claim.candidates) values.push_back(e.values(c + suffix, claim.metric, claim.joint));
  return claim.kind == FairGainsClaim::Kind::ordered ? ordered_in_draws(values)
                                                     : lowest_in_draws(values);
}

// tune() resuming DIR/tune/<controller> when an earlier run left its records there; records of
// another search (another budget, say) are replaced, since this folder is the study's own
TuneResult tune_for_study(const TuneOptions& base, std::ostream& err) {
  TuneOptions o = base;
  o.resume = fs::exists(fs::path(o.out_dir) / "tune.sqlite");
  try {
    return tune(registry(), o, err);
  } catch (const ScenarioError& e) {
    if (!o.resume || std::string(e.what()).find("another search") == std::string::npos) throw;
  }
  fs::remove_all(o.out_dir);
  o.resume = false;
  return tune(registry(), o, err);
}

}  // namespace

bool declares_tunable_gains(const Registry& registry, const std::string& type) {
  for (const auto& t : registry.controllers())
    if (t.type == type) return !t.tunable.empty();
  return false;
}

const std::vector<std::string>& fair_gains_metrics() {
  static const std::vector<std::string> names = {
      "rms_norm", "max_abs", "mae", "final_abs", "settling_time", "chattering",
      "control_energy", "saturation", "mae_task"};
  return names;
}

FairGainsStudy load_fair_gains_study(const std::string& path, const Registry& registry) {
  FairGainsStudy s;
  s.file = path;
  const std::string text = read_input_file(path, "study file");
  if (auto err = check_utf8(text, true)) throw ScenarioError(path + ": " + err->message);
  YAML::Node tree = parse_yaml_map(text, path, "study");
  const YamlNode root(tree, "", path);
  s.name = root.string("name");
  s.description = root.string("description", "");
  s.scenario = resolved(root.string("scenario"), path);
  s.objective = resolved(root.string("objective"), path);
  if (!fs::is_regular_file(s.scenario)) root.fail("scenario", "no scenario file at " + s.scenario);
  if (!fs::is_regular_file(s.objective))
    root.fail("objective", "no objective file at " + s.objective);
  s.budget = root.unsigned_integer("budget", 0);
  if (s.budget < 1 || s.budget > kMaxTuneBudget)
    root.fail("budget", std::to_string(s.budget) + ": must be in [1, " +
                            std::to_string(kMaxTuneBudget) + "] closed-loop runs per controller");
  s.seed = root.unsigned_integer("seed", 1);
  s.controllers = names_at(root, "controllers", true);
  if (s.controllers.empty()) root.fail("controllers", "expected at least one controller");
  if (std::set<std::string>(s.controllers.begin(), s.controllers.end()).size() !=
      s.controllers.size())
    root.fail("controllers", "a controller is named twice");
  const auto& known = fair_gains_metrics();
  auto check_metric = [&known](const YamlNode& node, const std::string& key,
                               const std::string& m) {
    if (std::find(known.begin(), known.end(), m) == known.end())
      node.fail(key, "'" + m + "': not a metric of the campaign records");
  };
  for (const YamlNode& claim_node : root.sequence("claims", true)) {
    FairGainsClaim c;
    c.text = claim_node.string("text");
    const bool ordered = claim_node.has("ordered"), lowest = claim_node.has("lowest");
    if (ordered == lowest) claim_node.fail("ordered", "expected one of ordered or lowest");
    c.kind = ordered ? FairGainsClaim::Kind::ordered : FairGainsClaim::Kind::lowest;
    const std::string key = ordered ? "ordered" : "lowest";
    c.candidates = names_at(claim_node, key, true);
    if (c.candidates.size() < 2) claim_node.fail(key, "expected at least two controllers");
    for (const auto& name : c.candidates)
      if (std::find(s.controllers.begin(), s.controllers.end(), name) == s.controllers.end())
        claim_node.fail(key, "'" + name + "' is not one of the study's controllers");
    c.metric = claim_node.string("metric", "rms_norm");
    check_metric(claim_node, "metric", c.metric);
    c.joint = static_cast<int>(claim_node.integer("joint", 0, 0, 1000));  // 0: the aggregate
    claim_node.reject_unknown_keys();
    s.claims.push_back(c);
  }
  for (const auto& c : s.claims)
    if (std::find(s.metrics.begin(), s.metrics.end(), c.metric) == s.metrics.end())
      s.metrics.push_back(c.metric);
  for (const YamlNode& m : root.sequence("metrics", false)) {
    if (!m.raw().IsScalar()) m.fail("", "expected a metric's name");
    check_metric(root, "metrics", m.raw().Scalar());
    if (std::find(s.metrics.begin(), s.metrics.end(), m.raw().Scalar()) == s.metrics.end())
      s.metrics.push_back(m.raw().Scalar());
  }
  root.reject_unknown_keys();

  (void)load_tune_objective(s.objective);
  const std::string scenario_text = read_input_file(s.scenario, "scenario file");
  (void)load_scenario_text(scenario_text, s.scenario, registry, {{}, s.controllers});
  const YAML::Node scenario = YAML::Load(scenario_text);
  for (const auto& name : s.controllers) {
    const std::string type = controller_of(scenario, name)["type"].as<std::string>("");
    if (!declares_tunable_gains(registry, type))
      root.fail("controllers", "'" + name + "' (" + type + ") declares no tunable gains");
  }
  return s;
}

int reproduce_fair_gains(const std::string& paper, const std::string& study_file,
                         const ReproduceOptions& options, std::ostream& out, std::ostream& err) {
  FairGainsStudy study;
  try {
    study = load_fair_gains_study(bundled_path(study_file), registry());
  } catch (const ScenarioError& e) {
    err << "robosmc reproduce " << paper << " --tuned: " << e.what() << '\n';
    return kExitBadInput;
  }
  return run_fair_gains(study, (fs::path(options.out_dir) / "fair_gains").string(), options,
                        "robosmc reproduce " + paper + " --tuned", out, err);
}

int run_fair_gains(const FairGainsStudy& study, const std::string& folder,
                   const ReproduceOptions& options, const std::string& command, std::ostream& out,
                   std::ostream& err, nlohmann::json* result) {
  const std::string who = command + ": ";
  const fs::path dir(folder);
  TuneObjective objective;
  try {
    objective = load_tune_objective(study.objective);
    check_output_target(dir.string());
    fs::create_directories(dir);
    std::ofstream(dir / kOutputMarker) << command << "\n";
  } catch (const ScenarioError& e) {
    err << who << e.what() << '\n';
    return kExitBadInput;
  }
  const std::uint64_t budget = options.budget > 0 ? options.budget : study.budget;
  const std::uint64_t held_out = options.draws > 0 ? options.draws : objective.held_out_draws;
  out << "Fair gains (" << study.name << (study.file.empty() ? "" : ", " + study.file)
      << "): every controller tuned by robosmc tune under one budget, " << budget
      << " closed-loop runs each"
      << (options.budget > 0 && options.budget != study.budget
              ? " (--budget; the study's is " + std::to_string(study.budget) + ")"
              : "")
      << ", on one objective (" << fs::path(study.objective).filename().string() << ": "
      << objective.training_draws << " training draws), then judged on " << held_out
      << " held-out draws at the scenario's gains and at the tuned ones.\n";
  if (!study.description.empty()) out << "  " << study.description << '\n';

  std::vector<TuneResult> tuned;
  try {
    for (const auto& c : study.controllers) {
      TuneOptions t;
      t.scenario = study.scenario;
      t.controller = c;
      t.budget = budget;
      t.objective = study.objective;
      t.out_dir = (dir / "tune" / c).string();
      t.jobs = options.jobs;
      t.seed = study.seed;
      t.quiet = true;
      out << "  tuning " << c << " ..." << std::flush;
      tuned.push_back(tune_for_study(t, err));
      write_file_atomic(t.out_dir + "/tune.json", tuned.back().json.dump(2) + "\n");
      const TuneResult& r = tuned.back();
      out << " " << r.evaluations << " evaluations; training score "
          << format_general(r.start_training, 4) << " -> " << format_general(r.tuned_training, 4)
          << ", held-out " << format_general(r.start_held_out, 4) << " -> "
          << format_general(r.tuned_held_out, 4) << '\n';
    }
  } catch (const ScenarioError& e) {
    err << who << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << who << e.what() << '\n';
    return kExitFailure;
  }

  // the held-out campaign: every controller at the paper's gains and at its tuned gains
  YAML::Node scenario = YAML::Load(read_input_file(study.scenario, "scenario file"));
  YAML::Node controllers(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < study.controllers.size(); ++i) {
    const YAML::Node paper_gains = YAML::Clone(controller_of(scenario, study.controllers[i]));
    YAML::Node fair = YAML::Clone(paper_gains);
    fair["name"] = study.controllers[i] + "_tuned";
    set_gains(fair, tuned[i].dimensions, tuned[i].tuned);
    controllers.push_back(paper_gains);
    controllers.push_back(fair);
  }
  scenario["controllers"] = controllers;
  scenario.remove("figures");  // they name controllers of the paper's scenario
  scenario["name"] = study.name;
  anchor_model_files(scenario, study.scenario);
  YAML::Node campaign;
  campaign["name"] = study.name + "_held_out";
  campaign["description"] = "the held-out draws of " + study.name + " (" + command + ")";
  campaign["scenario"] = "scenario.yaml";
  campaign["seed"] = objective.held_out_seed;
  campaign["draws"] = held_out;
  if (objective.error_bound > 0.0) campaign["error_bound"] = objective.error_bound;
  if (objective.vary && objective.vary.size() > 0) campaign["vary"] = objective.vary;
  int status = kExitOk;
  std::optional<Ensemble> e;
  try {
    write_file_atomic((dir / "scenario.yaml").string(),
                      "# written by " + command + " from " + study.scenario + "\n" +
                          emit(scenario));
    write_file_atomic((dir / "campaign.yaml").string(), emit(campaign));
    EnsembleOptions eo;
    eo.campaign_file = (dir / "campaign.yaml").string();
    eo.out_dir = (dir / "ensemble").string();
    eo.jobs = options.jobs;
    e = run_ensemble(eo, "  ", out, err, status);
  } catch (const std::exception& ex) {
    err << who << ex.what() << '\n';
    return kExitFailure;
  }
  if (!e) return status;

  // per controller: the gains, then each metric's held-out mean at both sets of gains
  out << "\n  held-out means [95 % CI] over " << e->draws()
      << " draws (failed runs left out of the means, counted in the claims):\n";
  nlohmann::json controllers_json = nlohmann::json::array();
  for (std::size_t i = 0; i < study.controllers.size(); ++i) {
    const std::string& c = study.controllers[i];
    const TuneResult& r = tuned[i];
    out << "  " << c << ": " << gains_change(r) << '\n';
    nlohmann::json metrics = nlohmann::json::object();
    for (const auto& m : study.metrics) {
      const std::vector<double> paper_values = e->values(c, m, 0);
      const std::vector<double> fair = e->values(c + "_tuned", m, 0);
      out << "    " << m << ": scenario's gains " << e->estimate(paper_values) << ", tuned "
          << e->estimate(fair) << '\n';
      metrics[m] = {{"paper_gains", e->estimate(paper_values)}, {"tuned", e->estimate(fair)}};
    }
    const stats::Proportion failed_paper = e->status_share(c, "diverged");
    const stats::Proportion failed_fair = e->status_share(c + "_tuned", "diverged");
    if (failed_paper.successes + failed_fair.successes > 0)
      out << "    diverged: scenario's gains " << holds_in(failed_paper) << ", tuned "
          << holds_in(failed_fair) << '\n';
    controllers_json.push_back({{"controller", c},
                                {"tune", (dir / "tune" / c / "tune.json").string()},
                                {"gains", r.json["gains"]},
                                {"training", {{"paper_gains", r.start_training},
                                              {"tuned", r.tuned_training}}},
                                {"held_out_score", {{"paper_gains", r.start_held_out},
                                                    {"tuned", r.tuned_held_out}}},
                                {"held_out_metrics", metrics}});
  }
  out << "\n  claims, draw by draw, at the scenario's gains | at fair gains:\n";
  nlohmann::json claims_json = nlohmann::json::array();
  for (const auto& claim : study.claims) {
    const stats::Proportion at_paper = verdict_share(decide(claim, *e, ""));
    const stats::Proportion at_fair = verdict_share(decide(claim, *e, "_tuned"));
    out << "  - " << claim.text << ": " << holds_in(at_paper) << " | " << holds_in(at_fair)
        << '\n';
    claims_json.push_back({{"claim", claim.text},
                           {"metric", claim.metric},
                           {"candidates", claim.candidates},
                           {"paper_gains", claim_json(claim.text, at_paper)},
                           {"fair_gains", claim_json(claim.text, at_fair)}});
  }
  const nlohmann::json summary = {{"study", study.name},
                                  {"file", study.file},
                                  {"scenario", study.scenario},
                                  {"objective", study.objective},
                                  {"budget", budget},
                                  {"held_out_draws", held_out},
                                  {"ensemble", e->json()},
                                  {"controllers", controllers_json},
                                  {"claims", claims_json}};
  try {
    write_file_atomic((dir / "fair_gains.json").string(), summary.dump(2) + "\n");
  } catch (const std::exception& ex) {
    err << who << ex.what() << '\n';
    return kExitFailure;
  }
  out << "  in " << (dir / "fair_gains.json").string() << '\n';
  if (result) *result = summary;
  return kExitOk;
}

}  // namespace robosmc::app
