find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/<layer>/<thing>_test.cpp is one GoogleTest executable, registered with ctest. Tests
# link the app layer too (which brings the library), so a test may exercise a command directly.
add_library(robosmc_test_support INTERFACE)
target_include_directories(robosmc_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robosmc_test_support INTERFACE GTest::gtest)
target_compile_definitions(robosmc_test_support INTERFACE
  ROBOSMC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ROBOSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROBOSMC_BINARY_DIR="${PROJECT_BINARY_DIR}")

# The allocation counter interposes malloc; in a sanitizer build, which owns malloc, it counts
# operator new and has Eigen assert on its allocations instead (support/alloc_counter_new.cpp).
if(ROBOSMC_SANITIZERS OR ROBOSMC_TSAN)
  add_library(robosmc_alloc_counter STATIC support/alloc_counter_new.cpp)
  target_link_libraries(robosmc_alloc_counter PUBLIC Eigen3::Eigen)
else()
  add_library(robosmc_alloc_counter STATIC support/alloc_counter.cpp)
endif()
target_include_directories(robosmc_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(robosmc_alloc_counter PUBLIC ROBOSMC_ALLOC_COUNTER=1)
target_link_libraries(robosmc_test_support INTERFACE robosmc_alloc_counter)

file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER test_sources EXCLUDE REGEX "/packaging/")
list(FILTER test_sources EXCLUDE REGEX "/mpi_runner_test\\.cpp$")  # registered below
list(FILTER test_sources EXCLUDE REGEX "/capi/")  # the C API's: registered below
# One label per test (ctest -L takes a regular expression): `library` for a test of the library
# alone, `app` for one that includes app/ headers, with `-threads` for the tests that run threads
# (the ThreadSanitizer pass): -L library, -L app and -L threads each select theirs.
set(threaded_tests thread_safety_test parallel_runs_test run_campaign_test tune_threads_test
    triple_buffer_test realtime_loop_test live_gains_threads_test)
# An app test links the rooms its #include lines name (app/<room>/…; app/papers/registry.hpp is
# robosmc_app_registry's). robosmc_core_tests builds the library's tests and the app's that use
# nothing above the campaign room: what the sanitizer passes of scripts/test.sh build and run,
# without the reports, reproductions and command line.
set(core_rooms scenario registry output campaign tune realtime)
# Precompiled headers: the external headers most tests include (GoogleTest, Eigen, nlohmann/json,
# the standard library's), parsed once for all of them: a third of a test file's compile time.
# Off with the unity build, so the one build without batches (the ThreadSanitizer pass) still
# checks that each test file includes what it uses.
if(ROBOSMC_UNITY_BUILD)
  add_executable(robosmc_test_pch support/pch.cpp)  # an executable: the same -fPIE as the tests
  target_link_libraries(robosmc_test_pch PRIVATE robosmc::robosmc robosmc_test_support
                        robosmc_warnings)
  if(TARGET robosmc_app_output)  # nlohmann/json comes with the app
    target_link_libraries(robosmc_test_pch PRIVATE robosmc_app_output)
    target_precompile_headers(robosmc_test_pch PRIVATE <nlohmann/json.hpp>)
  endif()
  target_precompile_headers(robosmc_test_pch PRIVATE <gtest/gtest.h> <Eigen/Dense> <algorithm> <cmath> <filesystem> <fstream> <limits> <random> <sstream>
    <string> <vector>)
endif()
add_custom_target(robosmc_core_tests)
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  file(STRINGS ${src} app_includes REGEX "^#include \"app/")
  if(app_includes AND NOT TARGET robosmc_app)
    continue()
  endif()
  set(rooms)
  foreach(line ${app_includes})
    if(line MATCHES "^#include \"app/papers/registry\\.hpp\"")
      list(APPEND rooms registry)
    elseif(line MATCHES "^#include \"app/([a-z]+)/")
      list(APPEND rooms ${CMAKE_MATCH_1})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES rooms)
  add_executable(${name} ${src})
  set(label library)
  if(rooms)
    set(label app)
    list(TRANSFORM rooms PREPEND robosmc_app_ OUTPUT_VARIABLE room_targets)
    target_link_libraries(${name} PRIVATE ${room_targets})
  endif()
  if(name IN_LIST threaded_tests)
    string(APPEND label -threads)
  endif()
  target_link_libraries(${name} PRIVATE robosmc::robosmc robosmc_test_support GTest::gtest_main
                        robosmc_warnings)
  if(TARGET robosmc_test_pch)
    target_precompile_headers(${name} REUSE_FROM robosmc_test_pch)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
  list(REMOVE_ITEM rooms ${core_rooms})
  if(NOT rooms)
    add_dependencies(robosmc_core_tests ${name})
  endif()
