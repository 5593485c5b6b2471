#include "app/campaign/campaign_file.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "app/scenario/limits.hpp"
#include "app/scenario/yaml_node.hpp"

namespace robosmc::app {
namespace {

// the shortest text that reads back as the same double
std::string shortest(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

std::string flow_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

// ---- reading the file ----------------------------------------------------------------------

Distribution distribution(const YamlNode& node, EditKind edit) {
  static const char* kinds[] = {"uniform", "loguniform", "normal", "choice"};
  int found = -1;
  for (int k = 0; k < 4; ++k)
    if (node.has(kinds[k])) {
      if (found >= 0)
        node.fail(kinds[k], std::string("a distribution is one of uniform, loguniform, normal, "
                                        "choice; this one names both ") +
                                kinds[found] + " and " + kinds[k]);
      found = k;
    }
  if (found < 0) node.fail("", "expected a distribution: uniform, loguniform, normal or choice");
  Distribution d;
  d.kind = static_cast<Distribution::Kind>(found);
  const std::string key = kinds[found];
  if (d.kind == Distribution::Kind::choice) {
    for (const YamlNode& v : node.sequence(key)) {
      if (edit != EditKind::set && !number_of(v.raw()))
        v.fail("", "a choice for scale or add must be a number");
      d.choices.push_back(YAML::Clone(v.raw()));
    }
    if (d.choices.empty()) node.fail(key, "expected at least one value to choose from");
  } else {
    const Vector ab = node.list(key);
    if (ab.size() != 2 || !ab.allFinite())
      node.fail(key, "expected two finite numbers: " +
                         std::string(d.kind == Distribution::Kind::normal ? "[mean, sd]"
                                                                          : "[low, high]"));
    d.a = ab[0];
    d.b = ab[1];
    if (d.kind == Distribution::Kind::normal && !(d.b >= 0.0))
      node.fail(key, "normal [mean, sd]: sd = " + shortest(d.b) + " must be >= 0");
    if (d.kind != Distribution::Kind::normal && !(d.a < d.b))
      node.fail(
          key, "[low, high] = [" + shortest(d.a) + ", " + shortest(d.b) + "]: expected low < high");
    if (d.kind == Distribution::Kind::loguniform && !(d.a > 0.0))
      node.fail(key, "loguniform [low, high]: low = " + shortest(d.a) + " must be > 0");
  }
  node.reject_unknown_keys();
  return d;
}

Dimension dimension(const YamlNode& node) {
  Dimension dim;
  dim.key = node.string("key");
  if (dim.key.empty() || dim.key.front() == '.' || dim.key.back() == '.' ||
      dim.key.find("..") != std::string::npos)
    node.fail("key", "expected a dotted path into the scenario, e.g. plant.masses");
  static const std::pair<const char*, EditKind> edits[] = {
      {"set", EditKind::set}, {"scale", EditKind::scale}, {"add", EditKind::add}};
  const char* edit_key = nullptr;
  for (const auto& [word, edit] : edits)
    if (node.has(word)) {
      if (edit_key)
        node.fail(word, std::string("a dimension has one of set, scale or add; this one has ") +
                            edit_key + " and " + word);
      edit_key = word;
      dim.edit = edit;
    }
  if (!edit_key)
    node.fail("", "expected one of set, scale or add (a list = a grid, a map = a distribution)");
  const YamlNode values = node.child(edit_key);
  if (values.raw().IsSequence()) {
    if (values.raw().size() == 0) node.fail(edit_key, "expected at least one grid value");
    if (values.raw().size() > kMaxGridValues)
      node.fail(edit_key, std::to_string(values.raw().size()) + " grid values; the limit is " +
                              std::to_string(kMaxGridValues));
    for (const YamlNode& v : values.elements()) {
      if (dim.edit != EditKind::set && !number_of(v.raw()))
        v.fail("", std::string("a grid value of ") + edit_key + " must be a number");
      dim.grid.push_back(YAML::Clone(v.raw()));
    }
  } else if (values.raw().IsMap()) {
    dim.distribution = distribution(values, dim.edit);
  } else {
    node.fail(edit_key, "expected a list (a grid) or a map (a distribution)");
  }
  dim.per_element = node.boolean("per_element", false);
  if (dim.per_element && dim.is_grid())
    node.fail("per_element", "applies to a distribution, not to a grid");
  if (node.has("labels")) {
    if (!dim.is_grid()) node.fail("labels", "names grid values; this dimension has none");
    for (const YamlNode& l : node.sequence("labels")) {
      if (!l.raw().IsScalar()) l.fail("", "expected a word");
      dim.labels.push_back(l.raw().Scalar());
    }
    if (dim.labels.size() != dim.grid.size())
      node.fail("labels",
                "expected " + std::to_string(dim.grid.size()) + " labels, one per grid value");
  } else {
    node.accept("labels");
    for (const YAML::Node& v : dim.grid) dim.labels.push_back(flow_text(v));
  }
  node.reject_unknown_keys();
  return dim;
}

// ---- applying an edit ------------------------------------------------------------------------

std::vector<std::string> split_path(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  return parts;
}

// The nodes `key` names in `root`, each once (aliases share a node: `a: &m …, b: *m` is one
// target). With `create`, a missing last key of a map is made (as --set does).
std::vector<YAML::Node> targets(YAML::Node root, const std::string& key, bool create) {
  const std::vector<std::string> parts = split_path(key);
  std::vector<YAML::Node> level{root};
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const std::string& part = parts[p];
    const bool last = p + 1 == parts.size();
    std::vector<YAML::Node> next;
    auto keep = [&next](YAML::Node n) {
      for (const YAML::Node& seen : next)
        if (seen.is(n)) return;
      next.push_back(n);
    };
    for (YAML::Node& node : level) {
      if (node.IsSequence()) {
        for (std::size_t j = 0; j < node.size(); ++j) {
          YAML::Node e = node[j];
          if (part == "*" || part == std::to_string(j) ||
              (e.IsMap() && e["name"] && e["name"].IsScalar() && e["name"].Scalar() == part))
            keep(e);
        }
      } else if (node.IsMap()) {
        if (part == "*") {
          for (auto kv : node) keep(kv.second);
        } else if (node[part].IsDefined()) {
          keep(node[part]);
        } else if (create && last) {
          node[part] = YAML::Node(YAML::NodeType::Null);
          keep(node[part]);
        }
      }
    }
    if (next.empty())
      throw ScenarioError("'" + key + "': the scenario has nothing at '" + part + "'");
    level = std::move(next);
  }
  return level;
}

// Applies `op` with factor/offset values (one per element in order, or one for all).
void edit_numbers(YAML::Node target, EditKind edit, const std::vector<double>& by,
                  const std::string& key, std::size_t& used) {
  auto apply = [&](YAML::Node scalar) {
    const auto v = number_of(scalar);
    if (!v)
      throw ScenarioError("'" + key + "' holds '" + flow_text(scalar) +
                          "', not a number or a list of numbers");
    const double b = by.size() == 1 ? by[0] : by.at(used++);
    scalar = shortest(edit == EditKind::scale ? *v * b : *v + b);
  };
  if (target.IsScalar()) {
    apply(target);
  } else if (target.IsSequence()) {
    for (std::size_t i = 0; i < target.size(); ++i) apply(target[i]);
  } else {
    throw ScenarioError("'" + key + "' is not a number or a list of numbers");
  }
}

std::size_t element_count(const std::vector<YAML::Node>& nodes) {
  std::size_t n = 0;
  for (const YAML::Node& t : nodes) n += t.IsSequence() ? t.size() : 1;
  return n;
}

// ---- drawing ---------------------------------------------------------------------------------

double canonical(std::mt19937_64& rng) {
  return std::generate_canonical<double, 53>(rng);
}

double draw(const Distribution& d, std::mt19937_64& rng) {
  switch (d.kind) {
    case Distribution::Kind::uniform:
      return d.a + (d.b - d.a) * canonical(rng);
    case Distribution::Kind::loguniform:
      return std::exp(std::log(d.a) + (std::log(d.b) - std::log(d.a)) * canonical(rng));
    case Distribution::Kind::normal: {
      // Box–Muller, as the simulator's noise: the same sequence on every standard library
      const double u1 = 1.0 - canonical(rng);
      const double u2 = canonical(rng);
      return d.a + d.b * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    }
    case Distribution::Kind::choice:
      break;
  }
  return 0.0;
}

std::size_t pick(std::size_t n, std::mt19937_64& rng) {
  return std::min(n - 1, static_cast<std::size_t>(canonical(rng) * static_cast<double>(n)));
}

// Applies dimension `dim` with grid value `grid_index` (grid) or draws from `rng`, and describes
// what it did in `record`.
void apply_dimension(YAML::Node tree, const Dimension& dim, std::size_t grid_index,
                     std::mt19937_64& rng, nlohmann::json& record) {
  record = {{"key", dim.key},
            {"edit", dim.edit == EditKind::set     ? "set"
                     : dim.edit == EditKind::scale ? "scale"
                                                   : "add"}};
  std::vector<YAML::Node> nodes = targets(tree, dim.key, dim.edit == EditKind::set);
  std::optional<YAML::Node> value;  // for set
  std::vector<double> by;
  if (dim.is_grid()) {
    record["label"] = dim.labels[grid_index];
    if (dim.edit == EditKind::set)
      value = dim.grid[grid_index];
    else
      by = {*number_of(dim.grid[grid_index])};
  } else if (dim.distribution->kind == Distribution::Kind::choice) {
    const std::size_t c = pick(dim.distribution->choices.size(), rng);
    record["label"] = flow_text(dim.distribution->choices[c]);
    if (dim.edit == EditKind::set)
      value = dim.distribution->choices[c];
    else
      by = {*number_of(dim.distribution->choices[c])};
  } else {
    const std::size_t count = dim.per_element ? element_count(nodes) : 1;
    for (std::size_t i = 0; i < count; ++i) by.push_back(draw(*dim.distribution, rng));
    if (dim.edit == EditKind::set && !dim.per_element) value = YAML::Node(shortest(by[0]));
  }
  if (value) {
    for (YAML::Node& n : nodes) n = YAML::Clone(*value);
    record["by"] = by.empty() ? nlohmann::json(flow_text(*value)) : nlohmann::json(by[0]);
    return;
  }
  std::size_t used = 0;
  if (dim.edit == EditKind::set) {  // per element: each element set to its own draw
    for (YAML::Node& n : nodes) {
      if (n.IsSequence()) {
        for (std::size_t i = 0; i < n.size(); ++i) n[i] = shortest(by.at(used++));
      } else {
        n = shortest(by.at(used++));
      }
    }
  } else {
    for (YAML::Node& n : nodes) edit_numbers(n, dim.edit, by, dim.key, used);
  }
  record["by"] = by.size() == 1 ? nlohmann::json(by[0]) : nlohmann::json(by);
}

}  // namespace

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) noexcept {
  // SplitMix64 of the pair: a good mix of nearby inputs, so run i and i+1 are unrelated
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return (z ^ (z >> 31)) >> 1;
}

