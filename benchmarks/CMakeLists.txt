add_executable(gyro_benchmarks bench_solve.cpp bench_baselines.cpp)
target_link_libraries(gyro_benchmarks PRIVATE gyro_verification benchmark::benchmark Threads::Threads)
