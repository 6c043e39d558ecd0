# The papers' cases and claims, one target a paper, and the registry that lists them.
# Roitenberg (1943): gyrobench/cases/roitenberg.hpp declares its families.
add_library(gyro_cases_roitenberg
  roitenberg/exact.cpp
  roitenberg/exact_claims.cpp
  roitenberg/asymptotic.cpp
  roitenberg/schuler.cpp
  roitenberg/schuler_forms.cpp
  roitenberg/short_manoeuvres.cpp
  roitenberg/fast_circulation.cpp
  roitenberg/fast_circulation_reversal.cpp
  roitenberg/nutation.cpp
  roitenberg/derivation.cpp
  roitenberg/one_gyro.cpp
  roitenberg/ballistic/ballistic.cpp
  roitenberg/ballistic/ballistic_case.cpp
  roitenberg/ballistic/ballistic_claims.cpp
  roitenberg/ballistic/section7_example.cpp
  roitenberg/ballistic/section8_claims.cpp
  roitenberg/ballistic/short_period.cpp)
target_link_libraries(gyro_cases_roitenberg PUBLIC gyro_verify)
# §7-§9's ballistic deviations are their own folder (roitenberg/ballistic/); they reach the
# family's shared header as "cases/roitenberg/case_common.hpp", from the source root.
target_include_directories(gyro_cases_roitenberg PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(gyro_cases_roitenberg PROPERTIES EXPORT_NAME cases_roitenberg)
# Merkin (1963): gyrobench/cases/merkin.hpp.
add_library(gyro_cases_merkin
  merkin/kinematics.cpp
  merkin/gravity.cpp
  merkin/tracks.cpp
  merkin/gyroframe.cpp
  merkin/ishlinsky.cpp
  merkin/geographiclib_reference.cpp)
target_link_libraries(gyro_cases_merkin PUBLIC gyro_verify)
# GeographicLib, Merkin's second reference (found in the top-level CMakeLists.txt).
target_include_directories(gyro_cases_merkin SYSTEM PRIVATE ${GYRO_GEOGRAPHICLIB_INCLUDE_DIR})
target_link_libraries(gyro_cases_merkin PRIVATE ${GYRO_GEOGRAPHICLIB_LIBRARY})
set_target_properties(gyro_cases_merkin PROPERTIES EXPORT_NAME cases_merkin)
# The registry: both papers' cases in `gyrobench list` order, then a program's own; and the
# papers' numbered equations with their account.
# The papers' numbered equations and cross-references, two data files (scripts/scan-equations.py
# and scripts/scan-references.py check them against the papers' text), compiled in as text: a
# change to either reconfigures.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cross_references.tsv)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/cross_references.tsv GYRO_CROSS_REFERENCES)
configure_file(cross_references_table.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/cross_references_table.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/equations.tsv)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/equations.tsv GYRO_EQUATIONS)
configure_file(equations_table.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/equations_table.cpp @ONLY)
add_library(gyro_cases registry.cpp equations.cpp cross_references.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/cross_references_table.cpp ${CMAKE_CURRENT_BINARY_DIR}/equations_table.cpp)
target_link_libraries(gyro_cases PUBLIC gyro_cases_roitenberg gyro_cases_merkin)
set_target_properties(gyro_cases PROPERTIES EXPORT_NAME cases)