endforeach()

# docs/deployment/'s wrappers are compiled by this test, included from the source tree
if(TARGET deployment_snippets_test)
  target_include_directories(deployment_snippets_test PRIVATE ${PROJECT_SOURCE_DIR})
endif()

# The campaign's MPI backend: with ROBOSMC_MPI, `mpiexec -np 2 robosmc campaign` against the
# serial campaign (records digest and summary.json), --resume and bad input under mpiexec; without
# it, the fallback's exit-2 message. One ctest case, so its GoogleTest cases (2 processes each) run in turn.
if(TARGET robosmc_cli)
  add_executable(mpi_runner_test app/campaign/mpi_runner_test.cpp)
  target_link_libraries(mpi_runner_test PRIVATE robosmc_app_campaign robosmc_app_registry
                        robosmc_test_support GTest::gtest_main
                        robosmc_warnings)
  add_dependencies(mpi_runner_test robosmc_cli)
  if(ROBOSMC_MPI)
    target_compile_definitions(mpi_runner_test PRIVATE ROBOSMC_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
  add_test(NAME campaign.mpi_runner COMMAND mpi_runner_test)
  set_tests_properties(campaign.mpi_runner PROPERTIES TIMEOUT 600 ENVIRONMENT
                       "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# The C API (include/robosmc/c/robosmc.h, librobosmc_c.so) from C: capi.c_program, a C99 program
# built by the C compiler, runs controllers made from a scenario text and a file and every error
# path, writing its torques; CApiCrossCheck recomputes them with the controllers directly (bit
# for bit) and counts the allocations of the C API's real-time calls. Label capi (not library or app: the sanitizer passes do not build the C API). The
# header also compiles as strict C89.
if(TARGET robosmc_c)
  add_library(capi_header_c89 OBJECT capi/header_c89.c)
  set_target_properties(capi_header_c89 PROPERTIES C_STANDARD 90 C_STANDARD_REQUIRED ON
                        C_EXTENSIONS OFF)
  target_compile_options(capi_header_c89 PRIVATE -Wall -Wextra -pedantic -Werror)
  target_include_directories(capi_header_c89 PRIVATE ${PROJECT_SOURCE_DIR}/include)
  add_executable(capi_test_c capi/capi_test.c $<TARGET_OBJECTS:capi_header_c89>)
  set_target_properties(capi_test_c PROPERTIES OUTPUT_NAME capi_test C_STANDARD 99
                        C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(capi_test_c PRIVATE -Wall -Wextra -pedantic -Werror)
  target_link_libraries(capi_test_c PRIVATE robosmc_c m)
  set(capi_torques ${CMAKE_CURRENT_BINARY_DIR}/capi_torques.txt)
  set(capi_file_scenario ${PROJECT_SOURCE_DIR}/scenarios/basics/planar2_super_twisting.yaml)
  add_test(NAME capi.c_program COMMAND capi_test_c ${capi_file_scenario} ${capi_torques})
  set_tests_properties(capi.c_program PROPERTIES LABELS capi FIXTURES_SETUP capi_torques)

  add_executable(capi_crosscheck_test capi/capi_crosscheck_test.cpp)
  target_include_directories(capi_crosscheck_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/capi)
  target_compile_definitions(capi_crosscheck_test PRIVATE ROBOSMC_CAPI_TORQUES="${capi_torques}"
                             ROBOSMC_CAPI_FILE_SCENARIO="${capi_file_scenario}")
  target_link_libraries(capi_crosscheck_test PRIVATE robosmc_c robosmc_app_registry
                        robosmc_app_scenario robosmc::robosmc robosmc_test_support
                        GTest::gtest_main robosmc_warnings)
  add_dependencies(capi_crosscheck_test capi_test_c)
  gtest_discover_tests(capi_crosscheck_test DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS capi FIXTURES_REQUIRED capi_torques)
endif()

# The installed package, consumed by an outside project (tests/packaging); not in a sanitizer
# build, whose static library an unsanitized consumer cannot link.
if(NOT ROBOSMC_SANITIZERS AND NOT ROBOSMC_TSAN)
add_test(NAME packaging.find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/packaging -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/packaging/run_packaging_test.cmake)
set_tests_properties(packaging.find_package PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()

# The installed robosmc, moved away from its prefix, finds its bundled data (app/scenario/bundled_data.hpp).
if(TARGET robosmc_cli)
  add_test(NAME packaging.installed_cli
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/installed_cli -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/packaging/run_install_test.cmake)
  set_tests_properties(packaging.installed_cli PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()

# The include direction of the library layers and the app rooms, and a tree that breaks it.
add_test(NAME layers.include_direction
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
add_test(NAME layers.wrong_include_fails
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${CMAKE_COMMAND};-DROOT=${CMAKE_CURRENT_SOURCE_DIR}/data/layers_bad;-P;${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake"
                 -DSTATUS=1 "-DREGEX=app/scenario/uses_cli.cpp \\(scenario\\) includes app/cli/.*src/core/uses_sim.cpp \\(core\\) includes robosmc/sim/"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_expect.cmake)

# The command-line tool itself: exit statuses and messages of the contract.
function(robosmc_cli_test name status regex)
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:robosmc_cli>;${ARGN}"
           -DSTATUS=${status} "-DREGEX=${regex}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_expect.cmake)
endfunction()
# Bad input (docs/scenarios.md, "Limits" and "Output folders"): exit 2, the message, and the
# output folder OUT not written.
function(robosmc_cli_bad_input_test name regex out)
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:robosmc_cli>;${ARGN}"
           -DSTATUS=2 "-DREGEX=${regex}" "-DABSENT=${out}"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_expect.cmake)
endfunction()
if(TARGET robosmc_cli)
  set(planar2 ${PROJECT_SOURCE_DIR}/scenarios/basics/planar2_pd_vs_computed_torque.yaml)
  robosmc_cli_bad_input_test(run_dev_zero_exits_2
                             "/dev/zero: the scenario file is larger than the limit of 4 MiB"
                             ${CMAKE_CURRENT_BINARY_DIR}/cli_dev_zero
                             run /dev/zero --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dev_zero)
  robosmc_cli_bad_input_test(run_delay_over_the_limit_exits_2
                             "--set actuation_delay=1000000000: actuation_delay: 1000000000 samples, over the limit of 100000 \\(limits.max_delay"
                             ${CMAKE_CURRENT_BINARY_DIR}/cli_delay
                             run ${planar2} --set actuation_delay=1000000000
                             --out ${CMAKE_CURRENT_BINARY_DIR}/cli_delay)
  robosmc_cli_bad_input_test(run_substeps_do_not_wrap_exits_2
                             "--set substeps=4294967297: substeps: expected a whole number from 0 to 2147483647"
                             ${CMAKE_CURRENT_BINARY_DIR}/cli_wrap
                             run ${planar2} --set substeps=4294967297
                             --out ${CMAKE_CURRENT_BINARY_DIR}/cli_wrap)
  # a folder name over the file system's 255 bytes: a message, not a std::filesystem exception
  string(REPEAT a 300 long_name)
  robosmc_cli_bad_input_test(campaign_out_name_too_long_exits_2
                             "robosmc: .*/${long_name}/campaign.sqlite: File name too long"
                             ${CMAKE_CURRENT_BINARY_DIR}/${long_name}
                             campaign ${PROJECT_SOURCE_DIR}/scenarios/campaigns/edda_faults.yaml
                             --draws 1 --out ${CMAKE_CURRENT_BINARY_DIR}/${long_name})
  # tests/data is someone's folder: reproduce refuses it before running anything
  robosmc_cli_bad_input_test(reproduce_into_a_foreign_folder_exits_2
                             "output folder .*tests/data: is not empty and was not written by robosmc"
                             ${CMAKE_CURRENT_SOURCE_DIR}/data/wang2020
                             reproduce wang2020 --out ${CMAKE_CURRENT_SOURCE_DIR}/data)
  robosmc_cli_bad_input_test(reproduce_budget_without_tuned_exits_2
                             "--budget is the fair-gains studies' \\(--tuned\\)"
                             ${CMAKE_CURRENT_BINARY_DIR}/cli_budget
                             reproduce ferrara2015 --budget 10 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_budget)
  # robosmc realtime: the cycles checked before anything is loaded or allocated; an unknown
  # controller named; nothing written
  robosmc_cli_bad_input_test(realtime_zero_cycles_exits_2
                             "--cycles 0: must be a whole number from 1 to 10000000"
                             ${CMAKE_CURRENT_BINARY_DIR}/cli_realtime_cycles
                             realtime ${planar2} --cycles 0
                             --out ${CMAKE_CURRENT_BINARY_DIR}/cli_realtime_cycles)
  robosmc_cli_bad_input_test(realtime_unknown_controller_exits_2
                             "--controller pdd: no controller of that name"
                             ${CMAKE_CURRENT_BINARY_DIR}/cli_realtime_controller
                             realtime ${planar2} --cycles 10 --controller pdd
                             --out ${CMAKE_CURRENT_BINARY_DIR}/cli_realtime_controller)
  robosmc_cli_test(bad_scenario_exits_2 2 "not_a_scenario.yaml: line 1: missing key 'plant'"
                   run ${CMAKE_CURRENT_SOURCE_DIR}/data/not_a_scenario.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
  robosmc_cli_test(unknown_option_exits_2 2 "--frobnicate" run x.yaml --frobnicate)
  robosmc_cli_test(log_unknown_mode_exits_2 2 "--log: .*every" run ${planar2} --log every
                   --out ${CMAKE_CURRENT_BINARY_DIR}/cli_log_mode)
  robosmc_cli_test(list 0 "computed_torque.*basics/planar2" list)
  robosmc_cli_test(list_type 0 "kp +100 +N m/rad +> 0.*gravity_compensation +false" list pd)
  robosmc_cli_test(list_mujoco_payload 0
                   "payload_mass +0 +kg +>= 0.*payload_offset +\\[0, 0, 0\\] +m +3 numbers.*payload_inertia +0 +kg m\\^2"
                   list mujoco)
  robosmc_cli_test(list_planar_arm_payload 0
                   "payload_mass +0 +kg.*payload_offset +\\[0, 0, 0\\] +m .*y must be 0.*payload_inertia +0"
                   list planar_arm)
  robosmc_cli_test(list_unknown_type_exits_2 2 "no controller or plant type 'pdd' \\(known: zero_torque, pd" list pdd)
  # robosmc replay: a missing or bad replay file is bad input (docs/replay.md)
  robosmc_cli_test(replay_missing_file_exits_2 2 "nope\\.replay: cannot open the replay file" replay nope.replay)
  robosmc_cli_test(replay_not_a_replay_file_exits_2 2 "computed_torque\\.yaml: not a robosmc replay file"
                   replay ${PROJECT_SOURCE_DIR}/scenarios/basics/planar2_pd_vs_computed_torque.yaml)
  robosmc_cli_test(version 0 "0\\.1\\.0" --version)
  # every controller's instruction counts under callgrind, the worst path found and named
  robosmc_cli_test(bench_instructions_quick 0
                   "ffotsmc_spo +spo_method: explicit_euler, feed: hold +panda \\(7\\)[^\n]* 1\\.00  met\n.*adaptive_smc .*targets: [0-9]+ of 17 met"
                   bench --instructions --quick)
  # without valgrind: a message naming it, exit 1
  add_test(NAME cli.bench_instructions_without_valgrind_exits_1
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${CMAKE_COMMAND};-E;env;PATH=/nonexistent;$<TARGET_FILE:robosmc_cli>;bench;--instructions"
                   -DSTATUS=1 "-DREGEX=needs valgrind on PATH \\(Debian package valgrind\\)"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_expect.cmake)
  # a stated stability condition violated: exit 2 naming value, index and rule, nothing written
  robosmc_cli_test(super_twisting_gains_exit_2 2
                   "k2\\[0\\] = 110 must be > 117.013888889 with k1\\[0\\] = 15, L\\[0\\] = 100 \\(strict quadratic Lyapunov function of Moreno & Osorio 2012"
                   run ${PROJECT_SOURCE_DIR}/scenarios/basics/planar2_super_twisting.yaml
                   --set controllers.sta_implicit.k1=15 --set controllers.sta_implicit.k2=[110,300]
                   --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out_sta)
  robosmc_cli_test(boundary_layer_phi_exit_2 2 "controllers\\[1\\]: phi = 0 must be > 0"
                   run ${PROJECT_SOURCE_DIR}/scenarios/basics/planar2_boundary_layer_smc.yaml
                   --set controllers.narrow_layer.phi=0 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out_bl)
  robosmc_cli_test(adaptation_rate_exit_2 2 "controllers\\[0\\]: eta = -1 must be > 0"
                   run ${PROJECT_SOURCE_DIR}/scenarios/basics/planar2_adaptive_super_twisting.yaml
                   --set controllers.adaptive_sta.eta=-1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out_asta)
endif()
