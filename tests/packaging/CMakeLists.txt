# A small outside project that consumes an installed robosmc, as a user's project would.
cmake_minimum_required(VERSION 3.22)
project(robosmc_consumer LANGUAGES CXX)

find_package(robosmc 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE robosmc::robosmc)
