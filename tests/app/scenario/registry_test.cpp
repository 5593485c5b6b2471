// The scenario room's registry: the loader knows only the types it is given, so the builtin
// registry names no paper's type and the catalog adds each paper's.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "app/papers/registry.hpp"
#include "app/scenario/bundled_data.hpp"
#include "app/scenario/scenario.hpp"

namespace robosmc::app {
namespace {

template <typename T>
bool has_type(const std::vector<T>& types, const std::string& name) {
  return std::any_of(types.begin(), types.end(), [&](const T& t) { return t.type == name; });
}

TEST(Registry, BuiltinHoldsOnlyTheBaselineTypes) {
  const Registry builtin = Registry::builtin();
  EXPECT_TRUE(has_type(builtin.controllers(), "pd"));
  EXPECT_TRUE(has_type(builtin.controllers(), "computed_torque"));
  for (const char* type :
       {"super_twisting", "adaptive_super_twisting", "boundary_layer_smc", "adaptive_smc"})
    EXPECT_TRUE(has_type(builtin.controllers(), type)) << type;
  EXPECT_TRUE(has_type(builtin.plants(), "planar_arm"));
  EXPECT_FALSE(has_type(builtin.controllers(), "ffotsmc_spo"));
  EXPECT_FALSE(has_type(builtin.plants(), "edda"));
}

TEST(Registry, CatalogAddsEveryPapersTypesAfterTheBuiltinOnes) {
  const Registry builtin = Registry::builtin();
  const Registry& all = registry();
  ASSERT_GT(all.controllers().size(), builtin.controllers().size());
  for (std::size_t i = 0; i < builtin.controllers().size(); ++i)
    EXPECT_EQ(all.controllers()[i].type, builtin.controllers()[i].type);
  for (const char* type :
       {"ffotsmc_spo", "galicki_tsm", "first_order_smc", "inner_loop_pd", "ssosm", "issosm"})
    EXPECT_TRUE(has_type(all.controllers(), type)) << type;
  for (const char* type : {"siso_axis", "edda", "comau_smart3"})
    EXPECT_TRUE(has_type(all.plants(), type)) << type;
}

TEST(Registry, LoaderUsesTheRegistryItIsGiven) {
  const std::string basics = bundled_path("scenarios/basics/planar2_pd_vs_computed_torque.yaml");
  const Scenario s = load_scenario(basics, Registry::builtin());
  EXPECT_EQ(s.plant, "planar_arm");
  EXPECT_FALSE(s.controllers.empty());

  const std::string wang = bundled_path("scenarios/wang2020/siso_axis.yaml");
  try {
    (void)load_scenario(wang, Registry::builtin());
    FAIL() << "a paper's plant loaded through the builtin registry";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown plant 'siso_axis' (known: planar_arm, mujoco, mujoco_rigid_body)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW((void)load_scenario(wang, registry()));
}

TEST(BundledData, FindsTheScenariosAndRobotsOfThisBuild) {
  const auto dir = bundled_data_dir();
  EXPECT_TRUE(std::filesystem::is_directory(dir / "scenarios")) << dir;
  EXPECT_TRUE(std::filesystem::is_regular_file(bundled_path("robots/panda_arm_torque.xml")));
}

}  // namespace
}  // namespace robosmc::app
