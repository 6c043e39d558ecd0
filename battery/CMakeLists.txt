# The rules' battery (battery.hpp): integrators with known verdicts, built only on the public
# API a user's own solver sees (gyro_cli, i.e. the installed headers), and the program that
# runs them through the rules.
add_executable(gyro_battery main.cpp battery_table.cpp honest_fixed_step.cpp integrators.cpp)
target_link_libraries(gyro_battery PRIVATE gyro_cli fmt::fmt)
# As in gyro_solvers: odeint's steppers copy their not yet sized scratch arrays (GCC 12 flags it).
target_compile_options(gyro_battery PRIVATE -Wno-uninitialized $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
if(GYRO_BUILD_TESTS)
  # Every verdict of the battery is the one the rules must give (well under a minute).
  add_test(NAME battery COMMAND gyro_battery table --threads 2)
  set_tests_properties(battery PROPERTIES LABELS unit)
endif()
