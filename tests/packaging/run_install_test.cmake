# ctest driver: an installed robosmc works without its source tree. Installs the build into a
# temporary prefix, copies the prefix elsewhere (a moved install: nothing may point back into the
# build or the prefix it was installed to), and runs the copy's robosmc: `list` must name the
# copy's own scenarios folder, `run` a bundled scenario and `reproduce ferrara2015` must succeed
# and read their scenarios from the copy (its ensemble, the bundled campaign file, cut to 3 draws to
# keep the test short).
file(REMOVE_RECURSE ${WORK})
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test step failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
function(expect text pattern what)
  string(FIND "${text}" "${pattern}" at)
  if(at LESS 0)
    message(FATAL_ERROR "install test: ${what}: '${pattern}' not found in\n${text}")
  endif()
endfunction()

step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix)
step(${CMAKE_COMMAND} -E copy_directory ${WORK}/prefix ${WORK}/moved)
file(REMOVE_RECURSE ${WORK}/prefix)
# the C API, where the build has it: its header and shared library
if(EXISTS ${BUILD_DIR}/capi)
  file(GLOB_RECURSE c_library ${WORK}/moved/librobosmc_c.so)
  if(NOT c_library OR NOT EXISTS ${WORK}/moved/include/robosmc/c/robosmc.h)
    message(FATAL_ERROR "install test: the C API (include/robosmc/c/robosmc.h, librobosmc_c.so) is not installed")
  endif()
endif()
set(robosmc ${WORK}/moved/bin/robosmc)
set(data ${WORK}/moved/share/robosmc)

step(${robosmc} list)
expect("${out}" "scenarios (${data}/scenarios)" "robosmc list reads the install's scenarios")
expect("${out}" "ferrara2015/comau_table1_held_noise.yaml" "robosmc list lists the bundled scenarios")

step(${robosmc} run ${data}/scenarios/basics/planar2_pd_vs_computed_torque.yaml --out ${WORK}/run)
file(READ ${WORK}/run/scenario.yaml copy)
expect("${copy}" "${data}/scenarios/basics/planar2_pd_vs_computed_torque.yaml" "run's scenario copy")

step(${robosmc} reproduce ferrara2015 --out ${WORK}/reproduce --draws 3 --jobs 2)
expect("${out}" "Table III" "reproduce ferrara2015 prints Table III")
expect("${out}" "${data}/scenarios/campaigns/ferrara2015_table3_ensemble.yaml"
       "reproduce ferrara2015 runs the installed campaign file")
expect("${out}" "SSOSM < PD: holds in " "reproduce ferrara2015 states the claims over its ensemble")
file(GLOB_RECURSE copies ${WORK}/reproduce/*/scenario.yaml)
list(LENGTH copies n)
if(n EQUAL 0)
  message(FATAL_ERROR "install test: reproduce ferrara2015 wrote no output folder")
endif()
foreach(c ${copies})
  file(READ ${c} copy)
  expect("${copy}" "${data}/scenarios/ferrara2015/" "${c} names the installed scenario")
endforeach()
message(STATUS "installed robosmc, moved to ${WORK}/moved: list, run and reproduce ferrara2015 ok")
