# The work-precision benchmarks as a library (gyro::bench, installed: a program with its own
# solvers times them beside the built-in ones), and gyrobench's benchmark binary on top.
add_library(gyro_bench work_precision_bench.cpp bench_run.cpp)
target_link_libraries(gyro_bench PUBLIC gyro_sweeps benchmark::benchmark Threads::Threads)
set_target_properties(gyro_bench PROPERTIES EXPORT_NAME bench)
# The build, for the JSON context (bench_run.cpp).
target_compile_definitions(gyro_bench PRIVATE
  GYRO_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  GYRO_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${GYRO_BUILD_TYPE_UPPER}}")
install(TARGETS gyro_bench EXPORT gyrobenchTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_executable(gyro_benchmarks bench_main.cpp bench_baselines.cpp bench_track.cpp bench_monte_carlo.cpp bench_logs.cpp
  bench_recorded.cpp bench_sweep_command.cpp expm_limit.cpp)
# The recorded examples' case files (bench_recorded.cpp) are read from the source tree; the sweep's
# efficiency (bench_sweep_command.cpp) is the program's, run as a user runs it.
target_compile_definitions(gyro_benchmarks PRIVATE GYRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GYRO_PROGRAM="$<TARGET_FILE:gyrobench>")
add_dependencies(gyro_benchmarks gyrobench)
target_link_libraries(gyro_benchmarks PRIVATE gyro_bench)
