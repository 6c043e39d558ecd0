add_executable(gyro_benchmarks bench_main.cpp bench_solve.cpp bench_baselines.cpp)
target_link_libraries(gyro_benchmarks PRIVATE gyro_verification benchmark::benchmark Threads::Threads)
# The build, for the JSON context (bench_main.cpp).
target_compile_definitions(gyro_benchmarks PRIVATE
  GYRO_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  GYRO_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${GYRO_BUILD_TYPE_UPPER}}")
