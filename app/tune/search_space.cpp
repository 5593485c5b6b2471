// robosmc tune's search space (search_space.hpp): the dimensions from the gains a controller type
// declares, the unit cube they are searched in, and the gains written back into a scenario.
#include "app/tune/search_space.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/output/table.hpp"
#include "app/scenario/limits.hpp"
#include "app/scenario/yaml_node.hpp"

namespace robosmc::app {
namespace {

YAML::Node controller_node(YAML::Node& tree, const std::string& name) {
  for (YAML::Node c : tree["controllers"])
    if (c["name"] && c["name"].as<std::string>() == name) return c;
  throw ScenarioError("no controller named '" + name + "' in the scenario");
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace

void set_gains(YAML::Node c, const std::vector<TuneDimension>& dims,
               const std::vector<double>& x) {
  for (std::size_t i = 0; i < dims.size(); ++i) {
    const TuneDimension& d = dims[i];
    if (d.element == TuneDimension::kScalar) {
      c[d.key] = x[i];
    } else if (d.element == TuneDimension::kWholeList) {
      for (std::size_t k = 0; k < d.list.size(); ++k) c[d.key][k] = d.list[k] * x[i];
    } else {
      c[d.key][static_cast<std::size_t>(d.element)] = x[i];
    }
  }
}

void apply_gains(YAML::Node& tree, const std::string& controller,
                 const std::vector<TuneDimension>& dims, const std::vector<double>& x) {
  set_gains(controller_node(tree, controller), dims, x);
}

std::string emit_scenario(const YAML::Node& tree) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << tree;
  return e.c_str();
}

std::vector<TuneDimension> search_space(const Registry& registry, const TuneOptions& o,
                                        const TuneObjective& objective, YAML::Node tree) {
  YAML::Node node = controller_node(tree, o.controller);
  const std::string type = node["type"] ? node["type"].as<std::string>() : "";
  const ControllerType* ct = nullptr;
  for (const auto& t : registry.controllers())
    if (t.type == type) ct = &t;
  if (!ct) throw ScenarioError("controller '" + o.controller + "': unknown type '" + type + "'");
  if (ct->tunable.empty())
    throw ScenarioError("controller '" + o.controller + "' (" + type +
                        ") declares no tunable gains: robosmc tune cannot search it");
  const std::vector<KeyDoc> docs = ct->keys ? ct->keys() : std::vector<KeyDoc>{};
  for (const auto& r : objective.ranges)
    if (std::none_of(ct->tunable.begin(), ct->tunable.end(),
                     [&r](const TunableGain& g) { return g.key == r.key; }))
      throw ScenarioError("objective: ranges." + r.key + ": " + type +
                          " has no tunable gain of that name");
  std::vector<TuneDimension> dims;
  const std::string at = "controllers." + o.controller + ".";
  for (const TunableGain& g : ct->tunable) {
    YAML::Node value = node[g.key];
    if (!value) {  // the type's default, when it is a number
      for (const auto& d : docs)
        if (d.name == g.key) {
          try {
            value = YAML::Load(d.value);
          } catch (const YAML::Exception&) {
          }
        }
      if (!value || !number_of(value))
        throw ScenarioError(at + g.key + ": no number to start from in the scenario (its " +
                            "default is not one); give one");
    }
    std::vector<std::pair<int, double>> starts;
    std::vector<double> list;
    if (value.IsSequence()) {
      for (std::size_t k = 0; k < value.size(); ++k) {
        const auto v = number_of(value[k]);
        if (!v) throw ScenarioError(at + g.key + "[" + std::to_string(k) + "]: not a number");
        starts.push_back({static_cast<int>(k), *v});
        list.push_back(*v);
      }
    } else {
      const auto v = number_of(value);
      if (!v) throw ScenarioError(at + g.key + ": not a number");
      starts.push_back({TuneDimension::kScalar, *v});
    }
    // a list as one factor: only for a range relative to the scenario's value
    const bool factor = objective.list_gains == TuneObjective::ListGains::one_factor &&
                        value.IsSequence() && g.relative;
    const TuneObjective::Range* range = nullptr;
    for (const auto& r : objective.ranges)
      if (r.key == g.key) range = &r;
    if (factor) {
      if (range)
        throw ScenarioError("objective: ranges." + g.key + ": " + o.controller + "'s " + g.key +
                            " is a list searched as one factor (list_gains: one_factor), whose "
                            "range is the declared factors; remove the absolute range");
      TuneDimension d{g.key, TuneDimension::kWholeList, 1.0, g.low, g.high, g.log, list};
      dims.push_back(d);
      continue;
    }
    for (const auto& [element, start] : starts) {
      TuneDimension d{g.key, element, start, 0.0, 0.0, g.log, {}};
      if (range) {
        d.low = range->low;
        d.high = range->high;
        d.log = range->log;
      } else if (g.relative) {
        d.low = start * g.low;
        d.high = start * g.high;
      } else {
        d.low = g.low;
        d.high = g.high;
      }
      const std::string name = at + d.label();
      if (!(d.low < d.high) || !std::isfinite(d.low) || !std::isfinite(d.high))
        throw ScenarioError(name + ": range [" + format_number(d.low) + ", " +
                            format_number(d.high) + "]: expected finite low < high" +
                            (range ? ""
                                   : " (the start value times the declared factors; a start of 0 "
                                     "needs an absolute range in the objective's ranges)"));
      if (d.log && !(d.low > 0.0))
        throw ScenarioError(name + ": range [" + format_number(d.low) + ", " +
                            format_number(d.high) + "] is searched on a log scale: low must be > 0");
      if (!(start >= d.low && start <= d.high))
        throw ScenarioError(name + ": the scenario's " + format_number(start) +
                            " is outside the range [" + format_number(d.low) + ", " +
                            format_number(d.high) + "]");
      dims.push_back(d);
    }
  }
  return dims;
}

double to_gain(const TuneDimension& d, double u) {
  u = std::clamp(u, 0.0, 1.0);
  return d.log ? d.low * std::pow(d.high / d.low, u) : d.low + (d.high - d.low) * u;
}
double to_unit(const TuneDimension& d, double x) {
  return d.log ? std::log(x / d.low) / std::log(d.high / d.low) : (x - d.low) / (d.high - d.low);
}

std::string gains_text(const std::vector<double>& x) {
  std::string t = "[";
  for (std::size_t i = 0; i < x.size(); ++i) t += (i ? ", " : "") + number_text(x[i]);
  return t + "]";
}

std::string TuneDimension::label() const {
  if (element == kScalar) return key;
  if (element == kWholeList) return key + " (factor)";
  return key + "[" + std::to_string(element) + "]";
}

std::string TuneDimension::value_text(double x) const {
  if (element != kWholeList) return number_text(x);
  std::vector<double> values;
  for (double v : list) values.push_back(v * x);
  return gains_text(values);
}

unsigned crs2_population(unsigned n, std::uint64_t evaluations) {
  const std::uint64_t nlopt_default = 10ull * (n + 1);
  if (evaluations >= 3 * nlopt_default) return static_cast<unsigned>(nlopt_default);
  return static_cast<unsigned>(std::max<std::uint64_t>(n + 2, evaluations / 3));
}

}  // namespace robosmc::app
