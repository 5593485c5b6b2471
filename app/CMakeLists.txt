find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Threads REQUIRED)

# The robosmc tool in rooms, each a static library that links only the rooms it may use
# (app/README.md): cli -> {papers, bench} -> {report -> campaign -> output -> scenario} -> the
# library.
# cmake/check_layers.cmake enforces the same direction on every #include.
# Each paper's registration.cpp and papers/registry.cpp form a library of their own,
# robosmc_app_registry (every type robosmc knows, using the scenario room only), which the papers
# room links: the fuzz targets and the sanitizer passes' tests use it without the reproductions.
file(GLOB registry_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/papers/registry.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/papers/*/registration.cpp)

function(robosmc_app_room name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/cli/main\\.cpp$")
  list(REMOVE_ITEM sources ${registry_sources})
  add_library(robosmc_app_${name} STATIC ${sources})
  target_link_libraries(robosmc_app_${name} PRIVATE robosmc_warnings)
  set_target_properties(robosmc_app_${name} PROPERTIES UNITY_BUILD ${ROBOSMC_UNITY_BUILD})
endfunction()

robosmc_app_room(scenario)
target_include_directories(robosmc_app_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(robosmc_app_scenario PUBLIC robosmc::robosmc yaml-cpp
                      PRIVATE OpenSSL::Crypto mujoco::mujoco)
# bundled data: the install's data folder relative to the executable, then the source tree
file(RELATIVE_PATH bin_to_data ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR})
target_compile_definitions(robosmc_app_scenario PRIVATE ROBOSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           ROBOSMC_BIN_TO_DATA_DIR="${bin_to_data}")

find_package(zstd REQUIRED)  # the time series as .csv.zst (app/output/timeseries.hpp)
robosmc_app_room(output)
target_link_libraries(robosmc_app_output PUBLIC robosmc_app_scenario nlohmann_json::nlohmann_json
                      PRIVATE mujoco::mujoco zstd::libzstd_shared)
target_sources(robosmc_app_output PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/git_info.cpp)
target_compile_definitions(robosmc_app_output PRIVATE ROBOSMC_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
# the commit in every run's manifest, refreshed at each build
add_custom_target(robosmc_git_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/git_info.cpp -P ${PROJECT_SOURCE_DIR}/cmake/git_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/git_info.cpp
  COMMENT "Reading the git commit")
add_dependencies(robosmc_app_output robosmc_git_info)

find_package(SQLite3 REQUIRED)
robosmc_app_room(campaign)
# its `json` (nlohmann::json) and number() (inf as "inf") differ from campaign_summary.cpp's
set_source_files_properties(campaign/record_json.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(robosmc_app_campaign PUBLIC robosmc_app_output PRIVATE SQLite::SQLite3
                      Threads::Threads)
# ROBOSMC_MPI: `mpirun -np K robosmc campaign` spreads the runs over the ranks. Only
# app/campaign/mpi_runner.cpp reads the definition (it has the MPI code and, without it, a deliberate
# fallback that refuses an MPI launch with exit 2); no header changes with it.
if(ROBOSMC_MPI)
  target_link_libraries(robosmc_app_campaign PRIVATE MPI::MPI_C)
  set_source_files_properties(campaign/mpi_runner.cpp PROPERTIES COMPILE_DEFINITIONS
                              ROBOSMC_WITH_MPI=1)
endif()

# robosmc tune: NLopt's derivative-free optimizers (Debian libnlopt-cxx-dev)
find_package(NLopt REQUIRED)
robosmc_app_room(tune)
target_link_libraries(robosmc_app_tune PUBLIC robosmc_app_campaign robosmc_app_output
                      PRIVATE NLopt::nlopt SQLite::SQLite3 Threads::Threads)

# robosmc realtime: the timed loop, its simulated robot and the figures (app/realtime/)
robosmc_app_room(realtime)
target_link_libraries(robosmc_app_realtime PUBLIC robosmc_app_output PRIVATE Threads::Threads)

robosmc_app_room(report)
target_link_libraries(robosmc_app_report PUBLIC robosmc_app_campaign robosmc_app_output)

add_library(robosmc_app_registry STATIC ${registry_sources})
set_target_properties(robosmc_app_registry PROPERTIES UNITY_BUILD ${ROBOSMC_UNITY_BUILD})
target_link_libraries(robosmc_app_registry PUBLIC robosmc_app_scenario nlohmann_json::nlohmann_json
                      PRIVATE robosmc_warnings)

robosmc_app_room(papers)
target_link_libraries(robosmc_app_papers PUBLIC robosmc_app_registry robosmc_app_report
                      robosmc_app_tune robosmc_app_campaign robosmc_app_output
                      robosmc_app_scenario)

robosmc_app_room(bench)
target_link_libraries(robosmc_app_bench PUBLIC robosmc_app_papers PRIVATE mujoco::mujoco SQLite::SQLite3)

robosmc_app_room(cli)
target_link_libraries(robosmc_app_cli PUBLIC robosmc_app_papers robosmc_app_bench robosmc_app_realtime
                      CLI11::CLI11)

# every room, for the tests
add_library(robosmc_app INTERFACE)
target_link_libraries(robosmc_app INTERFACE robosmc_app_cli)

add_executable(robosmc_cli cli/main.cpp)
set_target_properties(robosmc_cli PROPERTIES OUTPUT_NAME robosmc)
target_link_libraries(robosmc_cli PRIVATE robosmc_app_cli robosmc_warnings)
install(TARGETS robosmc_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/robosmc/scenarios)
