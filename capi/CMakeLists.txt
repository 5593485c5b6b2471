# librobosmc_c.so: the C API (include/robosmc/c/robosmc.h) beside the app, on the library, the
# scenario room and the registry (every controller type), never on the command line's rooms.
# Only the robosmc_* functions are exported: the static libraries inside stay hidden.
add_library(robosmc_c SHARED robosmc_c.cpp)
target_link_libraries(robosmc_c PRIVATE robosmc_app_registry robosmc_app_scenario robosmc::robosmc
                      robosmc_warnings)
target_include_directories(robosmc_c PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(robosmc_c PROPERTIES CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_options(robosmc_c PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
install(TARGETS robosmc_c LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# the header is installed with include/robosmc/ (top-level CMakeLists.txt)
