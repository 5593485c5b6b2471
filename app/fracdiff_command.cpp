#include "app/fracdiff_command.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/commands.hpp"
#include "robosmc/fractional/grunwald_letnikov.hpp"
#include "robosmc/fractional/soe_operator.hpp"

namespace robosmc::app {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::optional<double> parse_number(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

struct Row {
  std::string t_text;
  double t = 0.0;
  double value = 0.0;
};

// splits "a,b" into exactly two fields
bool split2(std::string_view line, std::string_view& a, std::string_view& b) {
  const auto comma = line.find(',');
  if (comma == std::string_view::npos || line.find(',', comma + 1) != std::string_view::npos)
    return false;
  a = trim(line.substr(0, comma));
  b = trim(line.substr(comma + 1));
  return true;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

// reads the CSV; on error writes one message and returns false
bool read_rows(std::istream& in, double step, std::vector<Row>& rows, std::string& message) {
  std::string line;
  long line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view text = trim(line);
    if (text.empty()) continue;
    std::string_view a, b;
    if (!split2(text, a, b)) {
      message = "line " + std::to_string(line_no) + ": expected two comma-separated columns " +
                "'t,value', got '" + std::string(text) + "'";
      return false;
    }
    if (!header) {
      if (parse_number(a)) {
        message = "line " + std::to_string(line_no) +
                  ": expected a header row (e.g. 't,value') before the numbers";
        return false;
      }
      header = true;
      continue;
    }
    const auto t = parse_number(a);
    const auto v = parse_number(b);
    if (!t || !v) {
      message = "line " + std::to_string(line_no) + ": '" + std::string(!t ? a : b) +
                "' is not a number (expected 't,value')";
      return false;
    }
    if (!std::isfinite(*t) || !std::isfinite(*v)) {
      message = "line " + std::to_string(line_no) + ": " + (!std::isfinite(*t) ? "t" : "value") +
                " must be finite";
      return false;
    }
    if (!rows.empty()) {
      const double dt = *t - rows.back().t;
      const double slack = 1e-6 * step +
                           8.0 * std::numeric_limits<double>::epsilon() *
                               std::max(std::abs(*t), std::abs(rows.back().t));
      if (std::abs(dt - step) > slack) {
        message = "line " + std::to_string(line_no) + ": time step " + number(dt) + " (t = " +
                  number(rows.back().t) + " to " + number(*t) + ") disagrees with --step " +
                  number(step) + "; the samples must be uniform";
        return false;
      }
    }
    rows.push_back({std::string(a), *t, *v});
  }
  if (!header) {
    message = "empty input: expected a header row 't,value' and samples";
    return false;
  }
  return true;
}

}  // namespace

int run_fracdiff(const FracdiffOptions& options, std::istream& in, std::ostream& out,
                 std::ostream& err) {
  const std::string prefix = "robosmc fracdiff: ";
  if (!(options.step > 0.0) || !std::isfinite(options.step)) {
    err << prefix << "--step " << number(options.step) << " must be > 0 and finite\n";
    return kExitBadInput;
  }
  std::vector<Row> rows;
  std::string message;
  if (!read_rows(in, options.step, rows, message)) {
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
  for (const Row& row : rows) {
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
