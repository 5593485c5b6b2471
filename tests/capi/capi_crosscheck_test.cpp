// The C API's torques, written by the C program capi_test.c (ctest case capi.c_program, this
// test's fixture), against the same controllers called directly in C++ on the same inputs: equal
// bit for bit, sample by sample.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/papers/registry.hpp"
#include "app/scenario/scenario.hpp"
#include "capi_shared.h"
#include "robosmc/c/robosmc.h"
#include "support/alloc_counter.hpp"

namespace robosmc {
namespace {

// "label k tau_1 ... tau_n" per line, the torques as hex floats (exact)
std::map<std::string, std::vector<std::vector<double>>> read_torques(const std::string& path) {
  std::map<std::string, std::vector<std::vector<double>>> torques;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string label, value;
    int k = -1;
    fields >> label >> k;
    auto& rows = torques[label];
    EXPECT_EQ(k, static_cast<int>(rows.size())) << line;
    rows.emplace_back();
    while (fields >> value) rows.back().push_back(std::strtod(value.c_str(), nullptr));
  }
  return torques;
}

// the C program's loop, with the controller itself
std::vector<std::vector<double>> direct_torques(Controller& controller, const JointState& x0) {
  const Eigen::Index n = controller.dof();
  JointState x(n);
  Reference r(n);
  Vector tau(n);
  controller.reset(x0, 0.0);
  std::vector<std::vector<double>> rows;
  for (int k = 0; k < ROBOSMC_CAPI_SAMPLES; ++k) {
    robosmc_capi_inputs(k, static_cast<std::size_t>(n), x.q.data(), x.qdot.data(), r.q.data(),
                        r.qdot.data(), r.qddot.data(), r.qdddot.data());
    (void)controller.update({0.001 * static_cast<double>(k), x, r}, tau);
    rows.emplace_back(tau.data(), tau.data() + n);
  }
  return rows;
}

void expect_same_bits(const std::vector<std::vector<double>>& from_c,
                      const std::vector<std::vector<double>>& direct, const std::string& label) {
  ASSERT_EQ(from_c.size(), direct.size()) << label;
  for (std::size_t k = 0; k < direct.size(); ++k) {
    ASSERT_EQ(from_c[k].size(), direct[k].size()) << label << " sample " << k;
    EXPECT_EQ(std::memcmp(from_c[k].data(), direct[k].data(), direct[k].size() * sizeof(double)), 0)
        << label << " sample " << k << ": " << from_c[k][0] << " vs " << direct[k][0];
  }
  double largest = 0.0;
  for (const auto& row : direct)
    for (const double v : row) largest = std::max(largest, std::abs(v));
  EXPECT_GT(largest, 0.0) << label << ": the torques compared are not all zero";
}

TEST(CApiCrossCheck, TheCProgramsTorquesEqualTheControllersBitForBit) {
  const auto from_c = read_torques(ROBOSMC_CAPI_TORQUES);
  ASSERT_EQ(from_c.size(), 4u) << "run the ctest case capi.c_program first (the fixture)";

  app::Scenario text =
      app::load_scenario_text(robosmc_capi_scenario, "(yaml string)", app::registry());
  ASSERT_EQ(text.controllers.size(), 2u);
  expect_same_bits(from_c.at("yaml_first"),
                   direct_torques(*text.controllers[0].controller, text.simulator.initial_state()),
                   "yaml_first");
  app::Scenario text2 =
      app::load_scenario_text(robosmc_capi_scenario, "(yaml string)", app::registry());
  expect_same_bits(
      from_c.at("yaml_pd"),
      direct_torques(*text2.controllers[1].controller, text2.simulator.initial_state()), "yaml_pd");
  app::Scenario file = app::load_scenario(ROBOSMC_CAPI_FILE_SCENARIO, app::registry());
  expect_same_bits(from_c.at("file_first"),
                   direct_torques(*file.controllers[0].controller, file.simulator.initial_state()),
                   "file_first");
  // the same file's bytes as a YAML string, a controller by name
  std::ifstream in(ROBOSMC_CAPI_FILE_SCENARIO, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  app::Scenario from_text = app::load_scenario_text(bytes, "(yaml string)", app::registry());
  const auto named = std::find_if(from_text.controllers.begin(), from_text.controllers.end(),
                                  [](const auto& c) { return c.name == "sta_implicit"; });
  ASSERT_NE(named, from_text.controllers.end());
  expect_same_bits(from_c.at("text_sta_implicit"),
                   direct_torques(*named->controller, from_text.simulator.initial_state()),
                   "text_sta_implicit");
}

// the header's promise: reset and update (and signals) allocate nothing, also through the C API
TEST(CApiCrossCheck, ResetUpdateAndSignalsAllocateNothing) {
  robosmc_controller* c = nullptr;
  ASSERT_EQ(robosmc_create_from_yaml(robosmc_capi_scenario, nullptr, &c), ROBOSMC_OK);
  const std::size_t n = robosmc_dof(c);
  std::vector<double> q(n), qdot(n), q_d(n), qd_dot(n), qd_ddot(n), qd_dddot(n), tau(n);
  std::vector<double> signals(robosmc_signal_count(c));
  std::size_t allocations = 0;
  {
    test::AllocationScope scope;
    EXPECT_EQ(robosmc_reset(c, 0.0, nullptr, nullptr, 0), ROBOSMC_OK);
    for (int k = 0; k < ROBOSMC_CAPI_SAMPLES; ++k) {
      robosmc_capi_inputs(k, n, q.data(), qdot.data(), q_d.data(), qd_dot.data(), qd_ddot.data(),
                          qd_dddot.data());
      if (k == 50) q[0] = std::nan("");  // the held path too
      EXPECT_EQ(robosmc_update(c, 0.001 * k, q.data(), qdot.data(), q_d.data(), qd_dot.data(),
                               qd_ddot.data(), qd_dddot.data(), n, tau.data()),
                ROBOSMC_OK);
      EXPECT_EQ(robosmc_signals(c, signals.data(), signals.size()), ROBOSMC_OK);
    }
    allocations = scope.count();
  }
  EXPECT_EQ(allocations, 0u);
  robosmc_destroy(c);
}

}  // namespace
}  // namespace robosmc
