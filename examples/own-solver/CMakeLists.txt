# Your own integrator against the whole suite: a separate project that finds an installed
# gyrobench, registers Tsitouras' 5(4) pair (tsit5.cpp, written here, not in the library) and
# builds gyrobench's command line with it.  Then `gyrobench-tsit5 verify --solver tsit5` runs
# every case with the rules every built-in solver meets, and `report` shows it like one.
#
#   cmake --install build --prefix /opt/gyrobench                 # in gyrobench's tree
#   cmake -S examples/own-solver -B own -DCMAKE_PREFIX_PATH=/opt/gyrobench
#   cmake --build own && own/gyrobench-tsit5 verify --solver tsit5
#   own/gyrobench-tsit5-bench --benchmark_filter=^wp/ --benchmark_out=wp.json   # its wp/ rows
cmake_minimum_required(VERSION 3.25)
project(gyrobench_own_solver LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_package(gyrobench CONFIG REQUIRED)
add_executable(gyrobench-tsit5 main.cpp tsit5.cpp)
target_link_libraries(gyrobench-tsit5 PRIVATE gyro::cli)
target_compile_options(gyrobench-tsit5 PRIVATE -Wall -Wextra)
# Its work-precision rows, if gyrobench was installed with its benchmarks (gyro::bench).
if(TARGET gyro::bench)
  add_executable(gyrobench-tsit5-bench bench_main.cpp tsit5.cpp)
  target_link_libraries(gyrobench-tsit5-bench PRIVATE gyro::bench)
  target_compile_options(gyrobench-tsit5-bench PRIVATE -Wall -Wextra)
endif()
