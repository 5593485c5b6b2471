# The stats layer: every .cpp in this folder is part of the library.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(robosmc_lib PRIVATE ${sources})
