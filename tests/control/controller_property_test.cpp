// Property tests of the real-time contract (DESIGN.md) for every controller type the app
// registers, over every option value its keys declare (each word of a "one of" rule, both values
// of a flag) and random parameter sets around the defaults:
//  - a parameter set configure() rejects is rejected with a message naming a key the case set
//    (numbers drawn inside the interval a key's rule states, or within a factor of 3 of the
//    default, so that both sides of each rule are tried);
//  - on an accepted set, random sample sequences (sample time 0.5, 1 or 2 ms; every tenth case
//    2500 samples with the type's time keys, unit s, shrunk up to 20x, so that t_f, T', a GL
//    window and a full-memory length end inside the run) of smooth measurements and references
//    with spikes (every other case also huge values, NaN and inf): update() never writes a
//    non-finite torque, never allocates (reset() neither), a non-finite input returns
//    input_not_finite and holds the last command exactly, and signals() stays finite in the
//    cases without huge or non-finite inputs.
// ROBOSMC_CONTROLLER_CASES (default 40 per type) and ROBOSMC_CONTROLLER_SEED (default 19) set the
// count and the seed; a failure names the seed, the case, the type and the case's parameters.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "app/papers/registry.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "support/alloc_counter.hpp"
#include "support/controller_nodes.hpp"

