// `robosmc reproduce PAPER [--out DIR]`: PAPER is one of the registered reproductions or `all`.
#include <filesystem>
#include <iostream>

#include "app/cli/commands.hpp"
#include "app/papers/catalog.hpp"

namespace robosmc::app {

int reproduce(const std::string& paper, const std::string& out_root, std::ostream& out,
              std::ostream& err) {
  const auto& papers = reproductions();
  std::string known;
  for (const auto& p : papers) known += (known.empty() ? "" : ", ") + p.paper;
  if (paper != "all") {
    for (const auto& p : papers)
      if (p.paper == paper) return p.run((std::filesystem::path(out_root) / p.paper).string(), out, err);
    err << "robosmc reproduce: unknown paper '" << paper << "' (known: "
        << (known.empty() ? "none yet" : known + ", all") << ")\n";
    return kExitBadInput;
  }
  int status = kExitOk;
  for (const auto& p : papers) {
    out << "==== " << p.paper << ": " << p.description << " ====\n";
    const int s = p.run((std::filesystem::path(out_root) / p.paper).string(), out, err);
    if (s != kExitOk) status = s;
    out << '\n';
  }
  return status;
}

void add_reproduce_command(CLI::App& cli, int& exit_code) {
  auto paper = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>("out/reproduce");
  auto* cmd = cli.add_subcommand(
      "reproduce", "Run a paper's bundled scenarios and print its table beside ours, with verdicts");
  cmd->add_option("paper", *paper, "wang2020, galicki2015, ferrara2015 or all")->required();
  cmd->add_option("--out", *out_dir, "Output folder (default out/reproduce/<paper>/)");
  cmd->callback([paper, out_dir, &exit_code] {
    exit_code = reproduce(*paper, *out_dir, std::cout, std::cerr);
  });
}

}  // namespace robosmc::app
