// `robosmc bench --quick`: every figure is there, finite and positive, and the JSON file holds
// the same document. The speed itself is never asserted (the machine is shared).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "app/bench/bench.hpp"
#include "app/scenario/exit_status.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

void expect_positive_finite(const nlohmann::json& entry, const char* key) {
  ASSERT_TRUE(entry.contains(key)) << entry.dump();
  const double v = entry[key].get<double>();
  EXPECT_TRUE(std::isfinite(v) && v > 0.0) << key << " = " << v << " in " << entry.dump();
}

TEST(BenchCommand, QuickRunWritesEveryFigure) {
  const test::ScratchDir scratch("bench_test");
  const fs::path file = scratch / "bench.json";
  BenchOptions options;
  options.quick = true;
  options.json_file = file.string();
  std::ostringstream out, err;
  nlohmann::json result;
  ASSERT_EQ(run_bench(options, out, err, &result), kExitOk) << err.str();
  EXPECT_TRUE(err.str().empty()) << err.str();

  // written whole through a temporary file and a rename: the folder holds the JSON alone
  std::vector<fs::path> written;
  for (const auto& entry : fs::directory_iterator(scratch.path())) written.push_back(entry.path());
  ASSERT_EQ(written, std::vector<fs::path>{file});
  std::ifstream in(file);
  ASSERT_TRUE(in.good());
  const nlohmann::json j = nlohmann::json::parse(in);
  fs::remove(file);
  EXPECT_EQ(j, result);
  EXPECT_TRUE(j["quick"].get<bool>());

  // every controller of the brief on its paper's plant, FFOTSMCSPO on the Panda twice, the
  // standard baselines on the Panda (super-twisting in both discretizations)
  std::multiset<std::string> expected = {
      "ffotsmc_spo/siso_axis",    "ffotsmc_spo/panda (7)",    "ffotsmc_spo/panda (7)",
      "galicki_tsm/edda (2)",     "first_order_smc/edda (2)", "inner_loop_pd/comau_smart3 (3)",
      "ssosm/comau_smart3 (3)",   "issosm/comau_smart3 (3)",  "pd/panda (7)",
      "computed_torque/panda (7)", "super_twisting/panda (7)", "super_twisting/panda (7)",
      "adaptive_super_twisting/panda (7)", "boundary_layer_smc/panda (7)",
      "adaptive_smc/panda (7)"};
  std::multiset<std::string> got;
  for (const auto& u : j["update"]) {
    got.insert(u["controller"].get<std::string>() + "/" + u["plant"].get<std::string>());
    expect_positive_finite(u, "median_us");
    expect_positive_finite(u, "max_us");
    EXPECT_GE(u["max_us"].get<double>(), u["p999_us"].get<double>());
    EXPECT_GE(u["p999_us"].get<double>(), u["p99_us"].get<double>());
    EXPECT_GE(u["p99_us"].get<double>(), u["median_us"].get<double>());
    EXPECT_EQ(u.contains("target_p999_met"), u["dof"] == 7 && u["controller"] == "ffotsmc_spo");
    EXPECT_EQ(u["calls"].get<int>(), j["update_calls"].get<int>());
    EXPECT_EQ(u.contains("target_met"), u["dof"].get<int>() == 7) << u.dump();
  }
  EXPECT_EQ(got, expected);
  std::set<std::string> memories;
  for (const auto& u : j["update"])
    if (u["controller"] == "ffotsmc_spo" && u["dof"] == 7) memories.insert(u["variant"]);
  EXPECT_EQ(memories.size(), 2u);

  // the fractional operator: every implementation timed, the ratios from those times
  ASSERT_EQ(j["fractional"].size(), 1u);
  const auto& f = j["fractional"][0];
  for (const char* key :
       {"full_memory_ns", "window50_ns", "soe_operators_ns", "soe_bank_portable_ns", "soe_bank_ns"})
    expect_positive_finite(f, key);
  EXPECT_GT(f["exponentials"].get<int>(), 0);
  EXPECT_DOUBLE_EQ(f["full_over_bank"].get<double>(),
                   f["full_memory_ns"].get<double>() / f["soe_bank_ns"].get<double>());
  EXPECT_EQ(f["target_met"].get<bool>(), f["full_over_bank"].get<double>() >= 200.0);
  EXPECT_EQ(f["target_window_met"].get<bool>(), f["bank_over_window"].get<double>() <= 1.5);
  EXPECT_EQ(f.contains("soe_bank_avx2_ns"), f["kernel"] == "avx2");

  ASSERT_EQ(j["simulation_overhead"].size(), 2u);
  for (const auto& o : j["simulation_overhead"]) {
    expect_positive_finite(o, "bare_mujoco_s");
    expect_positive_finite(o, "robosmc_s");
    expect_positive_finite(o, "ratio");
    EXPECT_TRUE(o.contains("target_met"));
  }

  std::set<std::string> plants;
  for (const auto& r : j["real_time_factor"]) {
    plants.insert(r["plant"].get<std::string>());
    expect_positive_finite(r, "wall_s");
    expect_positive_finite(r, "real_time_factor");
    EXPECT_TRUE(r.contains("target_met"));
    // the scenarios' integrator is accurate to its tolerance against the finer reference, and
    // RK4 at the same cost per sample is not better
    const double dopri5 = r["dopri5"]["max_q_error_vs_reference_rad"].get<double>();
    EXPECT_LE(dopri5, 1e-9) << r["plant"];
    EXPECT_GE(r["one_substep"]["max_q_error_vs_reference_rad"].get<double>(), dopri5) << r["plant"];
  }
  EXPECT_EQ(plants, (std::set<std::string>{"siso_axis", "edda", "comau_smart3", "planar_arm"}));

  // the table names every figure and says which targets hold
  const std::string table = out.str();
  for (const char* word : {"galicki_tsm", "memory: fast (SOE)", "bare s", "comau_smart3",
                           "dopri5 (1e-10)", "rk4 x10", "preemption", "7 SoeOperators",
                           "full / bank", "targets: "})
    EXPECT_NE(table.find(word), std::string::npos) << word << " missing from\n" << table;
}

TEST(BenchCommand, JsonPathThatIsAFolderIsBadInputAndLeavesItAlone) {
  const test::ScratchDir scratch("bench_test");
  BenchOptions options;
  options.quick = true;
  options.json_file = scratch.path().string();
  std::ostringstream out, err;
  EXPECT_EQ(run_bench(options, out, err), kExitBadInput);
  EXPECT_TRUE(out.str().empty()) << "measured before checking the path";
  EXPECT_TRUE(fs::is_directory(scratch.path()));
}

TEST(BenchCommand, UnwritableJsonIsBadInput) {
  BenchOptions options;
  options.quick = true;
  options.json_file = "/nonexistent-dir/bench.json";
  std::ostringstream out, err;
  EXPECT_EQ(run_bench(options, out, err), kExitBadInput);
  EXPECT_NE(err.str().find("/nonexistent-dir/bench.json"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace robosmc::app
