# The Python module `gyrobench` (pybind11): the cases, their references, the runs and the rules,
# over the public API (docs/python.md).  Built into build/python (PYTHONPATH=build/python) beside
# its stub gyrobench.pyi; `cmake --install` puts both where the install prefix's Python reads them.
# NO_EXTRAS: no link-time optimisation (its serial LTRANS note is a warning the build must not print)
# and no stripping.
pybind11_add_module(gyro_python NO_EXTRAS module.cpp convert.cpp py_case.cpp py_solver.cpp)
target_link_libraries(gyro_python PRIVATE gyro_sweeps fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(gyro_python PRIVATE GYRO_VERSION="${PROJECT_VERSION}")  # gyrobench.__version__
set_target_properties(gyro_python PROPERTIES OUTPUT_NAME gyrobench LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
configure_file(gyrobench.pyi ${PROJECT_BINARY_DIR}/python/gyrobench.pyi COPYONLY)

# Where the interpreter looks under the prefix the install is made to (decided when installing,
# so that `cmake --install --prefix` and the .deb, made with prefix /usr, each put the module
# where that prefix's Python reads it): under the interpreter's own prefix, its site directory
# (Debian's /usr/lib/python3/dist-packages); under another, lib/python3.X/dist-packages (Debian's
# interpreters read /usr/local/lib/python3.X/dist-packages) or site-packages (others).
# GYRO_PYTHON_INSTALL_DIR set (relative: under the prefix) overrides it.
if(Python3_SITEARCH MATCHES "dist-packages")
  set(_gyro_site dist-packages)
else()
  set(_gyro_site site-packages)
endif()
set(GYRO_PYTHON_INSTALL_DIR "" CACHE STRING
    "Where cmake --install puts the Python module (relative: under the install prefix; empty: where that prefix's Python reads it)")
if(GYRO_PYTHON_INSTALL_DIR)
  set(_gyro_py_dest "${GYRO_PYTHON_INSTALL_DIR}")
else()
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sys; print(sys.base_prefix)"
                  OUTPUT_VARIABLE _gyro_py_prefix OUTPUT_STRIP_TRAILING_WHITESPACE)
  file(RELATIVE_PATH _gyro_own_site "${_gyro_py_prefix}" "${Python3_SITEARCH}")
  install(CODE "
    if(CMAKE_INSTALL_PREFIX STREQUAL \"${_gyro_py_prefix}\")
      set(GYRO_PY_DEST \"${_gyro_own_site}\")
    else()
      set(GYRO_PY_DEST \"lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${_gyro_site}\")
    endif()")
  set(_gyro_py_dest "\${GYRO_PY_DEST}")
endif()
install(TARGETS gyro_python LIBRARY DESTINATION ${_gyro_py_dest})
install(FILES gyrobench.pyi DESTINATION ${_gyro_py_dest})

# The pytest suites, one ctest test each (label python).  No cache or bytecode is written into
# the source tree.
if(GYRO_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _gyro_pytest ERROR_QUIET)
  if(NOT _gyro_pytest EQUAL 0)
    message(FATAL_ERROR "gyrobench: the Python module's tests need pytest for ${Python3_EXECUTABLE} "
                        "(apt-get install python3-pytest), or GYRO_WITH_PYTHON=OFF")
  endif()
  set(_gyro_suites cases run verify_solver errors threads signals numbers)
  # SciPy scored under the rules (benchmarks/python/score_scipy.py): tested where SciPy is.
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import scipy" RESULT_VARIABLE _gyro_scipy ERROR_QUIET)
  if(_gyro_scipy EQUAL 0)
    list(APPEND _gyro_suites score_scipy)
  else()
    message(STATUS "gyrobench: no SciPy for ${Python3_EXECUTABLE} (apt-get install python3-scipy): python.score_scipy is not built")
  endif()
  add_test(NAME python.install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_test.sh ${PROJECT_BINARY_DIR}
           ${Python3_EXECUTABLE} ${Python3_SITEARCH})
  set_tests_properties(python.install PROPERTIES LABELS "python;install")
  add_test(NAME python.wheel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/wheel_test.sh ${PROJECT_BINARY_DIR}
           ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:gyrobench>)
  set_tests_properties(python.wheel PROPERTIES LABELS "python;install")
  foreach(suite ${_gyro_suites})
    add_test(NAME python.${suite}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${suite}.py)
    set_tests_properties(python.${suite} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;GYRO_BIN=$<TARGET_FILE:gyrobench>;GYRO_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

# build/gyrobench-python: the interpreter the module was built for, with the module on its path
# (the main command runs benchmarks/python/ with it; `build/gyrobench-python` alone is a prompt).
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/gyrobench-python CONTENT
"#!/bin/sh
# The Python the gyrobench module was built for, with build/python on its path.
PYTHONPATH=\"${PROJECT_BINARY_DIR}/python\${PYTHONPATH:+:\$PYTHONPATH}\" exec \"${Python3_EXECUTABLE}\" \"\$@\"
" @ONLY)
file(CHMOD ${PROJECT_BINARY_DIR}/gyrobench-python PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
     GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
