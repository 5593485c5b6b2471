#include "app/cli/fracdiff_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/commands.hpp"
#include "app/output/signal_csv.hpp"
#include "robosmc/fractional/grunwald_letnikov.hpp"
#include "robosmc/fractional/soe_operator.hpp"
#include "robosmc/core/error.hpp"  // format_number

namespace robosmc::app {

int run_fracdiff(const FracdiffOptions& options, std::istream& in, std::ostream& out,
                 std::ostream& err) {
  const std::string prefix = "robosmc fracdiff: ";
  if (!(options.step > 0.0) || !std::isfinite(options.step)) {
    err << prefix << "--step " << format_number(options.step) << " must be > 0 and finite\n";
    return kExitBadInput;
  }
  std::vector<CsvSample> rows;
  std::string message;
  double step = options.step;
  if (!read_samples(in, step, "--step", rows, message)) {
    err << prefix << "input: " << message << '\n';
    return kExitBadInput;
  }

  // the operator, sized for this input
  GrunwaldLetnikov gl;
  SoeOperator soe;
  const bool fast = options.memory == FracdiffOptions::Memory::fast;
  MaybeError error;
  if (fast) {
    SoeParams p;
    p.order = options.order;
    p.sample_time = options.step;
    p.tolerance = options.tolerance;
    p.max_history = std::max<std::size_t>(rows.size(), 1);
    p.caputo = options.caputo;
    error = soe.configure(p);
  } else {
    GlParams p;
    p.order = options.order;
    p.sample_time = options.step;
    p.caputo = options.caputo;
    p.memory = options.memory == FracdiffOptions::Memory::terms
                   ? GlMemory::window(options.terms)
                   : GlMemory::full(options.step * static_cast<double>(std::max<std::size_t>(
                                                       rows.size(), 2) - 1));
    error = gl.configure(p);
  }
  if (error) {
    err << prefix << error->message << '\n';
    return kExitBadInput;
  }
  const double initial = rows.empty() ? 0.0 : rows.front().value;
  if (fast) {
    soe.reset(initial);
  } else {
    gl.reset(initial);
  }

  out << "t,value\n";
  char buf[40];
  for (const CsvSample& row : rows) {
    const double y = fast ? soe.update(row.value) : gl.update(row.value);
    std::snprintf(buf, sizeof buf, "%.17g", y);
    out << row.t_text << ',' << buf << '\n';
  }
  return kExitOk;
}

void add_fracdiff_command(CLI::App& cli, int& exit_code) {
  auto options = std::make_shared<FracdiffOptions>();
  auto* cmd = cli.add_subcommand(
      "fracdiff", "Apply a fractional derivative/integral (Grünwald–Letnikov) to a CSV t,value on "
                  "stdin; writes t,value on stdout");
  cmd->add_option("--order", options->order, "order q (q < 0: fractional integral)")->required();
  cmd->add_option("--step", options->step, "sample time h [s] of the input")->required();
  auto* terms = cmd->add_option("--terms", options->terms,
                                "truncate to N terms (the paper's operator uses 50)");
  auto* full = cmd->add_flag("--full")->description("full memory: the exact GL sum (default)");
  auto* fast = cmd->add_flag("--fast")->description("fast sum-of-exponentials operator");
  auto* tol = cmd->add_option("--tol", options->tolerance,
                              "relative tolerance of --fast (default 1e-6)");
  cmd->add_flag("--caputo", options->caputo, "Caputo form: subtract the first value (q > 0)");
  terms->excludes(full)->excludes(fast);
  full->excludes(fast);
  tol->needs(fast);
  cmd->callback([options, terms, fast, &exit_code] {
    options->memory = terms->count() > 0  ? FracdiffOptions::Memory::terms
                      : fast->count() > 0 ? FracdiffOptions::Memory::fast
                                          : FracdiffOptions::Memory::full;
    exit_code = run_fracdiff(*options, std::cin, std::cout, std::cerr);
  });
}

}  // namespace robosmc::app
