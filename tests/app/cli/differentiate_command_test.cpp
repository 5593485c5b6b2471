// `robosmc differentiate`: CSV in, CSV out, the step from the t column or --step, bad input.
#include "app/cli/differentiate_command.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "robosmc/estimation/levant_differentiator.hpp"
#include "support/tolerance.hpp"
#include "support/float_build.hpp"

namespace {

using robosmc::app::DifferentiateOptions;
using robosmc::app::run_differentiate;
using robosmc::test::near;

int run(const DifferentiateOptions& o, const std::string& input, std::string& out,
        std::string& err) {
  std::istringstream in(input);
  std::ostringstream os, es;
  const int status = run_differentiate(o, in, os, es);
  out = os.str();
  err = es.str();
  return status;
}

// rows of numbers after the header
std::vector<std::vector<double>> table(const std::string& text, std::string& header) {
  std::istringstream in(text);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(DifferentiateCommand, WritesTheLibraryDifferentiatorsStatesForEachSample) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the differentiator's state is float; the test checks it against a polynomial to 1e-12");
  // a quadratic sampled every 0.05 s: the output is the library's implicit differentiator,
  // row by row, and after convergence z = (f, f', f'') to round-off
  std::ostringstream csv;
  csv.precision(17);
  csv << "t,value\n";
  const double h = 0.05;
  auto f = [](double t) { return 0.3 + 0.5 * t - 0.4 * t * t; };
  for (int k = 0; k <= 400; ++k) csv << k * h << ',' << f(k * h) << '\n';
  for (bool explicit_euler : {false, true}) {
    DifferentiateOptions o;
    o.order = 2;
    o.lipschitz = 5.0;
    o.explicit_euler = explicit_euler;
    std::string out, err, header;
    ASSERT_EQ(run(o, csv.str(), out, err), 0) << err;
    EXPECT_TRUE(err.empty());
    const auto rows = table(out, header);
    EXPECT_EQ(header, "t,z0,z1,z2");
    ASSERT_EQ(rows.size(), 401u);

    robosmc::LevantDifferentiator d;
    robosmc::LevantParams p;
    p.order = 2;
    p.lipschitz = 5.0;
    p.sample_time = h;
    p.discretization = explicit_euler ? robosmc::DifferentiatorDiscretization::explicit_euler
                                      : robosmc::DifferentiatorDiscretization::implicit_euler;
    ASSERT_FALSE(d.configure(p));
    d.reset(f(0.0));
    EXPECT_EQ(rows[0], (std::vector<double>{0.0, f(0.0), 0.0, 0.0}));
    for (std::size_t k = 1; k < rows.size(); ++k) {
      (void)d.update(f(double(k) * h));
      for (int i = 0; i <= 2; ++i) EXPECT_EQ(rows[k][std::size_t(i) + 1], d.z(i)) << k;
    }
    if (!explicit_euler) {
      const double t = 400 * h;
      EXPECT_TRUE(near(rows.back()[1], f(t), {1e-12, 0}));
      EXPECT_TRUE(near(rows.back()[2], 0.5 - 0.8 * t, {1e-9, 0}));
      EXPECT_TRUE(near(rows.back()[3], -0.8, {1e-7, 0}));
    }
  }
}

TEST(DifferentiateCommand, OptionsGainsInitialStepAndEchoedTime) {
  DifferentiateOptions o;
  o.order = 1;
  o.lipschitz = 2.0;
  o.gains = {1.1, 1.5};
  o.initial = {3.0};
  o.step = 0.1;
  std::string out, err;
  ASSERT_EQ(run(o, "time,x\n\n0.0,1\n0.10,1.3\n0.2,1.6\n", out, err), 0) << err;
  std::istringstream lines(out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "t,z0,z1");
  std::getline(lines, line);
  EXPECT_EQ(line, "0.0,1,3");
  std::getline(lines, line);
  EXPECT_EQ(line.substr(0, 5), "0.10,");  // t as written
}

TEST(DifferentiateCommand, BadInputExitsTwoWithOneMessage) {
  struct Case {
    std::string input;
    DifferentiateOptions options;
    std::string message;
  };
  DifferentiateOptions base;
  base.order = 2;
  base.lipschitz = 1.0;
  auto with = [&](auto change) {
    DifferentiateOptions o = base;
    change(o);
    return o;
  };
  const std::string good = "t,value\n0,1\n0.1,2\n0.2,3\n";
  const std::vector<Case> cases = {
      {"t,value\n0,1\n0.1,x\n", base, "input: line 3: 'x' is not a number"},
      {"t,value\n0,1\n0.1,2,3\n", base, "input: line 3: expected two comma-separated columns"},
      {"t,value\n0,1\n0.1,2\n0.3,3\n", base,
       "input: line 4: time step 0.2 (t = 0.1 to 0.3) disagrees with the step 0.1 of the first "
       "two samples; the samples must be uniform"},
      {"t,value\n0,1\n0.1,2\n0.3,3\n", with([](auto& o) { o.step = 0.1; }),
       "input: line 4: time step 0.2 (t = 0.1 to 0.3) disagrees with --step 0.1"},
      {"t,value\n0,1\n0,2\n", base, "input: line 3: t = 0 does not increase"},
      {"0,1\n0.1,2\n", base, "input: line 1: expected a header row"},
      {"", base, "input: empty input"},
      {"t,value\n0,1\n0.1,nan\n", base, "input: line 3: value must be finite"},
      {good, with([](auto& o) { o.order = 0; }), "--order = 0 must be in [1, 7]"},
      {good, with([](auto& o) { o.lipschitz = -2; }), "--lipschitz = -2 must be > 0 and finite"},
      {good, with([](auto& o) {
         o.gains = {1.1, 2};
       }),
       "--gains has 2 values, expected order + 1"},
      {good, with([](auto& o) {
         o.gains = {1.1, -2, 2};
       }),
       "--gains[1] = -2 must be > 0"},
      {good, with([](auto& o) { o.step = 0.0; }), "--step 0 must be > 0 and finite"},
      {good, with([](auto& o) {
         o.initial = {1, 2, 3};
       }),
       "--initial has 3 values"},
  };
  for (const auto& c : cases) {
    std::string out, err;
    EXPECT_EQ(run(c.options, c.input, out, err), 2) << c.message;
    EXPECT_EQ(err.rfind("robosmc differentiate: " + c.message, 0), 0u) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_TRUE(out.empty()) << out;
  }
}

}  // namespace