namespace robosmc {
namespace {

unsigned long env_or(const char* name, unsigned long fallback) {
  const char* v = std::getenv(name);
  return v ? std::stoul(v) : fallback;
}

/// A key that selects one of a few values: the words of a "one of a, b, c" rule, or a flag.
struct OptionKey {
  std::string name;
  std::vector<std::string> words;
};

/// A key with a numeric default, perturbed around it.
struct NumericKey {
  std::string name;
  double value = 0.0;
  bool per_joint = false;
  bool whole = false;  ///< the default is written as a whole number: perturbed values stay whole
  bool time = false;   ///< unit s: a horizon the long cases shrink
  double low = NAN, high = NAN;  ///< the rule's "in (low, high]" interval, if it gives one
};

/// The bounds of a rule that begins "in (a, b)" / "in (a, b]" / "in [a, b]".
void interval_of(const std::string& rule, double& low, double& high) {
  if (rule.rfind("in ", 0) != 0 || rule.size() < 4) return;
  const char* p = rule.c_str() + 4;
  char* end = nullptr;
  const double a = std::strtod(p, &end);
  if (end == p || *end != ',') return;
  const double b = std::strtod(end + 1, &end);
  if (std::isfinite(a) && std::isfinite(b) && a < b) low = a, high = b;
}

std::vector<std::string> words_of(const std::string& rule) {
  const auto at = rule.find("one of ");
  if (at == std::string::npos) return {};
  std::string list = rule.substr(at + 7);
  list = list.substr(0, list.find(';'));
  std::vector<std::string> words;
  std::istringstream in(list);
  for (std::string w; std::getline(in, w, ',');) {
    while (!w.empty() && w.front() == ' ') w.erase(w.begin());
    if (!w.empty()) words.push_back(w);
  }
  return words;
}

bool parse_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

// mostly a smooth signal with noise, sometimes a spike; `wild`: sometimes a huge value or a
// non-finite one too
double random_value(std::mt19937_64& rng, double smooth, bool wild) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = u(rng);
  if (wild && r < 0.01) return std::numeric_limits<double>::quiet_NaN();
  if (wild && r < 0.015)
    return (u(rng) < 0.5 ? -1.0 : 1.0) * std::numeric_limits<double>::infinity();
  if (wild && r < 0.02) return (u(rng) < 0.5 ? -1.0 : 1.0) * 1e300;
  if (r < 0.03) return 1e3 * (u(rng) - 0.5);
  return smooth + 0.01 * (u(rng) - 0.5);
}

/// Whether `message` names `key` as a word: not inside another name (ssosm's key `m` is in
/// almost every message as a letter, so a plain substring search could not fail).
bool names_key(const std::string& message, const std::string& key) {
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (auto at = message.find(key); at != std::string::npos; at = message.find(key, at + 1)) {
    const auto end = at + key.size();
    if ((at == 0 || !word(message[at - 1])) && (end == message.size() || !word(message[end])))
      return true;
  }
  return false;
}

struct Tally {
  unsigned long accepted = 0, rejected = 0, samples = 0;
  std::map<std::string, unsigned long> ran_with;  ///< "key=word" -> accepted cases
};

TEST(ControllerProperty, EveryTypeAndOptionKeepsTheRealTimeContract) {
  const unsigned long cases = env_or("ROBOSMC_CONTROLLER_CASES", 40);
  const unsigned long seed = env_or("ROBOSMC_CONTROLLER_SEED", 19);
  const Eigen::Index n = 3;
  auto model = [] { return std::make_unique<PlanarArm>(PlanarArmParams::uniform(3, 0.5, 2.0)); };
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double sample_times[] = {1e-3, 5e-4, 2e-3};

  for (const auto& type : app::registry().controllers()) {
    std::vector<OptionKey> options;
    std::vector<NumericKey> numbers;
    for (const app::KeyDoc& k : type.keys()) {
      double v = 0.0;
      if (auto words = words_of(k.rule); !words.empty())
        options.push_back({k.name, words});
      else if (k.value == "true" || k.value == "false")
        options.push_back({k.name, {"false", "true"}});
      else if (parse_number(k.value, v)) {
        NumericKey key{k.name, v, k.per_joint, k.value.find_first_of(".eE") == std::string::npos,
                       k.unit == "s"};
        interval_of(k.rule, key.low, key.high);
        numbers.push_back(key);
      }
    }
    Tally tally;
    for (unsigned long c = 0; c < cases; ++c) {
      const bool long_case = c % 10 == 9;
      const bool wild = c % 2 == 0;  // huge and non-finite inputs too (never in a long case)
      const double h = sample_times[c % 3];
      YAML::Node node = test::controller_node(type.type);
      std::vector<std::string> set_keys;
      for (std::size_t j = 0; j < options.size(); ++j) {
        const auto& o = options[j];
        node[o.name] = o.words[(c + j) % o.words.size()];
        set_keys.push_back(o.name);
      }
      for (const NumericKey& k : numbers) {
        const bool shrink = long_case && k.time;
        if (!shrink && u(rng) > 0.25) continue;
        // inside the rule's interval where it gives one (4 times in 5), else within a factor
        // of 3 of the default (a zero default: in [0, 1)); a whole default half the time whole
        auto perturbed = [&] {
          double v = 0.0;
          if (shrink)
            v = k.value * (0.05 + 0.95 * u(rng));
          else if (!std::isnan(k.low) && u(rng) < 0.8)
            v = k.low + (k.high - k.low) * u(rng);
          else
            v = k.value == 0.0 ? u(rng) : k.value * std::exp(std::log(3.0) * (2.0 * u(rng) - 1.0));
          return k.whole && u(rng) < 0.5 ? std::round(v) : v;
        };
        if (k.per_joint && !shrink) {
          for (Eigen::Index i = 0; i < n; ++i) node[k.name].push_back(perturbed());
        } else {
          node[k.name] = perturbed();
        }
        set_keys.push_back(k.name);
      }
      const std::string params = YAML::Dump(node);
      SCOPED_TRACE("seed " + std::to_string(seed) + ", case " + std::to_string(c) + ": " +
                   type.type + " {" + params + "}, h = " + std::to_string(h));

      app::ControllerContext ctx{n, h, model};
      std::unique_ptr<Controller> ctrl;
      try {
        ctrl = app::registry().make_controller(app::YamlNode(node, "", "property"), ctx);
      } catch (const app::ScenarioError& e) {
        ++tally.rejected;
        const std::string message = e.what();
        bool named = false;
        for (const std::string& key : set_keys) named = named || names_key(message, key);
        EXPECT_TRUE(named) << "rejected without naming a key the case set: " << message;
        continue;
      }
      ++tally.accepted;
      for (const auto& o : options) ++tally.ran_with[o.name + "=" + node[o.name].as<std::string>()];

      const int steps = long_case ? 2500 : 50 + static_cast<int>(350 * u(rng));
      JointState x(n);
      Reference r(n);
      x.q.setZero();
      x.qdot.setZero();
      Vector tau(n), last = Vector::Zero(n);
      Vector signals(static_cast<Eigen::Index>(ctrl->signal_names().size()));
      test::AllocationScope scope;
      ctrl->reset(x, 0.0);
      for (int step = 0; step < steps; ++step) {
        const double t = h * step;
        for (Eigen::Index i = 0; i < n; ++i) {
          const double phase = static_cast<double>(i);
          x.q[i] = random_value(rng, 0.3 * std::sin(3.0 * t + phase), wild);
          x.qdot[i] = random_value(rng, 0.9 * std::cos(3.0 * t + phase), wild);
          r.q[i] = random_value(rng, 0.2 * std::sin(t), wild);
          r.qdot[i] = random_value(rng, 0.2 * std::cos(t), wild);
          r.qddot[i] = random_value(rng, -0.2 * std::sin(t), wild);
          r.qdddot[i] = random_value(rng, -0.2 * std::cos(t), wild);
        }
        const bool finite_input = x.q.allFinite() && x.qdot.allFinite() && r.q.allFinite() &&
                                  r.qdot.allFinite() && r.qddot.allFinite() && r.qdddot.allFinite();
        const Status st = ctrl->update({t, x, r}, tau);
        ASSERT_TRUE(tau.allFinite()) << "step " << step;
        if (!finite_input) {
          ASSERT_EQ(st, Status::input_not_finite) << "step " << step;
          ASSERT_EQ(tau, last) << "step " << step;
        }
        last = tau;
        ctrl->signals(signals);
        if (!wild) {
          ASSERT_TRUE(signals.allFinite()) << "step " << step << ": " << signals.transpose();
        }
      }
      ASSERT_EQ(scope.count(), 0u) << "allocations in reset() and " << steps << " updates";
      tally.samples += static_cast<unsigned long>(steps);
    }
    // the properties held on enough cases, and on each option value at least once
    std::cout << "[ property ] " << type.type << ": " << tally.accepted << " parameter sets ran ("
              << tally.samples << " samples), " << tally.rejected << " rejected\n";
    EXPECT_GE(tally.accepted, cases / 4) << type.type << ": too few accepted parameter sets";
    for (const auto& o : options)
      for (const auto& w : o.words)
        EXPECT_GE(tally.ran_with[o.name + "=" + w], 1u)
            << type.type << ": " << o.name << "=" << w << " never ran";
  }
}

}  // namespace
}  // namespace robosmc
