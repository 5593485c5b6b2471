# The robosmc Python package (ROBOSMC_PYTHON, docs/python.md): the extension module robosmc._core
# (pybind11, python/src/) over the library and the app's scenario, registry and campaign rooms,
# plus the pure-Python files of python/robosmc/. In the build tree the package is
# <build>/python/robosmc (PYTHONPATH=<build>/python); `cmake --install` puts it into the
# interpreter's site-packages under the install prefix.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's interpreter: numpy, pytest and matplotlib are its packages (a pyenv python3 first on
  # PATH has none of them)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

# the interpreter's site-packages relative to a prefix: lib/python3.11/dist-packages on Debian
# (which /usr/bin/python3 reads under /usr/local, CMake's default prefix)
execute_process(COMMAND ${Python3_EXECUTABLE} -c [=[
import os, sysconfig
p = sysconfig.get_path('platlib')
for base in ('/usr/local', sysconfig.get_config_var('prefix')):
    if p.startswith(base + '/'):
        print(os.path.relpath(p, base)); break
else:
    print(os.path.relpath(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '/', 'base': '/'}), '/'))
]=] OUTPUT_VARIABLE site_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE site_rc)
if(NOT site_rc EQUAL 0 OR site_dir STREQUAL "")
  message(FATAL_ERROR "robosmc: could not ask ${Python3_EXECUTABLE} for its site-packages")
endif()
set(ROBOSMC_PYTHON_INSTALL_DIR ${site_dir} CACHE STRING
    "Where cmake --install puts the robosmc package, relative to the install prefix")

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/robosmc)
# NO_EXTRAS: no LTO and no strip (a link of minutes on two cores otherwise)
pybind11_add_module(robosmc_python MODULE NO_EXTRAS
  src/module.cpp src/convert.cpp src/controllers.cpp src/estimators.cpp src/simulation.cpp)
set_target_properties(robosmc_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(robosmc_python PRIVATE robosmc::robosmc robosmc_app_registry
                      robosmc_app_tune robosmc_app_campaign robosmc_app_scenario mujoco::mujoco robosmc_warnings)
target_include_directories(robosmc_python PRIVATE ${PROJECT_SOURCE_DIR})

# the pure-Python files, copied next to the module at build time
file(GLOB python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robosmc/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/robosmc/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/robosmc/py.typed)
set(copied)
foreach(f ${python_files})
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${package_dir}/${n} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${package_dir}/${n}
                     DEPENDS ${f} COMMENT "robosmc python: ${n}")
  list(APPEND copied ${package_dir}/${n})
endforeach()
add_custom_target(robosmc_python_files ALL DEPENDS ${copied})
add_dependencies(robosmc_python robosmc_python_files)

install(TARGETS robosmc_python LIBRARY DESTINATION ${ROBOSMC_PYTHON_INSTALL_DIR}/robosmc)
install(FILES ${python_files} DESTINATION ${ROBOSMC_PYTHON_INSTALL_DIR}/robosmc)

# the pytest suite (tests/python/) and the examples (examples/python/), one ctest case per file,
# label `python`
if(ROBOSMC_BUILD_TESTS)
  file(GLOB pytest_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
  foreach(f ${pytest_files})
    get_filename_component(n ${f} NAME_WE)
    add_test(NAME python.${n}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${f})
    set_tests_properties(python.${n} PROPERTIES LABELS python TIMEOUT 300 ENVIRONMENT
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};ROBOSMC_BUILD_DIR=${PROJECT_BINARY_DIR};ROBOSMC_CLI=$<TARGET_FILE:robosmc_cli>;ROBOSMC_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
