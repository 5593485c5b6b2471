find_package(benchmark REQUIRED)

# Every bench/<layer>_bench.cpp is one Google Benchmark program.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE robosmc::robosmc mujoco::mujoco benchmark::benchmark
                        robosmc_warnings)
  target_compile_definitions(${name} PRIVATE ROBOSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})  # app/bench/sim_loops.hpp
endforeach()
