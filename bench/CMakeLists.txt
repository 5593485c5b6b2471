find_package(benchmark REQUIRED)

# Every bench/<layer>_bench.cpp is one Google Benchmark program.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
# odeint_bench measures Boost.Odeint's Dormand–Prince beside ours (Debian libboost-dev, headers)
find_package(Boost 1.74 QUIET)
if(NOT Boost_FOUND)
  message(STATUS "robosmc: no Boost headers, bench/odeint_bench.cpp not built")
  list(FILTER bench_sources EXCLUDE REGEX "/odeint_bench\\.cpp$")
endif()
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE robosmc::robosmc mujoco::mujoco benchmark::benchmark
                        robosmc_warnings)
  target_compile_definitions(${name} PRIVATE ROBOSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})  # app/bench/sim_loops.hpp
endforeach()
if(TARGET odeint_bench)
  target_link_libraries(odeint_bench PRIVATE Boost::headers)
endif()
