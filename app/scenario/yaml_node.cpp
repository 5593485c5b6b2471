#include "app/scenario/yaml_node.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace robosmc::app {
namespace {

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

double to_number(const YAML::Node& n, bool& ok) {
  ok = false;
  if (!n.IsScalar()) return 0.0;
  const std::string s = n.Scalar();
  // YAML spellings of special values
  if (s == ".inf" || s == "inf") { ok = true; return INFINITY; }
  if (s == "-.inf" || s == "-inf") { ok = true; return -INFINITY; }
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    ok = used == s.size();
    return v;
  } catch (const std::exception&) {
    return 0.0;
  }
}

}  // namespace

std::optional<double> number_of(const YAML::Node& node) {
  bool ok = false;
  const double v = to_number(node, ok);
  return ok ? std::optional<double>(v) : std::nullopt;
}

YamlNode::YamlNode(YAML::Node node, std::string path, std::string file,
                   std::shared_ptr<const std::vector<OverrideValue>> overrides)
    : node_(std::move(node)), path_(std::move(path)), file_(std::move(file)),
      used_(std::make_shared<std::set<std::string>>()), overrides_(std::move(overrides)) {}

namespace {
// whether `n` is `tree` or inside it (the same node, not an equal one)
bool within(const YAML::Node& tree, const YAML::Node& n) {
  if (tree.is(n)) return true;
  if (tree.IsSequence())
    for (const auto& e : tree)
      if (within(e, n)) return true;
  if (tree.IsMap())
    for (const auto& kv : tree)
      if (within(kv.first, n) || within(kv.second, n)) return true;
  return false;
}
}  // namespace

const OverrideValue* YamlNode::override_of(const YAML::Node& n) const {
  const OverrideValue* set = nullptr;
  if (overrides_)  // the last assignment wins, as in the tree
    for (const auto& o : *overrides_)
      if (within(o.value, n)) set = &o;
  return set;
}

std::string YamlNode::where(const YAML::Node& n, const std::string& key) const {
  std::ostringstream os;
  os << file_ << ": ";
  const YAML::Node& at = n.IsDefined() ? n : node_;
  const OverrideValue* set = override_of(at);
  const YAML::Mark mark = at.Mark();
  if (set)
    os << "--set " << set->assignment << ": ";
  else if (mark.line >= 0)
    os << "line " << mark.line + 1 << ": ";
  const std::string full = key.empty() ? path_ : join(path_, key);
  if (!full.empty()) os << full << ": ";
  return os.str();
}

void YamlNode::fail(const std::string& key, const std::string& what) const {
  YAML::Node n = (node_.IsMap() && !key.empty()) ? node_[key] : node_;
  throw ScenarioError(where(n, key) + what);
}

void YamlNode::fail(const Error& error) const {
  // a library message starts with the parameter's name ("kd[0] = -1 must be ..."): point at the
  // line of that key when this node has it
  const std::string& m = error.message;
  const std::string key = m.substr(0, m.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_"));
  YAML::Node at = node_;
  if (!key.empty() && node_.IsMap() && node_[key].IsDefined()) at = node_[key];
  throw ScenarioError(where(at, "") + m);
}

void YamlNode::fail_enumeration(const std::string& key, const std::string& word,
                                const std::vector<std::string_view>& known) const {
  std::string list;
  for (std::size_t i = 0; i < known.size(); ++i)
    list += std::string(i == 0 ? "" : i + 1 == known.size() ? " or " : ", ") + std::string(known[i]);
  fail(key, "expected " + list + ", got '" + word + "'");
}

bool YamlNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

void YamlNode::accept(const std::string& key) const { used_->insert(key); }

YAML::Node YamlNode::get(const std::string& key) const {
  if (!node_.IsMap()) fail("", "expected a map with the key '" + key + "'");
  used_->insert(key);
  YAML::Node n = node_[key];
  if (!n.IsDefined() || n.IsNull()) fail("", "missing key '" + key + "'");
  return n;
}

YamlNode YamlNode::child(const std::string& key) const {
  return YamlNode(get(key), join(path_, key), file_, overrides_);
}

std::vector<YamlNode> YamlNode::elements() const {
  if (!node_.IsSequence()) fail("", "expected a list");
  std::vector<YamlNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i)
    out.emplace_back(node_[i], path_ + "[" + std::to_string(i) + "]", file_, overrides_);
  return out;
}

std::vector<YamlNode> YamlNode::sequence(const std::string& key, bool required) const {
  if (!required && !has(key)) {
    used_->insert(key);
    return {};
  }
  return child(key).elements();
}

double YamlNode::number(const std::string& key) const {
  YAML::Node n = get(key);
  bool ok = false;
  const double v = to_number(n, ok);
  if (!ok) fail(key, "expected a number");
  return v;
}

double YamlNode::number(const std::string& key, double fallback) const {
  used_->insert(key);
  return has(key) ? number(key) : fallback;
}

long YamlNode::integer(const std::string& key) const {
  const double v = number(key);
  if (v != std::floor(v) || std::abs(v) > 1e15) fail(key, "expected a whole number");
  return static_cast<long>(v);
}

long YamlNode::integer(const std::string& key, long fallback) const {
  used_->insert(key);
  return has(key) ? integer(key) : fallback;
}

long YamlNode::integer(const std::string& key, long fallback, long min, long max) const {
  const long v = integer(key, fallback);
  if (v < min || v > max)
    fail(key, "expected a whole number from " + std::to_string(min) + " to " +
                  std::to_string(max) + ", got " + std::to_string(v));
  return v;
}

