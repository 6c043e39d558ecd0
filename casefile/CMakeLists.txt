# A user's own instrument and voyage from a case file (gyrobench/casefile/case_file.hpp): the
# TOML keys, the track CSV, the random manoeuvres and the gyroframe's keys, read into a case.
add_library(gyro_casefile
  case_file.cpp
  spec.cpp
  input.cpp
  track.cpp
  random.cpp
  gyroframe.cpp
  gyroframe_spec.cpp)
# cases_merkin: a gyroframe case file runs Merkin's frame (gyrobench/cases/merkin/gyroframe_case.hpp).
target_link_libraries(gyro_casefile PUBLIC gyro_verify gyro_cases_merkin PRIVATE tomlplusplus::tomlplusplus)
set_target_properties(gyro_casefile PROPERTIES EXPORT_NAME casefile)
