#include "app/tune/tuner.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <nlopt.hpp>

#include "app/campaign/run_campaign.hpp"
#include "app/output/output_folder.hpp"
#include "app/output/staged_folder.hpp"
#include "app/output/table.hpp"
#include "app/scenario/exit_status.hpp"
#include "app/scenario/limits.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/yaml_node.hpp"
#include "app/tune/search_space.hpp"
#include "app/tune/tune_records.hpp"

namespace robosmc::app {
namespace {

// ---- evaluating gains --------------------------------------------------------------------------

// one run's metrics the objective reads; ok = the run ended `ok`
struct RunScore {
  bool ok = false;
  double rms = 0.0, chattering = 0.0, energy = 0.0, saturation = 0.0;
};

double metric(const ControllerRecord& r, const std::string& name) {
  for (const auto& m : r.metrics)
    if (m.metric == name && m.joint == 0) return m.value;
  return std::nan("");
}

class Evaluator {
 public:
  Evaluator(const Registry& registry, const Campaign& set, const TuneOptions& o,
            std::vector<TuneDimension> dims)
      : registry_(registry), set_(set), o_(o), dims_(std::move(dims)) {}

  // every draw of the set at gains x, on jobs threads
  std::vector<RunScore> runs(const std::vector<double>& x) const {
    const std::uint64_t n = set_.runs();
    std::vector<RunScore> out(n);
    std::atomic<std::uint64_t> next{0};
    std::mutex error_mutex;
    std::string error;
    auto work = [&] {
      const RunPlanner planner(set_);
      for (std::uint64_t i = next++; i < n; i = next++) {
        try {
          RunPlan plan = planner.plan(i);
          YAML::Node tree = YAML::Load(plan.scenario);
          apply_gains(tree, o_.controller, dims_, x);
          plan.scenario = emit_scenario(tree);
          const RunRecord r = run_one(set_, registry_, plan);
          if (r.status != "ok" || r.controllers.empty()) continue;  // not ok: counted as failed
          const ControllerRecord& c = r.controllers.front();
          out[i] = {c.status == "ok", metric(c, "rms_norm"), metric(c, "chattering"),
                    metric(c, "control_energy"), metric(c, "saturation")};
        } catch (const std::exception& e) {
          const std::lock_guard<std::mutex> lock(error_mutex);
          error = e.what();
        }
      }
    };
    const int threads = static_cast<int>(std::min<std::uint64_t>(
        static_cast<std::uint64_t>(std::max(1, o_.jobs)), n));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    if (!error.empty()) throw std::runtime_error(error);
    return out;
  }

