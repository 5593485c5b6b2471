cmake_minimum_required(VERSION 3.22)
project(robosmc VERSION 0.1.0 DESCRIPTION "Sliding-mode control of robot manipulators" LANGUAGES CXX)

option(ROBOSMC_BUILD_TESTS "Build the test suite" ON)
option(ROBOSMC_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(ROBOSMC_BUILD_APP "Build the robosmc command-line tool" ON)
option(ROBOSMC_SANITIZERS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROBOSMC_TSAN "Build with ThreadSanitizer" OFF)
option(ROBOSMC_WARNINGS_AS_ERRORS "Treat compiler warnings in project code as errors" ON)
option(ROBOSMC_MPI "Build robosmc campaign's MPI backend (mpirun -np K robosmc campaign ...)" OFF)
option(ROBOSMC_PYTHON "Build the robosmc Python package (pybind11; python/, docs/python.md)" OFF)
option(ROBOSMC_FUZZ "Build the libFuzzer targets (fuzz/; Clang; implies ROBOSMC_SANITIZERS)" OFF)
# Unity build: the library's and the app's files compiled 8 to a batch (CMake's UNITY_BUILD),
# each header parsed once per batch: a build from scratch takes 70 % of the time. A file's helpers
# live in its anonymous namespace, so two files of one batch must not define the same name (the
# build says so); OFF for quick rebuilds of one file.
option(ROBOSMC_UNITY_BUILD "Compile the library and app files in batches (faster from scratch)" ON)

# The controller layer's scalar (include/robosmc/core/scalar.hpp, docs/float.md): double, or
# float for embedded targets. The public interface (states, references, torques, parameters)
# stays double either way.
set(ROBOSMC_SCALAR double CACHE STRING "Scalar of the controllers' arithmetic: double or float")
set_property(CACHE ROBOSMC_SCALAR PROPERTY STRINGS double float)
if(NOT ROBOSMC_SCALAR STREQUAL "double" AND NOT ROBOSMC_SCALAR STREQUAL "float")
  message(FATAL_ERROR "ROBOSMC_SCALAR = '${ROBOSMC_SCALAR}' must be double or float")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# every #include in the one allowed direction (library layers, app rooms): checked before building
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P
                        ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake RESULT_VARIABLE layers_rc)
if(NOT layers_rc EQUAL 0)
  message(FATAL_ERROR "robosmc: fix the includes above (the rule: README.md, app/README.md)")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
if(ROBOSMC_MPI)
  # the campaign room's MPI backend (app/campaign/mpi_runner.cpp) and its test's mpiexec; the C
  # bindings (called from C++), found by FindMPI with the C compiler
  enable_language(C)
  find_package(MPI REQUIRED COMPONENTS C)
endif()

# warnings for project targets only (never for third-party headers). -Wno-restrict: GCC 12 reports
# false positives inside std::string's operator+ at -O2 (GCC bug 105329).
# In the float build the code around the library (app, tests, bindings) hands doubles to the
# operators' Real arguments on purpose (a float target's readings are floats): there the
# double->float narrowing is not reported; the library itself keeps -Wconversion.
set(robosmc_boundary_warnings)
if(ROBOSMC_SCALAR STREQUAL "float")
  set(robosmc_boundary_warnings
      $<$<NOT:$<STREQUAL:$<TARGET_PROPERTY:NAME>,robosmc_lib>>:-Wno-float-conversion>)
endif()
add_library(robosmc_warnings INTERFACE)
target_compile_options(robosmc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                       $<$<BOOL:${ROBOSMC_WARNINGS_AS_ERRORS}>:-Werror>
                       ${robosmc_boundary_warnings})
