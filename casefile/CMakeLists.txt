# A user's own instrument and voyage from a case file (gyrobench/casefile/case_file.hpp).
# The reading (gyro_casefile_reader): the TOML keys, the recorded track (gyro_tracks reads it), the random manoeuvres and the
# gyroframe's keys into a CaseFileSpec, no solver (what the fuzz targets exercise).
add_library(gyro_casefile_reader
  spec.cpp
  input.cpp
  track.cpp
  random.cpp
  gyroframe_spec.cpp)
target_link_libraries(gyro_casefile_reader PUBLIC gyro_models gyro_tracks gyro_results fmt::fmt PRIVATE tomlplusplus::tomlplusplus)
set_target_properties(gyro_casefile_reader PROPERTIES EXPORT_NAME casefile_reader)
# The spec as a case (gyro_casefile): Roitenberg's vertical with expm as its reference, or
# Merkin's gyroframe (gyrobench/cases/merkin/gyroframe_case.hpp).
add_library(gyro_casefile
  case_file.cpp
  gyroframe.cpp)
target_link_libraries(gyro_casefile PUBLIC gyro_casefile_reader gyro_verify gyro_cases_merkin
                      PRIVATE tomlplusplus::tomlplusplus)
set_target_properties(gyro_casefile PROPERTIES EXPORT_NAME casefile)
