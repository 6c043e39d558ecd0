# The rules' battery (battery.hpp): integrators with known verdicts, built only on the public
# API a user's own solver sees (gyro_cli, i.e. the installed headers), and the program that
# runs them through the rules.
add_executable(gyro_battery main.cpp battery_table.cpp honest_fixed_step.cpp integrators.cpp odeint_steppers.cpp)
target_link_libraries(gyro_battery PRIVATE gyro_cli fmt::fmt)
# As in gyro_solvers: odeint's steppers copy their not yet sized scratch arrays (GCC 12 flags it).
target_compile_options(gyro_battery PRIVATE -Wno-uninitialized $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
# ARKODE's ERK tables, where SUNDIALS was found (the same Debian package as CVODE).
if(SUNDIALS_FOUND AND TARGET SUNDIALS::arkode)
  target_sources(gyro_battery PRIVATE arkode_erk.cpp arkode_dirk.cpp)
  target_link_libraries(gyro_battery PRIVATE SUNDIALS::arkode SUNDIALS::nvecserial)
  target_compile_definitions(gyro_battery PRIVATE GYRO_BATTERY_ARKODE=1)
endif()
if(GYRO_BUILD_TESTS)
  # Every verdict of the battery is the one the rules must give, on its five cases and on four
  # hours of a chartplotter log; its calibration lines, counted apart from the verdicts, must say
  # no honest configuration failed, in all and on the log.  The sanitizer builds run every
  # integrator on the five cases (50 s under AddressSanitizer) and leave the log (another 3.5
  # minutes there, 200 s in the plain build) to the plain build.
  set(battery_log --case-file ${PROJECT_SOURCE_DIR}/examples/cases/chartplotter-4h.toml)
  if(GYRO_SANITIZE OR GYRO_TSAN)
    set(battery_log)
  endif()
  add_test(NAME battery COMMAND gyro_battery table --threads 2 ${battery_log})
  set_tests_properties(
    battery PROPERTIES LABELS "unit;slow;battery" TIMEOUT 600 FAIL_REGULAR_EXPRESSION
                       "calibration: false failures: [1-9];calibration: beyond the five: [^:]*: [0-9]+ honest, [1-9]")
  # And on every other built-in case and example case file (the log is the test above's): about
  # three minutes on two cores, so not under the sanitizers, whose builds run the test above.
  if(NOT GYRO_SANITIZE AND NOT GYRO_TSAN)
    file(GLOB example_cases CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/cases/*.toml)
    list(FILTER example_cases EXCLUDE REGEX "chartplotter-4h\\.toml$")
    set(case_file_args)
    foreach(f IN LISTS example_cases)
      list(APPEND case_file_args --case-file ${f})
    endforeach()
    add_test(NAME battery.wide COMMAND gyro_battery table --threads 2 --case "*" ${case_file_args})
    set_tests_properties(
      battery.wide PROPERTIES LABELS "slow;battery" TIMEOUT 900 FAIL_REGULAR_EXPRESSION
                              "calibration: false failures: [1-9];calibration: beyond the five: [^:]*: [0-9]+ honest, [1-9]")
  endif()
endif()