# Sanitizers: every report is an error that stops the test (-fno-sanitize-recover). GCC's
# -Wmaybe-uninitialized is off there: the instrumentation makes it fire inside the standard
# library (std::regex under -Werror), where the same code is clean in every other build.
if(ROBOSMC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROBOSMC_FUZZ needs Clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(NOT ROBOSMC_BUILD_APP)
    message(FATAL_ERROR "ROBOSMC_FUZZ fuzzes the app's readers: ROBOSMC_BUILD_APP must be ON")
  endif()
  set(ROBOSMC_SANITIZERS ON)
  # coverage feedback for libFuzzer in every object; only the fuzz targets link its main
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(ROBOSMC_SANITIZERS AND ROBOSMC_TSAN)
  message(FATAL_ERROR "ROBOSMC_SANITIZERS and ROBOSMC_TSAN: ThreadSanitizer does not combine with AddressSanitizer; build them in two folders")
endif()
# The tests' allocation counter under a sanitizer has Eigen check its allocations: the whole
# build must agree on EIGEN_RUNTIME_NO_MALLOC (tests/support/alloc_counter_new.cpp).
if(ROBOSMC_SANITIZERS OR ROBOSMC_TSAN)
  add_compile_definitions(EIGEN_RUNTIME_NO_MALLOC)
endif()
if(ROBOSMC_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(ROBOSMC_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer
                      $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=thread)
endif()

# --- the library: layers core, stats, fractional, model, estimation, control, sim ------------
add_library(robosmc_lib)
add_library(robosmc::robosmc ALIAS robosmc_lib)
set_target_properties(robosmc_lib PROPERTIES OUTPUT_NAME robosmc EXPORT_NAME robosmc
                                             VERSION ${PROJECT_VERSION})
target_include_directories(robosmc_lib PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(robosmc_lib PUBLIC Eigen3::Eigen PRIVATE mujoco::mujoco
                      $<BUILD_INTERFACE:robosmc_warnings>)
target_compile_features(robosmc_lib PUBLIC cxx_std_20)
if(ROBOSMC_SCALAR STREQUAL "float")
  # users see the same Real; inside the library a float silently promoted to double (x * 0.5)
  # is an error like a double narrowed to float (-Wconversion)
  target_compile_definitions(robosmc_lib PUBLIC ROBOSMC_SCALAR_FLOAT)
  target_compile_options(robosmc_lib PRIVATE -Wdouble-promotion)
endif()
set_target_properties(robosmc_lib PROPERTIES UNITY_BUILD ${ROBOSMC_UNITY_BUILD})
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/robosmc/version.hpp @ONLY)
foreach(layer core stats fractional model estimation control sim)
  add_subdirectory(src/${layer})
endforeach()

# --- the command-line tool ---------------------------------------------------------------------
if(ROBOSMC_BUILD_APP)
  add_subdirectory(app)
endif()

# --- the C API: librobosmc_c.so (capi/, include/robosmc/c/robosmc.h, docs/deployment.md) --------
# Not in a sanitizer build: its linker flags are the C++ compiler's (clang's --ld-path), and an
# instrumented shared library needs an instrumented host program.
option(ROBOSMC_C_API "Build the C API librobosmc_c.so (capi/)" ON)
if(ROBOSMC_C_API AND ROBOSMC_BUILD_APP AND NOT ROBOSMC_SANITIZERS AND NOT ROBOSMC_TSAN)
  enable_language(C)  # its test is a C program
  add_subdirectory(capi)
endif()

# --- the Python package -------------------------------------------------------------------------
if(ROBOSMC_PYTHON)
  if(NOT ROBOSMC_BUILD_APP)
    message(FATAL_ERROR "ROBOSMC_PYTHON binds the app's scenario and campaign code: ROBOSMC_BUILD_APP must be ON")
  endif()
  if(ROBOSMC_SANITIZERS OR ROBOSMC_TSAN)
    message(FATAL_ERROR "ROBOSMC_PYTHON: an instrumented module cannot load into an uninstrumented interpreter")
  endif()
  if(ROBOSMC_BUILD_TESTS)
    enable_testing()
  endif()
  add_subdirectory(python)
endif()

# --- tests and benchmarks ----------------------------------------------------------------------
if(ROBOSMC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROBOSMC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(ROBOSMC_FUZZ)
  add_subdirectory(fuzz)
endif()

# --- install and export robosmc::robosmc -------------------------------------------------------
install(TARGETS robosmc_lib EXPORT robosmcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/robosmc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/robosmc/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/robosmc)
install(EXPORT robosmcTargets NAMESPACE robosmc::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/robosmc)
configure_package_config_file(cmake/robosmcConfig.cmake.in
  ${PROJECT_BINARY_DIR}/robosmcConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/robosmc)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/robosmcConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/robosmcConfig.cmake ${PROJECT_BINARY_DIR}/robosmcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/robosmc)
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/robosmc/robots)
