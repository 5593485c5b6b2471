# libFuzzer targets (ROBOSMC_FUZZ, Clang only): every input robosmc reads from a user, each a
# <thing>_fuzz executable. scripts/fuzz.sh TARGET EXECUTIONS runs one with its seed corpus and
# the scenario keys' dictionary (fuzz/scenario.dict); scripts/test.sh runs each briefly.
add_custom_target(robosmc_fuzz_targets)
foreach(target scenario set_override csv campaign)
  add_executable(${target}_fuzz ${target}_fuzz.cpp)
  target_include_directories(${target}_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target}_fuzz PRIVATE ROBOSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${target}_fuzz PRIVATE robosmc_app_papers robosmc_warnings)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  add_dependencies(robosmc_fuzz_targets ${target}_fuzz)
endforeach()
# the CSV commands live in the cli room
target_link_libraries(csv_fuzz PRIVATE robosmc_app_cli)
