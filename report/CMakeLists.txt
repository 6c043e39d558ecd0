# The report: stored results in, a report folder out (no solver, no model: results only).
add_library(gyro_report
  report.cpp
  csv_files.cpp
  battery_section.cpp
  scores_section.cpp
  bench_section.cpp
  document.cpp
  equations_section.cpp
  gnuplot.cpp
  spawn.cpp
  report_files.cpp
  study_report.cpp
  sweep_report.cpp)
target_link_libraries(gyro_report PUBLIC gyro_results PRIVATE fmt::fmt)
set_target_properties(gyro_report PROPERTIES EXPORT_NAME report)