 private:
  const Registry& registry_;
  const Campaign& set_;
  const TuneOptions& o_;
  std::vector<TuneDimension> dims_;
};

// the means of the starting gains' ok runs: what each term is divided by
struct Reference {
  double rms = 1.0, chattering = 1.0, energy = 1.0;
};

TuneMetrics means_of(const std::vector<RunScore>& runs) {
  TuneMetrics m;
  m.runs = static_cast<int>(runs.size());
  int ok = 0;
  for (const auto& s : runs) {
    const bool failed = !s.ok || !std::isfinite(s.rms);
    m.rms_per_draw.push_back(failed ? std::nan("") : s.rms);
    if (failed) {
      ++m.failed;
      continue;
    }
    m.rms += s.rms;
    m.chattering += s.chattering;
    m.energy += s.energy;
    m.saturation += s.saturation;
    ++ok;
  }
  const double n = ok > 0 ? ok : std::nan("");
  m.rms /= n;
  m.chattering /= n;
  m.energy /= n;
  m.saturation /= n;
  return m;
}

// the objective's scales, the start's means where it gives none
Reference reference_of(const std::vector<RunScore>& runs, const TuneObjective& o) {
  const TuneMetrics m = means_of(runs);
  if (m.failed == m.runs)
    throw ScenarioError("the starting gains fail in every training draw: give a start that runs");
  return {std::isnan(o.scale_rms) ? m.rms : o.scale_rms,
          std::isnan(o.scale_chattering) ? m.chattering : o.scale_chattering,
          std::isnan(o.scale_energy) ? m.energy : o.scale_energy};
}

nlohmann::json metrics_json(const TuneMetrics& m) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json per_draw = nlohmann::json::array();
  for (double v : m.rms_per_draw) per_draw.push_back(num(v));
  return {{"rms_norm", num(m.rms)},     {"chattering", num(m.chattering)},
          {"control_energy", num(m.energy)}, {"saturation", num(m.saturation)},
          {"failed", m.failed},           {"runs", m.runs},
          {"rms_norm_per_draw", per_draw}};
}

// a term divided by its reference; a zero reference (no chattering at the start, say) leaves the
// term as it is
double relative(double value, double ref) { return ref > 0.0 ? value / ref : value; }

double score_of(const std::vector<RunScore>& runs, const Reference& ref, const TuneObjective& w,
                int& failed) {
  double sum = 0.0;
  failed = 0;
  for (const auto& s : runs) {
    const bool finite = std::isfinite(s.rms) && std::isfinite(s.chattering) &&
                        std::isfinite(s.energy) && std::isfinite(s.saturation);
    if (!s.ok || !finite) {
      sum += w.w_failure;
      ++failed;
      continue;
    }
    sum += w.w_rms * relative(s.rms, ref.rms) + w.w_chattering * relative(s.chattering,
                                                                          ref.chattering) +
           w.w_energy * relative(s.energy, ref.energy) + w.w_saturation * s.saturation;
  }
  return runs.empty() ? std::nan("") : sum / static_cast<double>(runs.size());
}

// the campaign of a set of draws: the scenario, the controller alone, the objective's vary
Campaign draw_set(const Registry& registry, const TuneOptions& o, const TuneObjective& objective,
                  std::uint64_t draws, std::uint64_t seed) {
  YAML::Node c;
  c["name"] = "tune_draws";
  c["scenario"] = std::filesystem::absolute(o.scenario).string();
  c["controllers"].push_back(o.controller);
  c["seed"] = seed;
  c["draws"] = draws;
  if (objective.error_bound > 0.0) c["error_bound"] = objective.error_bound;
  if (objective.vary && objective.vary.IsSequence() && objective.vary.size() > 0)
    c["vary"] = objective.vary;
  return load_campaign_text(emit_scenario(c), o.objective.empty() ? o.scenario : o.objective, registry);
}

// NLopt's callback data
struct Search {
  const std::vector<TuneDimension>* dims;
  std::function<double(const std::vector<double>&)> evaluate;  // gains → score
  std::uint64_t left = 0;                                      // evaluations still allowed
};

double nlopt_objective(const std::vector<double>& u, std::vector<double>&, void* data) {
  auto* s = static_cast<Search*>(data);
  if (s->left == 0) throw nlopt::forced_stop();
  --s->left;
  std::vector<double> x(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) x[i] = to_gain((*s->dims)[i], u[i]);
  return s->evaluate(x);
}

}  // namespace

