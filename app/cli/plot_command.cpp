#include "app/cli/plot_command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/report/figures.hpp"
#include "app/scenario/yaml_node.hpp"

namespace robosmc::app {

int run_plot(const std::string& dir, std::ostream& out, std::ostream& err) {
  const std::vector<std::string> folders = output_folders(dir);
  if (folders.empty()) {
    err << "robosmc plot: " << dir << " holds no output folder (no summary.json at or under it)\n";
    return kExitBadInput;
  }
  if (!gnuplot_available()) {
    err << "robosmc plot: gnuplot not found (Debian: apt-get install gnuplot-nox)\n";
    return kExitFailure;
  }
  try {
    for (const auto& folder : folders)
      for (const auto& f : write_figures(folder))
        out << (std::filesystem::path(folder) / f.png).string() << ' '
            << (std::filesystem::path(folder) / f.svg).string() << '\n';
  } catch (const ScenarioError& e) {  // a file it read back is not as robosmc writes it
    err << "robosmc plot: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "robosmc plot: " << e.what() << '\n';
    return kExitFailure;
  }
  return kExitOk;
}

void add_plot_command(CLI::App& cli, int& exit_code) {
  auto dir = std::make_shared<std::string>();
  auto* cmd = cli.add_subcommand("plot", "Draw the figures of every output folder under DIR");
  cmd->add_option("dir", *dir, "Output folder of run or reproduce")->required();
  cmd->callback([dir, &exit_code] { exit_code = run_plot(*dir, std::cout, std::cerr); });
}

}  // namespace robosmc::app
