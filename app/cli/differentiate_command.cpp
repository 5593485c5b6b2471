#include "app/cli/differentiate_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "app/cli/commands.hpp"
#include "app/output/signal_csv.hpp"
#include "robosmc/estimation/levant_differentiator.hpp"
#include "robosmc/core/error.hpp"  // format_number

namespace robosmc::app {
namespace {

// the validator names LevantParams fields; the user typed options
std::string option_message(std::string message) {
  constexpr std::pair<std::string_view, std::string_view> names[] = {{"order", "--order"},
                                                                     {"lipschitz", "--lipschitz"},
                                                                     {"lambda", "--gains"},
                                                                     {"sample_time", "--step"}};
  for (const auto& [field, option] : names) {
    if (message.rfind(field, 0) == 0 &&
        (message.size() == field.size() || message[field.size()] == ' ' ||
         message[field.size()] == '[')) {
      message.replace(0, field.size(), option);
      break;
    }
  }
  return message;
}

}  // namespace

int run_differentiate(const DifferentiateOptions& options, std::istream& in, std::ostream& out,
                      std::ostream& err) {
  const std::string prefix = "robosmc differentiate: ";
  if (options.step && (!(*options.step > 0.0) || !std::isfinite(*options.step))) {
    err << prefix << "--step " << format_number(*options.step) << " must be > 0 and finite\n";
    return kExitBadInput;
  }
  for (std::size_t i = 0; i < options.initial.size(); ++i) {
    if (!std::isfinite(options.initial[i])) {
      err << prefix << "--initial[" << i << "] = " << format_number(options.initial[i])
          << " must be finite\n";
      return kExitBadInput;
    }
  }
  if (options.initial.size() > std::size_t(std::max(options.order, 0))) {
    err << prefix << "--initial has " << options.initial.size() << " values, expected at most "
        << "--order = " << options.order << " (z1 … zN)\n";
    return kExitBadInput;
  }
  std::vector<CsvSample> rows;
  std::string message;
  double step = options.step.value_or(0.0);
  if (!read_samples(in, step, "--step", rows, message)) {
    err << prefix << "input: " << message << '\n';
    return kExitBadInput;
  }

  LevantParams p;
  p.order = options.order;
  p.lipschitz = options.lipschitz;
  p.lambda = options.gains;
  p.discretization = options.explicit_euler ? DifferentiatorDiscretization::explicit_euler
                                            : DifferentiatorDiscretization::implicit_euler;
  p.proper_discretization = !options.literal;
  p.sample_time = step > 0.0 ? step : 1.0;  // fewer than two samples: no step is taken
  LevantDifferentiator d;
  if (auto e = d.configure(p)) {
    err << prefix << option_message(e->message) << '\n';
    return kExitBadInput;
  }

  const std::vector<Real> initial(options.initial.begin(), options.initial.end());  // in Real
  out << 't';
  for (int i = 0; i <= options.order; ++i) out << ",z" << i;
  out << '\n';
  char buf[40];
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k == 0)
      d.reset(rows[0].value, initial);
    else  // the row shows the state whatever the status (held on a non-finite sample)
      (void)d.update(rows[k].value);
    out << rows[k].t_text;
    for (double z : d.state()) {
      std::snprintf(buf, sizeof buf, "%.17g", z);
      out << ',' << buf;
    }
    out << '\n';
  }
  return kExitOk;
}

void add_differentiate_command(CLI::App& cli, int& exit_code) {
  auto options = std::make_shared<DifferentiateOptions>();
  auto step = std::make_shared<double>(0.0);
  auto* cmd = cli.add_subcommand(
      "differentiate",
      "Estimate f, f', …, f^(N) of a CSV t,value on stdin with Levant's robust exact "
      "differentiator; writes t,z0,…,zN on stdout");
  cmd->add_option("--order", options->order, "order N >= 1 (estimates up to f^(N))")->required();
  cmd->add_option("--lipschitz", options->lipschitz, "L > 0, a bound on |f^(N+1)|")->required();
  cmd->add_flag("--explicit", options->explicit_euler, "explicit Euler (default: implicit Euler)");
  cmd->add_flag("--literal", options->literal,
                "the literal Euler discretization (default: the exact-on-polynomials one)");
  cmd->add_option("--gains", options->gains,
                  "non-recursive coefficients λ0,…,λN (λ0: sign term; default: standard table)")
      ->delimiter(',');
  cmd->add_option("--initial", options->initial, "initial z1,…,zk (default 0)")->delimiter(',');
  auto* step_opt = cmd->add_option("--step", *step, "sample time [s] (default: from the t column)");
  cmd->callback([options, step, step_opt, &exit_code] {
    options->step = step_opt->count() > 0 ? std::optional<double>(*step) : std::nullopt;
    exit_code = run_differentiate(*options, std::cin, std::cout, std::cerr);
  });
}

}  // namespace robosmc::app