TuneResult tune(const Registry& registry, const TuneOptions& o, std::ostream& err) {
  if (o.budget < 1 || o.budget > kMaxTuneBudget)
    throw ScenarioError("--budget " + std::to_string(o.budget) + ": must be in [1, " +
                        std::to_string(kMaxTuneBudget) + "] closed-loop runs");
  if (o.jobs < 1) throw ScenarioError("--jobs " + std::to_string(o.jobs) + ": expected at least 1");
  const TuneObjective objective =
      o.objective.empty() ? TuneObjective{} : load_tune_objective(o.objective);
  const std::string scenario_text = read_input_file(o.scenario, "scenario file");
  // the scenario must load as it is, with that controller
  (void)load_scenario_text(scenario_text, o.scenario, registry, {{}, {o.controller}});
  const YAML::Node base = YAML::Load(scenario_text);
  TuneResult result;
  result.dimensions = search_space(registry, o, objective, YAML::Clone(base));
  const auto& dims = result.dimensions;
  const std::uint64_t evaluations = o.budget / objective.training_draws;
  if (evaluations < 2)
    throw ScenarioError("--budget " + std::to_string(o.budget) + ": " +
                        std::to_string(objective.training_draws) +
                        " training draws per evaluation leave " + std::to_string(evaluations) +
                        " evaluations; at least 2 (the start and one other)");
  // every range's ends must be gains the controller accepts, the others at their start
  for (std::size_t i = 0; i < dims.size(); ++i) {
    for (double end : {dims[i].low, dims[i].high}) {
      std::vector<double> x;
      for (const auto& d : dims) x.push_back(d.start);
      x[i] = end;
      YAML::Node tree = YAML::Clone(base);
      apply_gains(tree, o.controller, dims, x);
      try {
        (void)load_scenario_text(emit_scenario(tree), o.scenario, registry, {{}, {o.controller}});
      } catch (const ScenarioError& e) {
        throw ScenarioError("controllers." + o.controller + "." + dims[i].label() + ": range [" +
                            format_number(dims[i].low) + ", " + format_number(dims[i].high) +
                            "]: at " + format_number(end) + " the controller is rejected: " +
                            e.what());
      }
    }
  }
  const Campaign training =
      draw_set(registry, o, objective, objective.training_draws, objective.training_seed);
  const Campaign held_out =
      draw_set(registry, o, objective, objective.held_out_draws, objective.held_out_seed);

  check_output_target(o.out_dir);
  const Evaluator train(registry, training, o, dims);
  std::vector<double> start;
  for (const auto& d : dims) start.push_back(d.start);
  // the start's runs set the reference; its evaluation is recorded from them
  const std::vector<RunScore> start_runs = train.runs(start);
  const Reference ref = reference_of(start_runs, objective);
  int start_failed = 0;
  const double start_score = score_of(start_runs, ref, objective, start_failed);
  // a failed run must never beat the start, or the search would go looking for failures
  if (!(objective.w_failure > start_score))
    throw ScenarioError((o.objective.empty() ? std::string("the default objective")
                                             : "objective " + o.objective) +
                        ": weights.failure " + format_number(objective.w_failure) +
                        " is not above the starting gains' training score " +
                        format_general(start_score, 4) +
                        ": a failed run would score better than the start; raise it well above");
  std::filesystem::create_directories(o.out_dir);
  write_file_atomic(o.out_dir + "/" + kOutputMarker, "robosmc tune\n");
  nlohmann::json fingerprint = {{"scenario", sha256_hex(scenario_text)},
                                {"controller", o.controller},
                                {"budget", o.budget},
                                {"seed", o.seed},
                                {"objective", o.objective.empty()
                                                  ? std::string("defaults")
                                                  : sha256_hex(read_input_file(o.objective,
                                                                               "objective file"))}};
  TuneRecords records(o.out_dir + "/tune.sqlite", fingerprint.dump(), o.resume);
  if (!records.find(gains_text(start)))
    records.add(0, "start", gains_text(start), start_score, start_failed, training.runs());
  std::uint64_t done = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x = start;
  std::string stage = "start";
  auto evaluate = [&](const std::vector<double>& x) {
    const std::string key = gains_text(x);
    double score;
    int failed;
    if (const auto* cached = records.find(key)) {
      score = cached->first;
      failed = cached->second;
    } else {
      score = score_of(train.runs(x), ref, objective, failed);
      records.add(done, stage, key, score, failed, training.runs());
    }
    ++done;
    if (score < best) {
      best = score;
      best_x = x;
    }
    result.best_so_far.push_back(best);
    if (!o.quiet)
      err << "tune: evaluation " << done << "/" << evaluations << " (" << stage << ") score "
          << format_general(score, 4) << (failed ? " (" + std::to_string(failed) + " failed)" : "")
          << ", best " << format_general(best, 4) << '\n'
          << std::flush;
    return std::isfinite(score) ? score : objective.w_failure;
  };
  result.start = start;
  result.start_training = evaluate(start);

  // the global stage, then the local one from its best point
  const auto n = static_cast<unsigned>(dims.size());
  std::vector<double> lo(n, 0.0), hi(n, 1.0), u(n);
  nlopt::srand(o.seed);
  Search search{&dims, evaluate, 0};
  const std::uint64_t rest = evaluations - 1;
  const std::uint64_t global = rest * 6 / 10;
  auto run_stage = [&](nlopt::algorithm algorithm, std::uint64_t budget, const char* name) {
    if (budget == 0) return;
    stage = name;
    nlopt::opt opt(algorithm, n);
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_min_objective(nlopt_objective, &search);
    opt.set_maxeval(static_cast<int>(budget));
    if (algorithm == nlopt::GN_CRS2_LM) opt.set_population(crs2_population(n, budget));
    search.left = budget;
    for (unsigned i = 0; i < n; ++i) u[i] = std::clamp(to_unit(dims[i], best_x[i]), 0.0, 1.0);
    double f = 0.0;
    try {
      opt.optimize(u, f);
    } catch (const nlopt::forced_stop&) {
    } catch (const nlopt::roundoff_limited&) {
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("NLopt (") + name + "): " + e.what());
    }
  };
  run_stage(nlopt::GN_CRS2_LM, global, "global: CRS2-LM");
  run_stage(nlopt::LN_BOBYQA, rest - global, "local: BOBYQA");
  // BOBYQA can stop early (converged): the budget it leaves is unused, and said so
  result.evaluations = done;
  result.runs = done * training.runs();
  result.tuned = best_x;
  result.tuned_training = best;

  const Evaluator judge(registry, held_out, o, dims);
  int failed_start = 0, failed_tuned = 0;
  const std::vector<RunScore> held_start = judge.runs(start), held_tuned = judge.runs(best_x);
  result.start_held_out = score_of(held_start, ref, objective, failed_start);
  result.tuned_held_out = score_of(held_tuned, ref, objective, failed_tuned);
  result.start_held_out_metrics = means_of(held_start);
  result.tuned_held_out_metrics = means_of(held_tuned);

  nlohmann::json dims_json = nlohmann::json::array();
  for (std::size_t i = 0; i < dims.size(); ++i)
    dims_json.push_back({{"gain", dims[i].label()},
                         {"low", dims[i].low},
                         {"high", dims[i].high},
                         {"log", dims[i].log},
                         {"start", start[i]},
                         {"tuned", best_x[i]}});
  for (std::size_t i = 0; i < dims.size(); ++i)
    if (dims[i].element == TuneDimension::kWholeList) {
      nlohmann::json& d = dims_json[i];
      d["scenario_list"] = dims[i].list;
      d["tuned_list"] = nlohmann::json::parse(dims[i].value_text(best_x[i]));
    }
  result.json = {
      {"scenario", o.scenario},
      {"controller", o.controller},
      {"budget", {{"runs", o.budget}, {"used_runs", result.runs}, {"evaluations", done},
                  {"evaluations_allowed", evaluations}}},
      {"algorithm", "NLopt CRS2-LM on 60 % of the evaluations, then BOBYQA from its best"},
      {"crs2_population", crs2_population(static_cast<unsigned>(dims.size()), global)},
      {"seed", o.seed},
      {"objective",
       {{"file", o.objective.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.objective)},
        {"weights", {{"rms", objective.w_rms}, {"chattering", objective.w_chattering},
                     {"energy", objective.w_energy}, {"saturation", objective.w_saturation},
                     {"failure", objective.w_failure}}},
        {"scales", {{"rms_norm", ref.rms}, {"chattering", ref.chattering},
                    {"control_energy", ref.energy}}},
        {"scales_from", std::isnan(objective.scale_rms) ? "the start's training means"
                                                        : "the objective file"},
        {"error_bound", objective.error_bound},
        {"training", {{"draws", objective.training_draws}, {"seed", objective.training_seed}}},
        {"held_out", {{"draws", objective.held_out_draws}, {"seed", objective.held_out_seed}}}}},
      {"gains", dims_json},
      {"start", {{"training", result.start_training}, {"held_out", result.start_held_out},
                 {"held_out_metrics", metrics_json(result.start_held_out_metrics)}}},
      {"tuned", {{"training", result.tuned_training}, {"held_out", result.tuned_held_out},
                 {"held_out_metrics", metrics_json(result.tuned_held_out_metrics)}}},
      {"convergence", result.best_so_far}};
  return result;
}

