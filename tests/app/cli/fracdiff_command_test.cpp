// `robosmc fracdiff`: CSV in, CSV out, round trips and bad input.
#include "app/cli/commands.hpp"
#include "app/cli/fracdiff_command.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "support/tolerance.hpp"
#include "support/float_build.hpp"

namespace {

using robosmc::app::FracdiffOptions;
using robosmc::app::run_fracdiff;
using robosmc::test::near;

std::string csv(double h, int n, double (*f)(double)) {
  std::ostringstream os;
  os.precision(17);
  os << "t,value\n";
  for (int k = 0; k < n; ++k) os << k * h << ',' << f(k * h) << '\n';
  return os.str();
}

std::vector<double> values(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,value");
  std::vector<double> v;
  while (std::getline(in, line)) v.push_back(std::stod(line.substr(line.find(',') + 1)));
  return v;
}

int run(const FracdiffOptions& o, const std::string& input, std::string& out, std::string& err) {
  std::istringstream in(input);
  std::ostringstream os, es;
  const int status = run_fracdiff(o, in, os, es);
  out = os.str();
  err = es.str();
  return status;
}

TEST(FracdiffCommand, RoundTripOfOrderAndMinusOrderGivesTheSignalBack) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the GL round trip over thousands of samples is checked to 1e-8, below float's accumulated rounding");
  // discrete GL weights of q and −q convolve to δ: D^{−q} D^{q} f = f exactly (full memory)
  const std::string input = csv(0.01, 200, [](double t) { return std::sin(3.0 * t) + t; });
  for (auto memory : {FracdiffOptions::Memory::full, FracdiffOptions::Memory::fast}) {
    FracdiffOptions d{0.7, 0.01, memory, 50, 1e-10, false};
    std::string mid, back, err;
    ASSERT_EQ(run(d, input, mid, err), 0) << err;
    FracdiffOptions i = d;
    i.order = -0.7;
    ASSERT_EQ(run(i, mid, back, err), 0) << err;
    const auto f = values(input), g = values(back);
    ASSERT_EQ(f.size(), g.size());
    for (std::size_t k = 0; k < f.size(); ++k) EXPECT_TRUE(near(g[k], f[k], {1e-8, 1e-8})) << k;
    // the t column is echoed as written
    EXPECT_EQ(back.substr(0, back.find('\n', 8)), input.substr(0, input.find('\n', 8)));
  }
}

TEST(FracdiffCommand, OrderOneIsTheBackwardDifferenceAndTermsTruncate) {
  const std::string input = "t,value\n0,1\n0.5,2\n1.0,4\n1.5,7\n";
  std::string out, err;
  ASSERT_EQ(run({1.0, 0.5, FracdiffOptions::Memory::full, 50, 1e-6, false}, input, out, err), 0);
  EXPECT_EQ(out, "t,value\n0,2\n0.5,2\n1.0,4\n1.5,6\n");
  // a 1-term window of order −1 is h·f
  ASSERT_EQ(run({-1.0, 0.5, FracdiffOptions::Memory::terms, 1, 1e-6, false}, input, out, err), 0);
  EXPECT_EQ(out, "t,value\n0,0.5\n0.5,1\n1.0,2\n1.5,3.5\n");
  // Caputo removes the first value
  ASSERT_EQ(run({1.0, 0.5, FracdiffOptions::Memory::full, 50, 1e-6, true}, input, out, err), 0);
  EXPECT_EQ(out, "t,value\n0,0\n0.5,2\n1.0,4\n1.5,6\n");
}

TEST(FracdiffCommand, BadInputExitsTwoWithOneMessage) {
  const FracdiffOptions o{0.5, 0.1, FracdiffOptions::Memory::full, 50, 1e-6, false};
  struct Case {
    std::string input, expected;
  };
  const std::vector<Case> cases = {
      {"t,value\n0,1\n0.1,x\n", "line 3: 'x' is not a number"},
      {"t,value\n0,1\n0.1,2,3\n", "line 3: expected two comma-separated columns"},
      {"t,value\n0,1\n0.1,2\n0.3,3\n", "line 4: time step 0.2"},
      {"0,1\n0.1,2\n", "line 1: expected a header row"},
      {"", "empty input"},
      {"t,value\n0,1\n0.1,nan\n", "line 3: value must be finite"},
  };
  for (const Case& c : cases) {
    std::string out, err;
    EXPECT_EQ(run(o, c.input, out, err), 2) << c.input;
    EXPECT_NE(err.find(c.expected), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
  std::string out, err;
  FracdiffOptions bad = o;
  bad.order = -0.5;
  bad.caputo = true;
  EXPECT_EQ(run(bad, "t,value\n0,1\n", out, err), 2);
  EXPECT_NE(err.find("caputo"), std::string::npos) << err;
  bad = o;
  bad.step = 0.0;
  EXPECT_EQ(run(bad, "t,value\n0,1\n", out, err), 2);
  EXPECT_NE(err.find("--step"), std::string::npos) << err;
  bad = o;
  bad.memory = FracdiffOptions::Memory::fast;
  bad.tolerance = 2.0;
  EXPECT_EQ(run(bad, "t,value\n0,1\n", out, err), 2);
  EXPECT_NE(err.find("tolerance"), std::string::npos) << err;
}

TEST(FracdiffCommand, TheSubcommandParsesItsOptions) {
  CLI::App cli;
  int exit_code = -1;
  robosmc::app::add_fracdiff_command(cli, exit_code);
  // --tol needs --fast; --terms and --full exclude each other
  EXPECT_THROW(cli.parse(std::vector<std::string>{"0.1", "--tol", "--step", "0.5", "--order",
                                                  "fracdiff"}),
               CLI::ParseError);
  CLI::App cli2;
  robosmc::app::add_fracdiff_command(cli2, exit_code);
  EXPECT_THROW(cli2.parse(std::vector<std::string>{"--full", "3", "--terms", "0.1", "--step",
                                                   "0.5", "--order", "fracdiff"}),
               CLI::ParseError);
}

}  // namespace