std::uint64_t Campaign::grid_points() const {
  std::uint64_t g = 1;
  for (const Dimension& d : dimensions)
    if (d.is_grid()) g *= d.grid.size();
  return g;
}

RunPlanner::RunPlanner(const Campaign& campaign)
    : campaign_(&campaign), base_(YAML::Load(campaign.scenario_text)) {}

RunPlan plan_run(const Campaign& campaign, std::uint64_t index) {
  return RunPlanner(campaign).plan(index);
}

RunPlan RunPlanner::plan(std::uint64_t index) const {
  const Campaign& c = *campaign_;
  RunPlan plan;
  plan.index = index;
  plan.grid_point = index / c.draws;
  plan.draw = index % c.draws;
  plan.seed = derive_seed(c.seed, plan.draw);
  YAML::Node tree = YAML::Clone(base_);
  if (c.seed_per_run) tree["seed"] = std::to_string(plan.seed);
  // the grid point's index per grid dimension, the last dimension varying fastest
  std::vector<std::size_t> grid_index(c.dimensions.size(), 0);
  std::uint64_t rest = plan.grid_point;
  for (std::size_t j = c.dimensions.size(); j-- > 0;)
    if (c.dimensions[j].is_grid()) {
      grid_index[j] = rest % c.dimensions[j].grid.size();
      rest /= c.dimensions[j].grid.size();
    }
  nlohmann::json parameters = nlohmann::json::array();
  for (std::size_t j = 0; j < c.dimensions.size(); ++j) {
    std::mt19937_64 rng(derive_seed(plan.seed, j + 1));
    nlohmann::json record;
    try {
      apply_dimension(tree, c.dimensions[j], grid_index[j], rng, record);
    } catch (const ScenarioError& e) {
      throw ScenarioError(c.file + ": vary[" + std::to_string(j) + "]: " + e.what());
    }
    parameters.push_back(std::move(record));
  }
  YAML::Emitter out;
  out << tree;
  plan.scenario = std::string(out.c_str()) + "\n";
  plan.parameters = parameters.dump();
  return plan;
}

