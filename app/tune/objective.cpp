// `robosmc tune`'s objective file (docs/tuning.md): weights, scales, the error bound, the
// training and held-out draws, their campaign dimensions and absolute ranges.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "app/scenario/limits.hpp"
#include "app/scenario/yaml_node.hpp"
#include "app/tune/tuner.hpp"

namespace robosmc::app {
namespace {

double weight(const YamlNode& w, const std::string& key, double fallback) {
  const double v = w.number(key, fallback);
  if (!std::isfinite(v) || v < 0.0)
    w.fail(key, "weight " + format_number(v) + ": must be finite and >= 0");
  return v;
}

std::uint64_t draws_of(const YamlNode& node, std::uint64_t fallback) {
  const std::uint64_t d = node.unsigned_integer("draws", fallback);
  if (d < 1 || d > 100'000) node.fail("draws", std::to_string(d) + ": must be in [1, 100000]");
  return d;
}

}  // namespace

TuneObjective load_tune_objective(const std::string& path) {
  TuneObjective obj;
  const std::string text = read_input_file(path, "objective file");
  // its ranges' keys and its vary go into messages and the draws' campaign: UTF-8 only
  if (auto err = check_utf8(text, true)) throw ScenarioError(path + ": " + err->message);
  YAML::Node tree = parse_yaml_map(text, path, "objective");
  const YamlNode root(tree, "", path);
  obj.error_bound = root.number("error_bound", 0.0);
  if (!std::isfinite(obj.error_bound) || obj.error_bound < 0.0)
    root.fail("error_bound", format_number(obj.error_bound) + " rad: must be finite and >= 0");
  if (root.has("scales")) {
    const YamlNode sc = root.child("scales");
    auto scale = [&sc](const char* key) {
      const double v = sc.number(key, std::numeric_limits<double>::quiet_NaN());
      if (sc.has(key) && !(std::isfinite(v) && v > 0.0))
        sc.fail(key, "scale " + format_number(v) + ": must be finite and > 0");
      return v;
    };
    obj.scale_rms = scale("rms");
    obj.scale_chattering = scale("chattering");
    obj.scale_energy = scale("energy");
    sc.reject_unknown_keys();
  }
  if (root.has("weights")) {
    const YamlNode w = root.child("weights");
    obj.w_rms = weight(w, "rms", obj.w_rms);
    obj.w_chattering = weight(w, "chattering", obj.w_chattering);
    obj.w_energy = weight(w, "energy", obj.w_energy);
    obj.w_saturation = weight(w, "saturation", obj.w_saturation);
    obj.w_failure = weight(w, "failure", obj.w_failure);
    w.reject_unknown_keys();
    if (obj.w_rms + obj.w_chattering + obj.w_energy + obj.w_saturation == 0.0)
      w.fail("rms", "every weight of a run's metrics is 0: nothing to minimise");
  }
  for (const char* set : {"training", "held_out"}) {
    if (!root.has(set)) continue;
    const YamlNode s = root.child(set);
    const bool training = std::string(set) == "training";
    (training ? obj.training_draws : obj.held_out_draws) =
        draws_of(s, training ? obj.training_draws : obj.held_out_draws);
    (training ? obj.training_seed : obj.held_out_seed) =
        s.unsigned_integer("seed", training ? obj.training_seed : obj.held_out_seed);
    s.reject_unknown_keys();
  }
  if (obj.training_seed == obj.held_out_seed)
    root.fail("held_out", "seed " + std::to_string(obj.held_out_seed) +
                              " is the training seed: held-out draws must differ");
  if (root.has("vary")) {
    obj.vary = root.raw()["vary"];
    if (!obj.vary.IsSequence()) root.fail("vary", "expected a list of campaign dimensions");
  }
  root.accept("vary");
  if (root.has("ranges")) {
    const YamlNode r = root.child("ranges");
    for (const auto& kv : r.raw()) {
      const std::string key = kv.first.as<std::string>();
      const YamlNode one = r.child(key);
      TuneObjective::Range range{key, one.number("low"), one.number("high"),
                                 one.boolean("log", true)};
      one.reject_unknown_keys();
      if (!(range.low < range.high) || !std::isfinite(range.low) || !std::isfinite(range.high))
        one.fail("low", "[" + format_number(range.low) + ", " + format_number(range.high) +
                            "]: expected finite low < high");
      if (range.log && !(range.low > 0.0))
        one.fail("low", format_number(range.low) + ": a log-scale range needs low > 0");
      obj.ranges.push_back(range);
    }
  }
  root.accept("ranges");
  const std::string lists = root.string("list_gains", "per_element");
  if (lists == "one_factor")
    obj.list_gains = TuneObjective::ListGains::one_factor;
  else if (lists != "per_element")
    root.fail("list_gains", "'" + lists + "': expected per_element or one_factor");
  root.reject_unknown_keys();
  return obj;
}

}  // namespace robosmc::app
