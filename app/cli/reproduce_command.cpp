// `robosmc reproduce PAPER [--out DIR] [--jobs N] [--draws N] [--tuned [--budget N]]`: PAPER is one of the registered
// reproductions or `all`.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <vector>

#include "app/cli/commands.hpp"
#include "app/output/staged_folder.hpp"
#include "app/papers/catalog.hpp"
#include "app/papers/fair_gains.hpp"

namespace robosmc::app {

int reproduce(const std::string& paper, const ReproduceOptions& options, std::ostream& out,
              std::ostream& err) {
  if (options.jobs < 1) {
    err << "robosmc reproduce: --jobs " << options.jobs << ": expected at least 1\n";
    return kExitBadInput;
  }
  const auto& papers = reproductions();
  std::string known;
  for (const auto& p : papers) known += (known.empty() ? "" : ", ") + p.paper;
  if (options.budget > 0 && !options.tuned) {
    err << "robosmc reproduce: --budget is the fair-gains studies' (--tuned)\n";
    return kExitBadInput;
  }
  // --tuned: the paper's fair-gains study in place of its reproduction
  auto run = [&options, &out, &err](const Reproduction& p, const ReproduceOptions& o) {
    return options.tuned ? reproduce_fair_gains(p.paper, p.fair_gains_study, o, out, err)
                         : p.run(o, out, err);
  };
  auto for_paper = [&options](const Reproduction& p) {
    ReproduceOptions o = options;
    o.out_dir = (std::filesystem::path(options.out_dir) / p.paper).string();
    return o;
  };
  // --out and each paper's folder in it new, empty or robosmc's (staged_folder.hpp), checked
  // before anything runs, then marked as robosmc's
  auto prepare = [&](const std::vector<const Reproduction*>& chosen) {
    try {
      std::vector<std::string> dirs = {options.out_dir};
      for (const Reproduction* p : chosen) dirs.push_back(for_paper(*p).out_dir);
      for (const auto& dir : dirs) check_output_target(dir);
      for (const auto& dir : dirs) {
        std::filesystem::create_directories(dir);
        std::ofstream(std::filesystem::path(dir) / kOutputMarker) << "robosmc reproduce\n";
      }
    } catch (const std::exception& e) {
      err << "robosmc reproduce: " << e.what() << '\n';
      return false;
    }
    return true;
  };
  if (paper != "all") {
    for (const auto& p : papers)
      if (p.paper == paper)
        return prepare({&p}) ? run(p, for_paper(p)) : kExitBadInput;
    err << "robosmc reproduce: unknown paper '" << paper
        << "' (known: " << (known.empty() ? "none yet" : known + ", all") << ")\n";
    return kExitBadInput;
  }
  std::vector<const Reproduction*> all;
  for (const auto& p : papers) all.push_back(&p);
  if (!prepare(all)) return kExitBadInput;
  int status = kExitOk;
  for (const auto& p : papers) {
    out << "==== " << p.paper << ": " << p.description << " ====\n";
    const int s = run(p, for_paper(p));
    if (s != kExitOk) status = s;
    out << '\n';
  }
  return status;
}

void add_reproduce_command(CLI::App& cli, int& exit_code) {
  auto paper = std::make_shared<std::string>();
  auto options = std::make_shared<ReproduceOptions>();
  options->out_dir = "out/reproduce";
  auto* cmd = cli.add_subcommand(
      "reproduce",
      "Run a paper's bundled scenarios and print its table beside ours, with verdicts: for one "
      "run, then over the paper's bundled ensemble (scenarios/campaigns/)");
  cmd->add_option("paper", *paper, "wang2020, galicki2015, ferrara2015 or all")->required();
  cmd->add_option("--out", options->out_dir, "Output folder (default out/reproduce/<paper>/)");
  cmd->add_option("--jobs", options->jobs, "Ensemble runs in parallel (threads)")->default_val(1);
  cmd->add_option("--draws", options->draws,
                  "Draws of each ensemble (default: the campaign file's; fewer = a quick look)");
  cmd->add_flag("--tuned", options->tuned,
               "Instead: the paper's comparison at fair gains, every controller tuned by robosmc "
               "tune under one budget (scenarios/tuning/PAPER_fair_gains.yaml, docs/tuning.md)");
  cmd->add_option("--budget", options->budget,
                  "With --tuned: closed-loop runs per controller (default: the study's)");
  add_log_option(*cmd, options->overrides);
  cmd->callback([paper, options, &exit_code] {
    exit_code = reproduce(*paper, *options, std::cout, std::cerr);
  });
}

}  // namespace robosmc::app