int run_tune(const Registry& registry, const TuneOptions& o, std::ostream& out,
             std::ostream& err) {
  TuneResult r;
  try {
    if (o.out_dir.empty()) throw ScenarioError("--out: expected a folder");
    r = tune(registry, o, err);
  } catch (const ScenarioError& e) {
    err << "robosmc tune: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "robosmc tune: " << e.what() << '\n';
    return kExitFailure;
  }
  write_file_atomic(o.out_dir + "/tune.json", r.json.dump(2) + "\n");
  out << "tuned " << o.controller << " of " << o.scenario << ": " << r.evaluations
      << " evaluations, " << r.runs << " closed-loop runs (budget " << o.budget << ")\n";
  const Table t({{"gain", 18}, {"start", 14}, {"tuned", 14}, {"range", 0}}, "  ");
  t.header(out);
  for (std::size_t i = 0; i < r.dimensions.size(); ++i) {
    const auto& d = r.dimensions[i];
    t.row(out, {d.label(), format_general(r.start[i], 6), format_general(r.tuned[i], 6),
                "[" + format_general(d.low, 4) + ", " + format_general(d.high, 4) + "]" +
                    (d.log ? " log" : "")});
  }
  out << "  score: training " << format_general(r.start_training, 4) << " -> "
      << format_general(r.tuned_training, 4) << ", held-out "
      << format_general(r.start_held_out, 4) << " -> " << format_general(r.tuned_held_out, 4)
      << '\n';
  const TuneMetrics& a = r.start_held_out_metrics;
  const TuneMetrics& b = r.tuned_held_out_metrics;
  out << "  held-out means (" << b.runs << " draws): ||e||_RMS " << format_general(a.rms, 4)
      << " -> " << format_general(b.rms, 4) << " rad, chattering "
      << format_general(a.chattering, 4) << " -> " << format_general(b.chattering, 4)
      << " N m/s, failed " << a.failed << " -> " << b.failed << '\n'
      << "  in " << o.out_dir << "/tune.json (every evaluation in tune.sqlite)\n";
  return kExitOk;
}

}  // namespace robosmc::app
