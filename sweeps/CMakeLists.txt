# Many runs of the cases (gyrobench/sweeps/): the sweep folders and their shards, the design
# sweep of a case file's instrument, the Monte Carlo over manoeuvres, the study of one case file
# and the work-precision ladders.
add_library(gyro_sweeps
  sweep.cpp
  sweep_folder.cpp
  design_sweep.cpp
  monte_carlo.cpp
  study.cpp
  study_track.cpp
  work_precision.cpp
  timing.cpp)
target_link_libraries(gyro_sweeps PUBLIC gyro_casefile gyro_cases)
set_target_properties(gyro_sweeps PROPERTIES EXPORT_NAME sweeps)
