// `robosmc report DIR`: figures, a page per output folder and DIR/report.html
// (app/report/report.hpp).
#include "app/cli/report_command.hpp"

#include <iostream>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/report/figures.hpp"
#include "app/report/report.hpp"
#include "app/scenario/yaml_node.hpp"

namespace robosmc::app {

int run_report(const std::string& dir, std::ostream& out, std::ostream& err) {
  if (!gnuplot_available()) {
    err << "robosmc report: gnuplot not found (Debian: apt-get install gnuplot-nox)\n";
    return kExitFailure;
  }
  try {
    out << write_report(dir) << '\n';
  } catch (const ScenarioError& e) {  // a file it read back is not as robosmc writes it
    err << "robosmc report: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    err << "robosmc report: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "robosmc report: " << e.what() << '\n';
    return kExitFailure;
  }
  return kExitOk;
}

void add_report_command(CLI::App& cli, int& exit_code) {
  auto dir = std::make_shared<std::string>();
  auto* cmd = cli.add_subcommand("report",
                                 "HTML pages: per output folder its summary, figures and manifest; "
                                 "DIR/report.html (an index when DIR holds several)");
  cmd->add_option("dir", *dir, "Output folder of run or reproduce")->required();
  cmd->callback([dir, &exit_code] { exit_code = run_report(*dir, std::cout, std::cerr); });
}

}  // namespace robosmc::app