Campaign load_campaign(const std::string& path, const Registry& registry,
                       std::uint64_t draws_override) {
  return load_campaign_text(read_input_file(path, "campaign file"), path, registry, draws_override);
}

Campaign load_campaign_text(const std::string& text, const std::string& path,
                            const Registry& registry, std::uint64_t draws_override) {
  Campaign c;
  c.file = path;
  c.text = text;
  // the grid's labels and values go into the records' JSON: UTF-8 only
  if (auto err = check_utf8(text, true)) throw ScenarioError(path + ": " + err->message);
  c.sha256 = sha256_hex(c.text);
  YAML::Node tree = parse_yaml_map(c.text, path, "campaign");
  const YamlNode root(tree, "", path);
  c.name = root.string("name");
  c.description = root.string("description", "");
  const std::string scenario = root.string("scenario");
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  c.scenario_file =
      std::filesystem::path(scenario).is_absolute() ? scenario : (base / scenario).string();
  std::error_code ec;  // a name the file system refuses (too long, say) is no file either
  if (!std::filesystem::is_regular_file(c.scenario_file, ec))
    root.fail("scenario", "no scenario file at " + c.scenario_file);
  c.scenario_text = read_input_file(c.scenario_file, "scenario file");
  for (const YamlNode& name : root.sequence("controllers", false)) {
    if (!name.raw().IsScalar()) name.fail("", "expected a controller's name");
    c.controllers.push_back(name.raw().Scalar());
  }
  c.seed = root.unsigned_integer("seed", 1);
  const long draws = root.integer("draws", 1);
  if (draws < 1) root.fail("draws", "expected at least 1 draw, got " + std::to_string(draws));
  c.draws = draws_override > 0 ? draws_override : static_cast<std::uint64_t>(draws);
  c.seed_per_run =
      root.enumeration<bool>("noise_seed", true, {{"per_run", true}, {"fixed", false}});
  c.error_bound = root.number("error_bound", 0.0);
  if (!(c.error_bound >= 0.0) || !std::isfinite(c.error_bound))
    root.fail("error_bound", "expected a bound >= 0 [rad] (0 = none)");
  for (const YamlNode& d : root.sequence("vary", false)) c.dimensions.push_back(dimension(d));
  if (root.has("statistics")) {
    const YamlNode s = root.child("statistics");
    const long resamples = s.integer("bootstrap_resamples", c.bootstrap_resamples);
    if (resamples < 100 || resamples > 1'000'000)
      s.fail("bootstrap_resamples", "expected 100 to 1000000 resamples");
    c.bootstrap_resamples = static_cast<int>(resamples);
    c.confidence_level = s.number("confidence_level", c.confidence_level);
    if (!(c.confidence_level > 0.0 && c.confidence_level < 1.0))
      s.fail("confidence_level", "expected a level in (0, 1), e.g. 0.95");
    s.reject_unknown_keys();
  }
  root.accept("statistics");
  root.reject_unknown_keys();

  // the run count, before anything is sized by it
  long double runs = c.draws;
  for (const Dimension& d : c.dimensions)
    if (d.is_grid()) runs *= static_cast<long double>(d.grid.size());
  if (runs > static_cast<long double>(kMaxCampaignRuns))
    root.fail(draws_override > 0 ? "draws" : "vary",
              "the campaign has " + std::to_string(static_cast<double>(runs)) +
                  " runs; the limit is " + std::to_string(kMaxCampaignRuns));

  // every grid value and a first draw applied and loaded: a bad key or value fails now
  std::size_t widest = 1;
  for (const Dimension& d : c.dimensions) widest = std::max(widest, d.grid.size());
  const LoadOptions options{{}, c.controllers};
  const RunPlanner planner(c);
  for (std::size_t v = 0; v < widest; ++v) {
    std::uint64_t point = 0;
    for (const Dimension& d : c.dimensions)
      if (d.is_grid()) point = point * d.grid.size() + std::min(v, d.grid.size() - 1);
    const RunPlan plan = planner.plan(point * c.draws);
    try {
      load_scenario_text(plan.scenario, c.scenario_file, registry, options);
    } catch (const ScenarioError& e) {
      throw ScenarioError(path + ": run " + std::to_string(plan.index) +
                          " (the scenario with the campaign's edits): " + e.what());
    }
  }
  return c;
}

}  // namespace robosmc::app
