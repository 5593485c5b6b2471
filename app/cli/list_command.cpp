#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/papers/catalog.hpp"
#include "app/scenario/bundled_data.hpp"
#include "app/scenario/key_table.hpp"

namespace robosmc::app {

void print_list(std::ostream& out) {
  const std::string scenarios_dir = bundled_path("scenarios");
  auto row = [&out](const std::string& name, const std::string& text) {
    out << "  " << std::left << std::setw(34) << name << text << '\n';
  };
  out << "controllers:\n";
  for (const auto& c : registry().controllers()) row(c.type, c.description);
  out << "plants:\n";
  for (const auto& p : registry().plants()) row(p.type, p.description);
  out << "trajectories:\n";
  for (const auto& t : trajectory_types()) row(t.type, t.description);
  out << "reproductions (robosmc reproduce PAPER):\n";
  for (const auto& r : reproductions()) row(r.paper, r.description);
  // the first line of a bundled file's description
  auto describe = [&out, &scenarios_dir](const std::filesystem::path& f) {
    std::string description;
    try {
      const YAML::Node n = YAML::LoadFile(f.string());
      if (n["description"]) description = n["description"].as<std::string>();
    } catch (const std::exception& e) {
      description = std::string("(does not parse: ") + e.what() + ")";
    }
    out << "  " << std::filesystem::relative(f, scenarios_dir).string() << '\n';
    if (!description.empty())
      out << "      " << description.substr(0, description.find('\n')) << '\n';
  };
  // scenarios, then the campaigns (scenarios/campaigns/: robosmc campaign FILE --out DIR)
  std::vector<std::filesystem::path> scenarios, campaigns;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(scenarios_dir))
    if (entry.path().extension() == ".yaml")
      (entry.path().parent_path().filename() == "campaigns" ? campaigns : scenarios)
          .push_back(entry.path());
  std::sort(scenarios.begin(), scenarios.end());
  std::sort(campaigns.begin(), campaigns.end());
  out << "scenarios (" << scenarios_dir << "):\n";
  for (const auto& f : scenarios) describe(f);
  out << "campaigns (robosmc campaign FILE --out DIR):\n";
  for (const auto& f : campaigns) describe(f);
}

// every key of one controller or plant type: the table its factory reads with
int print_keys(const std::string& type, std::ostream& out, std::ostream& err) {
  auto table = [&out](const std::string& what, const std::string& description,
                      const std::vector<KeyDoc>& keys) {
    print_key_table(out, what, description, keys);
  };
  for (const auto& c : registry().controllers())
    if (c.type == type) {
      table("controller " + c.type, c.description, c.keys ? c.keys() : std::vector<KeyDoc>{});
      out << "  (also: name, and model: a plant node for the controller's own nominal model)\n";
      return kExitOk;
    }
  for (const auto& p : registry().plants())
    if (p.type == type) {
      table("plant " + p.type, p.description, p.keys ? p.keys() : std::vector<KeyDoc>{});
      return kExitOk;
    }
  std::string known;
  for (const auto& c : registry().controllers()) known += (known.empty() ? "" : ", ") + c.type;
  for (const auto& p : registry().plants()) known += ", " + p.type;
  err << "robosmc list: no controller or plant type '" << type << "' (known: " << known << ")\n";
  return kExitBadInput;
}

void add_list_command(CLI::App& cli, int& exit_code) {
  auto type = std::make_shared<std::string>();
  auto* cmd = cli.add_subcommand(
      "list",
      "List the controllers, plants and bundled scenarios; with TYPE, every key of that "
      "controller or plant with its default, unit and rule");
  cmd->add_option("type", *type, "a controller or plant type, e.g. pd or planar_arm");
  cmd->callback([type, &exit_code] {
    if (type->empty()) {
      print_list(std::cout);
      exit_code = kExitOk;
    } else {
      exit_code = print_keys(*type, std::cout, std::cerr);
    }
  });
}

}  // namespace robosmc::app
