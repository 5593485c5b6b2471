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

# The allocation counter interposes malloc; AddressSanitizer owns malloc, so it is left out there
# and the allocation tests skip themselves (ROBOSMC_ALLOC_COUNTER undefined).
if(NOT ROBOSMC_SANITIZERS)
  add_library(robosmc_alloc_counter STATIC support/alloc_counter.cpp)
  target_include_directories(robosmc_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(robosmc_alloc_counter PUBLIC ROBOSMC_ALLOC_COUNTER=1)
  target_link_libraries(robosmc_test_support INTERFACE robosmc_alloc_counter)
endif()

file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER test_sources EXCLUDE REGEX "/packaging/")
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  if(TARGET robosmc_app)
    target_link_libraries(${name} PRIVATE robosmc_app)
  endif()
  target_link_libraries(${name} PRIVATE robosmc::robosmc robosmc_test_support GTest::gtest_main
                        robosmc_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/packaging/CMakeLists.txt)
  add_subdirectory(packaging)
endif()
