# libFuzzer targets (ROBOSMC_FUZZ, Clang only): every input robosmc reads from a user, each a
# <thing>_fuzz executable. scripts/fuzz.sh TARGET EXECUTIONS runs one with its seed corpus and
# a dictionary of the scenario keys made at each run; scripts/test.sh runs each briefly.
#
# The targets link the rooms they read with and the registry of every type; csv_fuzz compiles the
# two commands it runs here: the sanitizer pass of scripts/test.sh builds only what it runs, and
# the rest of the app (reports, reproductions, the command line: 30 files) would double its
# build time.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
set(app ${PROJECT_SOURCE_DIR}/app)

add_custom_target(robosmc_fuzz_targets)
foreach(target scenario set_override csv campaign replay)
  add_executable(${target}_fuzz ${target}_fuzz.cpp)
  target_include_directories(${target}_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target}_fuzz PRIVATE ROBOSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${target}_fuzz PRIVATE robosmc_app_registry robosmc_warnings)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  add_dependencies(robosmc_fuzz_targets ${target}_fuzz)
endforeach()
target_link_libraries(campaign_fuzz PRIVATE robosmc_app_campaign)
target_sources(csv_fuzz PRIVATE ${app}/cli/fracdiff_command.cpp ${app}/cli/differentiate_command.cpp)
target_link_libraries(csv_fuzz PRIVATE robosmc_app_output CLI11::CLI11)
target_link_libraries(replay_fuzz PRIVATE robosmc_app_output)
