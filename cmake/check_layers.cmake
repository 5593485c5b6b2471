# Checks that every #include in the library and the app goes in the one allowed direction
# (README's folder map, app/README.md). Run as `cmake -DROOT=<tree> -P check_layers.cmake`: at
# configure time by CMakeLists.txt, and as the ctest case layers.include_direction. Exits with an
# error listing every include against the direction.
#
# library layers (include/robosmc/<layer>/, src/<layer>/): a layer uses only the ones before it
#   core -> stats -> fractional -> model -> estimation -> control -> sim -> deploy (the adapters
#   a robot framework wraps), and never the app;
# app rooms (app/<room>/): a room uses itself, the library and the rooms listed for it;
# the C API (capi/), a binding beside the app: the library, the scenario room and the registry
# (app/papers/registry.hpp), never the command line or the other rooms.
cmake_minimum_required(VERSION 3.22)
if(NOT ROOT)
  message(FATAL_ERROR "check_layers.cmake: pass -DROOT=<source tree>")
endif()

set(library_layers core stats fractional model estimation control sim deploy)
set(room_scenario "")
set(room_output scenario)
set(room_campaign output scenario)
set(room_realtime output scenario)
set(room_report campaign output scenario)
set(room_tune campaign output scenario)
set(room_papers report tune campaign output scenario)
set(room_bench papers report tune campaign output scenario)
set(room_cli bench papers realtime report tune campaign output scenario)
set(rooms scenario output campaign tune realtime report papers bench cli)

set(violations "")
file(GLOB_RECURSE files RELATIVE ${ROOT} ${ROOT}/include/robosmc/*.hpp ${ROOT}/src/*.cpp
     ${ROOT}/src/*.hpp ${ROOT}/app/*.hpp ${ROOT}/app/*.cpp ${ROOT}/capi/*.cpp ${ROOT}/capi/*.hpp)
foreach(file ${files})
  # what the file is: a library layer or an app room
  set(unit "")
  if(file MATCHES "^include/robosmc/([a-z_]+)/")
    set(unit ${CMAKE_MATCH_1})
  elseif(file MATCHES "^src/([a-z_]+)/")
    set(unit ${CMAKE_MATCH_1})
  endif()
  if(file MATCHES "^(include|src)/")
    if(unit STREQUAL "")
      continue()  # include/robosmc/version.hpp and the like
    endif()
    list(FIND library_layers ${unit} index)
    if(index LESS 0)
      list(APPEND violations "${file}: '${unit}' is not a library layer (${library_layers})")
      continue()
    endif()
    list(SUBLIST library_layers 0 ${index} allowed_layers)
    list(APPEND allowed_layers ${unit})
    set(allowed_rooms "")
  elseif(file MATCHES "^app/([a-z_]+)/")
    set(unit ${CMAKE_MATCH_1})
    if(NOT unit IN_LIST rooms)
      list(APPEND violations "${file}: '${unit}' is not an app room (${rooms})")
      continue()
    endif()
    set(allowed_layers ${library_layers})
    set(allowed_rooms ${room_${unit}} ${unit})
  elseif(file MATCHES "^capi/")
    set(unit capi)
    set(allowed_layers ${library_layers} c)  # and its own header, include/robosmc/c/
    set(allowed_rooms scenario)
  else()
    continue()
  endif()

  file(STRINGS ${ROOT}/${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"(robosmc|app)/")
  foreach(line ${includes})
    if(line MATCHES "\"robosmc/([a-z_]+)/")
      if(NOT CMAKE_MATCH_1 IN_LIST allowed_layers)
        list(APPEND violations "${file} (${unit}) includes robosmc/${CMAKE_MATCH_1}/")
      endif()
    elseif(unit STREQUAL "capi" AND line MATCHES "\"app/papers/registry\\.hpp\"")
      # the registry alone (robosmc_app_registry), not the reproductions
    elseif(line MATCHES "\"app/([a-z_]+)/")
      if(NOT CMAKE_MATCH_1 IN_LIST allowed_rooms)
        list(APPEND violations "${file} (${unit}) includes app/${CMAKE_MATCH_1}/")
      endif()
    elseif(line MATCHES "\"app/")
      list(APPEND violations "${file} (${unit}) includes a file of no room: ${line}")
    endif()
  endforeach()
endforeach()

list(LENGTH files checked)
if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "includes against the layer direction (cmake/check_layers.cmake):\n  ${text}")
endif()
message(STATUS "layers: ${checked} files, every include in the allowed direction")
