#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "app/cli/commands.hpp"
#include "app/papers/catalog.hpp"
#include "app/scenario/bundled_data.hpp"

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
  out << "scenarios (" << scenarios_dir << "):\n";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(scenarios_dir))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::string description;
    try {
      const YAML::Node n = YAML::LoadFile(f.string());
      if (n["description"]) description = n["description"].as<std::string>();
    } catch (const std::exception& e) {
      description = std::string("(does not parse: ") + e.what() + ")";
    }
    out << "  " << std::filesystem::relative(f, scenarios_dir).string() << '\n';
    if (!description.empty()) out << "      " << description.substr(0, description.find('\n')) << '\n';
  }
}

void add_list_command(CLI::App& cli, int& exit_code) {
  auto* cmd = cli.add_subcommand("list", "List the controllers, plants and bundled scenarios");
  cmd->callback([&exit_code] {
    print_list(std::cout);
    exit_code = kExitOk;
  });
}

}  // namespace robosmc::app