std::uint64_t YamlNode::unsigned_integer(const std::string& key, std::uint64_t fallback) const {
  used_->insert(key);
  if (!has(key)) return fallback;
  const YAML::Node n = get(key);
  const std::string s = n.IsScalar() ? n.Scalar() : std::string();
  if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos)
    fail(key, "expected a whole number >= 0");
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
  if (errno == ERANGE) fail(key, "expected a whole number below 2^64");
  return v;
}

bool YamlNode::boolean(const std::string& key, bool fallback) const {
  used_->insert(key);
  if (!has(key)) return fallback;
  YAML::Node n = get(key);
  if (n.IsScalar()) {
    const std::string s = n.Scalar();
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
  }
  fail(key, "expected true or false");
}

std::string YamlNode::string(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.Scalar();
}

std::string YamlNode::string(const std::string& key, const std::string& fallback) const {
  used_->insert(key);
  return has(key) ? string(key) : fallback;
}

Vector YamlNode::list(const std::string& key) const {
  YAML::Node n = get(key);
  bool ok = false;
  if (n.IsScalar()) {
    const double v = to_number(n, ok);
    if (!ok) fail(key, "expected a number or a list of numbers");
    return Vector::Constant(1, v);
  }
  if (!n.IsSequence()) fail(key, "expected a number or a list of numbers");
  Vector out(static_cast<Eigen::Index>(n.size()));
  for (std::size_t i = 0; i < n.size(); ++i) {
    out[static_cast<Eigen::Index>(i)] = to_number(n[i], ok);
    if (!ok) fail(key, "element " + std::to_string(i) + " is not a number");
  }
  return out;
}

Vector YamlNode::vector(const std::string& key, Eigen::Index n) const {
  YAML::Node node = get(key);
  const Vector v = list(key);
  if (node.IsScalar()) return Vector::Constant(n, v[0]);
  if (v.size() != n)
    fail(key, "expected " + std::to_string(n) + " values (one per joint) or one number, got " +
                  std::to_string(v.size()));
  return v;
}

Vector YamlNode::vector(const std::string& key, Eigen::Index n, const Vector& fallback) const {
  used_->insert(key);
  return has(key) ? vector(key, n) : fallback;
}

std::vector<Vector> YamlNode::rows(const std::string& key, Eigen::Index n) const {
  YamlNode seq = child(key);
  std::vector<Vector> out;
  for (const YamlNode& row : seq.elements()) {
    bool ok = false;
    if (!row.raw().IsSequence() || static_cast<Eigen::Index>(row.raw().size()) != n)
      row.fail("", "expected a list of " + std::to_string(n) + " numbers");
    Vector v(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      v[i] = to_number(row.raw()[static_cast<std::size_t>(i)], ok);
      if (!ok) row.fail("", "element " + std::to_string(i) + " is not a number");
    }
    out.push_back(v);
  }
  return out;
}

void YamlNode::reject_unknown_keys() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    // a list or a map as a key (YAML allows it: `? [a, b] : 1`) names nothing here
    if (!kv.first.IsScalar()) throw ScenarioError(where(kv.first, "") + "a key must be a word, not a list or a map");
    const std::string key = kv.first.as<std::string>();
    if (used_->count(key)) continue;
    std::string known;
    for (const auto& k : *used_) known += (known.empty() ? "" : ", ") + k;
    // a key a --set added has no line: name the assignment
    const YAML::Node& at = override_of(kv.second) ? kv.second : kv.first;
    throw ScenarioError(where(at, key) + "unknown key '" + key + "'" +
                        (known.empty() ? "" : " (known keys here: " + known + ")"));
  }
}

YAML::Node parse_yaml_map(const std::string& text, const std::string& path,
                          const std::string& what) {
  YAML::Node tree;
  try {
    tree = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(path + ": line " + std::to_string(e.mark.line + 1) +
                        ": not valid YAML: " + e.msg);
  }
  if (!tree.IsMap())
    throw ScenarioError(path + ": expected a map of " + what + " keys at the top");
  return tree;
}

OverrideValue apply_override(YAML::Node& root, const std::string& assignment,
                             const std::string& file) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ScenarioError("--set " + assignment + ": expected key=value");
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ScenarioError("--set " + assignment + ": value does not parse as YAML: " + e.msg);
  }
  // walk the dotted path; nodes are handles, so assigning through them edits the tree
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  YAML::Node node = root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    YAML::Node next;
    if (node.IsSequence()) {
      bool found = false;
      for (std::size_t j = 0; j < node.size(); ++j) {
        const bool by_index = part == std::to_string(j);
        const bool by_name = node[j].IsMap() && node[j]["name"] && node[j]["name"].Scalar() == part;
        if (by_index || by_name) {
          next = node[j];
          found = true;
          break;
        }
      }
      if (!found)
        throw ScenarioError(file + ": --set " + key + ": no element '" + part + "' in that list");
      if (last) {
        throw ScenarioError(file + ": --set " + key + ": cannot replace a whole list element");
      }
    } else if (node.IsMap() || !node.IsDefined() || node.IsNull()) {
      if (last) {
        node[part] = value;
        return {assignment, node[part]};
      }
      next = node[part];
    } else {
      throw ScenarioError(file + ": --set " + key + ": '" + part + "' is inside a scalar");
    }
    node.reset(next);
  }
  throw ScenarioError(file + ": --set " + assignment + ": expected key=value");
}

}  // namespace robosmc::app
