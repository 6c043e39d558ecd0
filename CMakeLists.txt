cmake_minimum_required(VERSION 3.25)
project(gyrobench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GYRO_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(GYRO_TSAN "Build with -fsanitize=thread (the threaded sweeps and the report's signal thread)" OFF)
option(GYRO_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GYRO_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(GYRO_FUZZ "Build the libFuzzer targets (clang; verification/fuzz)" OFF)
# SUNDIALS CVODE as a peer solver (cvode_adams, cvode_bdf).  AUTO: used if Debian's
# libsundials-dev is installed (found by its SUNDIALSConfig.cmake); ON: required; OFF: never.
set(GYRO_WITH_CVODE AUTO CACHE STRING "Build the SUNDIALS CVODE solvers: AUTO, ON or OFF")
set_property(CACHE GYRO_WITH_CVODE PROPERTY STRINGS AUTO ON OFF)
# MPI for `gyrobench sweep` over ranks (mpirun -np N): Debian's Open MPI (libopenmpi-dev,
# openmpi-bin).  AUTO: used if found; ON: required; OFF: never (a sweep under a launcher with
# several ranks is then refused).
set(GYRO_WITH_MPI AUTO CACHE STRING "Build the sweeps over MPI ranks: AUTO, ON or OFF")
set_property(CACHE GYRO_WITH_MPI PROPERTY STRINGS AUTO ON OFF)

# Every dependency comes from Debian's packages (libeigen3-dev, libboost-dev, libgtest-dev,
# libbenchmark-dev); nothing is downloaded at build time.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)  # Debian nlohmann-json3-dev: the results schema in JSON
find_package(fmt 9 REQUIRED)               # Debian libfmt-dev: every number formatted to text
find_package(CLI11 2 REQUIRED)             # Debian libcli11-dev: the command line
find_package(tomlplusplus 3 REQUIRED)      # Debian libtomlplusplus-dev: case files

# Warnings for gyrobench's own build only: nothing leaks into a project that adds this one.
# GYRO_WERROR (CI) makes them errors.
option(GYRO_WERROR "Treat compiler warnings as errors (CI builds with it)" OFF)
if(PROJECT_IS_TOP_LEVEL)
  add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wshadow -Wconversion -Wpedantic -Wold-style-cast
                      -Wnon-virtual-dtor -Woverloaded-virtual)
  # GCC 12 at -O2/-O3 reports a -Wrestrict overlap of 2^63 bytes inside std::string's
  # operator+(const char*, std::string&&) (libstdc++'s char_traits::copy, inlined) that cannot
  # happen: a false positive known across projects built with GCC 12 in C++20; clang, built in
  # CI beside it with every other warning, does not report it.  Only for GCC 12.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-restrict)
  endif()
  # clang's -Wconversion also turns on -Wsign-conversion, which GCC's C++ -Wconversion leaves
  # out; the same set of warnings under both compilers.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-Wno-sign-conversion)
  endif()
  # Under -fsanitize=address,undefined GCC 12 reports "may be used uninitialized" inside
  # libstdc++'s <regex> (the std::function of its automaton's states, which are initialized):
  # the instrumentation hides the initialization from the warning's flow analysis.  The
  # uninstrumented GCC build, which checks the same code, keeps the warning.
  if(GYRO_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  if(GYRO_WERROR)
    add_compile_options(-Werror)
  endif()
endif()
include(GNUInstallDirs)

# The layers, one way: ode (the problem type) <- reference (the papers' models and closed forms)
# and ode <- solvers (the integrators); verification uses all three; the CLI sits on top.
add_library(gyro_ode INTERFACE)
# Public headers live under include/gyrobench/<layer>/ and are included as "gyrobench/<layer>/x.hpp",
# in the build tree and from an install alike; a header private to one layer stays beside its
# sources and is included by its bare name.
target_include_directories(gyro_ode INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gyro_ode INTERFACE Eigen3::Eigen)
if(GYRO_SANITIZE)
  # On the interface: every target of the project, and a program built against an installed
  # sanitizer build, is instrumented and links the runtime.
  target_compile_options(gyro_ode INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(gyro_ode INTERFACE -fsanitize=address,undefined)
endif()
if(GYRO_TSAN)
  if(GYRO_SANITIZE)
    message(FATAL_ERROR "GYRO_TSAN and GYRO_SANITIZE cannot be combined (ThreadSanitizer excludes AddressSanitizer)")
  endif()
  target_compile_options(gyro_ode INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(gyro_ode INTERFACE -fsanitize=thread)
endif()

add_library(gyro_solvers
  solvers/solvers.cpp
  solvers/builtin_solvers.cpp
  solvers/solve_fixed_step.cpp
  solvers/solve_runge_kutta.cpp
  solvers/solve_bulirsch_stoer.cpp
  solvers/solve_rosenbrock.cpp
  solvers/solve_expm.cpp)
# Boost 1.74 uBLAS (used by odeint rosenbrock4) calls std::allocator::construct, removed in C++20.
target_link_libraries(gyro_solvers PUBLIC gyro_ode Boost::headers)
set_source_files_properties(solvers/solve_rosenbrock.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
# odeint steppers copy their (not yet sized) scratch arrays when a controller is built from a
# temporary stepper; GCC 12 flags that copy although the arrays are written before use.
target_compile_options(gyro_solvers PRIVATE -Wno-uninitialized
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

if(NOT GYRO_WITH_CVODE STREQUAL "OFF")
  if(GYRO_WITH_CVODE STREQUAL "ON")
    find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense sunnonlinsolfixedpoint)
  else()
    find_package(SUNDIALS 6 QUIET COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense sunnonlinsolfixedpoint)
  endif()
endif()
if(SUNDIALS_FOUND)
  message(STATUS "gyrobench: SUNDIALS ${SUNDIALS_VERSION} found, building cvode_adams and cvode_bdf")
  target_sources(gyro_solvers PRIVATE solvers/solve_cvode.cpp)
  target_compile_definitions(gyro_solvers PUBLIC GYRO_HAVE_CVODE=1)
  target_link_libraries(gyro_solvers PUBLIC SUNDIALS::cvode SUNDIALS::nvecserial
    SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense SUNDIALS::sunnonlinsolfixedpoint)
else()
  message(STATUS "gyrobench: SUNDIALS CVODE not used (GYRO_WITH_CVODE=${GYRO_WITH_CVODE}); install libsundials-dev for cvode_adams and cvode_bdf")
endif()

add_library(gyro_reference
  reference/manoeuvre.cpp
  reference/vertical_model.cpp
  reference/roitenberg_closed_forms.cpp
  reference/roitenberg_asymptotics.cpp
  reference/full_model.cpp
  reference/ballistic.cpp
  reference/worst_case_manoeuvre.cpp
  reference/roitenberg_table1.cpp
  reference/geographic_model.cpp
  reference/ellipsoid.cpp
  reference/gyroframe.cpp)
target_link_libraries(gyro_reference PUBLIC gyro_ode PRIVATE Boost::headers)  # Boost.Math: brent_min

# The results schema (records and their JSON): what verification stores and the report reads.
add_library(gyro_results results/json.cpp results/google_benchmark.cpp)
# Public: results/json.hpp declares its functions on nlohmann::ordered_json (json_fwd.hpp).
target_link_libraries(gyro_results PUBLIC gyro_ode nlohmann_json::nlohmann_json)

# The report: stored results in, a report folder out (no solver, no model: results only).
add_library(gyro_report
  report/report.cpp
  report/battery_section.cpp
  report/bench_section.cpp
  report/document.cpp
  report/gnuplot.cpp
  report/spawn.cpp
  report/report_files.cpp
  report/study_report.cpp
  report/sweep_report.cpp)
target_link_libraries(gyro_report PUBLIC gyro_results PRIVATE fmt::fmt)

add_library(gyro_verification
  verification/case.cpp
  verification/case_registry.cpp
  verification/case_file.cpp
  verification/case_file_spec.cpp
  verification/case_file_input.cpp
  verification/case_file_track.cpp
  verification/case_file_random.cpp
  verification/case_file_gyroframe.cpp
  verification/case_file_gyroframe_spec.cpp
  verification/study.cpp
  verification/monte_carlo.cpp
  verification/sweep.cpp
  verification/sweep_folder.cpp
  verification/design_sweep.cpp
  verification/cases_roitenberg_exact.cpp
  verification/claims_roitenberg_exact.cpp
  verification/cases_roitenberg_asymptotic.cpp
  verification/cases_roitenberg_schuler.cpp
  verification/cases_roitenberg_short_manoeuvres.cpp
  verification/cases_roitenberg_nutation.cpp
  verification/cases_roitenberg_ballistic.cpp
  verification/ballistic_claims.cpp
  verification/cases_roitenberg_short_period.cpp
  verification/ballistic_case.cpp
  verification/cases_merkin.cpp
  verification/merkin_tracks.cpp
  verification/cases_merkin_gyroframe.cpp
  verification/cases_merkin_ishlinsky.cpp
  verification/metrics.cpp
  verification/verify.cpp
  verification/verify_order.cpp
  verification/unmeasured_claims.cpp
  verification/verify_run.cpp
  verification/work_precision.cpp
  verification/reference_solvers.cpp)
target_link_libraries(gyro_verification PUBLIC gyro_results gyro_reference gyro_solvers fmt::fmt
                      PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)  # fmt: problem_case.hpp formats its messages

# The command line as a library (every command but main), so that tests and fuzz targets link
# its parsers and readers.
add_library(gyro_cli
  cli/run.cpp
  cli/args.cpp
  cli/cmd_list.cpp
  cli/cmd_run.cpp
  cli/cmd_verify.cpp
  cli/cmd_report.cpp
  cli/cmd_ballistic.cpp
  cli/cmd_sweep.cpp
  cli/sweep_comm.cpp
  cli/cmd_study.cpp
  cli/environment.cpp
  cli/output.cpp)
target_link_libraries(gyro_cli PUBLIC gyro_verification gyro_report Threads::Threads PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
if(NOT GYRO_WITH_MPI STREQUAL "OFF")
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only; not the deprecated C++ bindings
  if(GYRO_WITH_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS CXX)
  else()
    find_package(MPI QUIET COMPONENTS CXX)
  endif()
endif()
if(MPI_CXX_FOUND)
  message(STATUS "gyrobench: MPI ${MPI_CXX_VERSION} found, sweeps run over ranks under mpirun")
  target_compile_definitions(gyro_cli PRIVATE GYRO_HAVE_MPI=1)
  target_link_libraries(gyro_cli PRIVATE MPI::MPI_CXX)
  find_program(GYRO_MPIEXEC NAMES mpiexec mpirun HINTS ${MPI_HOME} PATHS /usr/bin)
else()
  message(STATUS "gyrobench: MPI not used (GYRO_WITH_MPI=${GYRO_WITH_MPI}); install libopenmpi-dev for sweeps over ranks")
endif()
add_executable(gyrobench cli/main.cpp)
target_link_libraries(gyrobench PRIVATE gyro_cli)
# What the results' environment says about this build: the configuration (configure_file) and
# the commit (cmake/commit_info.cmake, run at every build; it rewrites its header only when the
# commit or the tree's state changes).
string(TOUPPER "${CMAKE_BUILD_TYPE}" GYRO_BUILD_TYPE_UPPER)
set(GYRO_BUILD_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${GYRO_BUILD_TYPE_UPPER}}")
set(GYRO_BUILD_SUNDIALS "${SUNDIALS_VERSION}")
configure_file(cmake/build_config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/gyrobench_build_config.hpp @ONLY)
add_custom_target(gyro_commit_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DIN=${CMAKE_CURRENT_SOURCE_DIR}/cmake/commit_info.hpp.in
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/gyrobench_commit.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/commit_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/gyrobench_commit.hpp
  COMMENT "gyrobench: recording the source commit")
add_dependencies(gyro_cli gyro_commit_info)
target_include_directories(gyro_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# ---- installed and exported: find_package(gyrobench CONFIG) gives gyro::ode, gyro::solvers,
# gyro::models, gyro::results, gyro::report, gyro::verify, gyro::bench (benchmarks/CMakeLists.txt) and gyro::cli (the command line, whose gyro::cli::run(argc, argv) a
# program of its own calls after registering its solvers: examples/own-solver).
set_target_properties(gyro_ode PROPERTIES EXPORT_NAME ode)
set_target_properties(gyro_solvers PROPERTIES EXPORT_NAME solvers)
set_target_properties(gyro_reference PROPERTIES EXPORT_NAME models)
set_target_properties(gyro_results PROPERTIES EXPORT_NAME results)
set_target_properties(gyro_report PROPERTIES EXPORT_NAME report)
set_target_properties(gyro_verification PROPERTIES EXPORT_NAME verify)
set_target_properties(gyro_cli PROPERTIES EXPORT_NAME cli)
install(TARGETS gyro_ode gyro_solvers gyro_reference gyro_results gyro_report gyro_verification gyro_cli gyrobench
  EXPORT gyrobenchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/gyrobench DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gyrobenchTargets NAMESPACE gyro:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gyrobench)
include(CMakePackageConfigHelpers)
set(GYRO_CONFIG_WITH_CVODE ${SUNDIALS_FOUND})
set(GYRO_CONFIG_WITH_BENCH ${GYRO_BUILD_BENCHMARKS})
set(GYRO_CONFIG_WITH_MPI ${MPI_CXX_FOUND})
configure_package_config_file(cmake/gyrobenchConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/gyrobenchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gyrobench)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gyrobenchConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gyrobenchConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/gyrobenchConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gyrobench)

if(GYRO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(verification/tests)
endif()

# The rules' battery: built always (the main job's report shows its table), tested with the rest.
add_subdirectory(battery)

if(GYRO_FUZZ)
  add_subdirectory(verification/fuzz)
endif()

if(GYRO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
