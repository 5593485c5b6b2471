# libFuzzer targets (ROBOSMC_FUZZ, Clang only): every input robosmc reads from a user, each a
# <thing>_fuzz executable. scripts/fuzz.sh TARGET EXECUTIONS runs one with its seed corpus and
# a dictionary of the scenario keys made at each run; scripts/test.sh runs each briefly.
#
# The targets link the scenario room and compile the few other app files they read with here:
# the sanitizer pass of scripts/test.sh builds only what it runs, and the rest of the app (output
# folders, campaigns' runs, reports, reproductions: 26 files) would double its build time.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
set(app ${PROJECT_SOURCE_DIR}/app)

# every type robosmc knows: app/papers/registry.cpp and each paper's registration
add_library(robosmc_fuzz_registry STATIC ${app}/papers/registry.cpp
            ${app}/papers/wang2020/registration.cpp ${app}/papers/galicki2015/registration.cpp
            ${app}/papers/ferrara2015/registration.cpp)
target_link_libraries(robosmc_fuzz_registry PUBLIC robosmc_app_scenario nlohmann_json::nlohmann_json
                      PRIVATE robosmc_warnings)

add_custom_target(robosmc_fuzz_targets)
foreach(target scenario set_override csv campaign)
  add_executable(${target}_fuzz ${target}_fuzz.cpp)
  target_include_directories(${target}_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target}_fuzz PRIVATE ROBOSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${target}_fuzz PRIVATE robosmc_fuzz_registry robosmc_warnings)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  add_dependencies(robosmc_fuzz_targets ${target}_fuzz)
endforeach()
target_sources(campaign_fuzz PRIVATE ${app}/campaign/campaign_file.cpp)
target_sources(csv_fuzz PRIVATE ${app}/cli/fracdiff_command.cpp ${app}/cli/differentiate_command.cpp
                                ${app}/output/signal_csv.cpp)
target_link_libraries(csv_fuzz PRIVATE CLI11::CLI11)
