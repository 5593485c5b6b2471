find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

# The app layer (scenario files, commands, output files) as a library, so tests can call it.
add_library(robosmc_app STATIC)
target_include_directories(robosmc_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(robosmc_app PUBLIC robosmc::robosmc yaml-cpp CLI11::CLI11
                      nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto mujoco::mujoco
                      robosmc_warnings)
target_compile_definitions(robosmc_app PRIVATE ROBOSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           ROBOSMC_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/robosmc")
file(GLOB ROBOSMC_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM ROBOSMC_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_sources(robosmc_app PRIVATE ${ROBOSMC_APP_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/git_info.cpp)
target_compile_definitions(robosmc_app PRIVATE ROBOSMC_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# the commit in every run's manifest, refreshed at each build
add_custom_target(robosmc_git_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/git_info.cpp -P ${PROJECT_SOURCE_DIR}/cmake/git_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/git_info.cpp
  COMMENT "Reading the git commit")
add_dependencies(robosmc_app robosmc_git_info)

add_executable(robosmc_cli main.cpp)
set_target_properties(robosmc_cli PROPERTIES OUTPUT_NAME robosmc)
target_link_libraries(robosmc_cli PRIVATE robosmc_app robosmc_warnings)
install(TARGETS robosmc_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/robosmc/scenarios)
