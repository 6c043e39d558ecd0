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
option(GYRO_FUZZ "Build the libFuzzer targets (clang; fuzz/)" OFF)
# SUNDIALS CVODE as a peer solver (cvode_adams, cvode_bdf).  AUTO: used if Debian's
# libsundials-dev is installed (found by its SUNDIALSConfig.cmake); ON: required; OFF: never.
set(GYRO_WITH_CVODE AUTO CACHE STRING "Build the SUNDIALS CVODE solvers: AUTO, ON or OFF")
set_property(CACHE GYRO_WITH_CVODE PROPERTY STRINGS AUTO ON OFF)
# MPI for `gyrobench sweep` over ranks (mpirun -np N): Debian's Open MPI (libopenmpi-dev,
# openmpi-bin).  AUTO: used if found; ON: required; OFF: never (a sweep under a launcher with
# several ranks is then refused).
set(GYRO_WITH_MPI AUTO CACHE STRING "Build the sweeps over MPI ranks: AUTO, ON or OFF")
set_property(CACHE GYRO_WITH_MPI PROPERTY STRINGS AUTO ON OFF)
# The Python module `gyrobench` (python/): pybind11 (Debian pybind11-dev) on Debian's Python 3
# (python3-dev), NumPy (python3-numpy) for its arrays, pytest (python3-pytest) for its tests.
# AUTO: built if all are found; ON: required; OFF: never.  Not under the sanitizers: a Python
# interpreter does not load their runtimes.
set(GYRO_WITH_PYTHON AUTO CACHE STRING "Build the Python module: AUTO, ON or OFF")
set_property(CACHE GYRO_WITH_PYTHON PROPERTY STRINGS AUTO ON OFF)

# Every dependency comes from Debian's packages (libeigen3-dev, libboost-dev, libgtest-dev,
# libbenchmark-dev); nothing is downloaded at build time.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)  # Debian nlohmann-json3-dev: the results schema in JSON
find_package(fmt 9 REQUIRED)               # Debian libfmt-dev: every number formatted to text
find_package(CLI11 2 REQUIRED)             # Debian libcli11-dev: the command line
find_package(tomlplusplus 3 REQUIRED)      # Debian libtomlplusplus-dev: case files
# Debian libgeographiclib-dev: GeographicLib, Merkin's second reference (cases/merkin).  Its
# Debian package ships no CMake config, so the header and the library are found directly.
find_path(GYRO_GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/Config.h)
find_library(GYRO_GEOGRAPHICLIB_LIBRARY GeographicLib)
if(NOT GYRO_GEOGRAPHICLIB_INCLUDE_DIR OR NOT GYRO_GEOGRAPHICLIB_LIBRARY)
  message(FATAL_ERROR "GeographicLib not found: apt-get install libgeographiclib-dev (scripts/install-deps.sh)")
endif()
file(STRINGS "${GYRO_GEOGRAPHICLIB_INCLUDE_DIR}/GeographicLib/Config.h" _gyro_geographiclib_version
     REGEX "GEOGRAPHICLIB_VERSION_STRING")
string(REGEX REPLACE ".*\"(.*)\".*" "\\1" GYRO_BUILD_GEOGRAPHICLIB "${_gyro_geographiclib_version}")
find_package(pugixml 1.11 REQUIRED)        # Debian libpugixml-dev: GPX tracks (tracks/)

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
  # Records are built with named fields (ClaimRecord{.claim = ..., .verdict = ...}): the fields
  # left out keep their defaults by design, which -Wextra's -Wmissing-field-initializers flags.
  add_compile_options(-Wno-missing-field-initializers)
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

# ode: the problem type every layer above shares (headers only).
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

# Optional dependencies, found here once: SUNDIALS CVODE (solvers/) and MPI (cli/).
if(NOT GYRO_WITH_CVODE STREQUAL "OFF")
  if(GYRO_WITH_CVODE STREQUAL "ON")
    find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense sunnonlinsolfixedpoint)
  else()
    find_package(SUNDIALS 6 QUIET COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense sunnonlinsolfixedpoint)
  endif()
endif()
if(NOT GYRO_WITH_MPI STREQUAL "OFF")
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only; not the deprecated C++ bindings
  if(GYRO_WITH_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS CXX)
  else()
    find_package(MPI QUIET COMPONENTS CXX)
  endif()
endif()
if(MPI_CXX_FOUND)
  find_program(GYRO_MPIEXEC NAMES mpiexec mpirun HINTS ${MPI_HOME} PATHS /usr/bin)
endif()
include(cmake/python.cmake)  # sets GYRO_PYTHON when the module is built
string(TOUPPER "${CMAKE_BUILD_TYPE}" GYRO_BUILD_TYPE_UPPER)

# The fuzz build (scripts/run-fuzz.sh, clang): every library the fuzz targets link is built with
# the fuzzer's coverage and the sanitizers, so that a fuzz target exercises the library's own
# code, not a copy of its sources.
if(GYRO_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
endif()

if(GYRO_BUILD_TESTS)
  enable_testing()  # before the layers: python/ adds its pytest suites
endif()

# The layers: one folder and one target each, each folder's CMakeLists.txt declaring what its
# target depends on, in the order they build on one another (docs/extending.md, Layout; the
# `layers` test checks the sources' includes against it).
add_subdirectory(solvers)   # gyro_solvers: the integrators                               -> ode
add_subdirectory(models)    # gyro_models: the papers' models and closed forms            -> ode
add_subdirectory(results)   # gyro_results: the results schema and its JSON               -> ode
add_subdirectory(report)    # gyro_report: the report from stored results                 -> results
add_subdirectory(verify)    # gyro_verify: cases as values, the rules, the reference solvers -> models, solvers, results
add_subdirectory(cases)     # gyro_cases_roitenberg, gyro_cases_merkin, gyro_cases (the registry) -> verify
add_subdirectory(tracks)    # gyro_tracks: voyage logs (NMEA 0183, GPX, CSV) as samples   -> results, ode
add_subdirectory(casefile)  # gyro_casefile: a user's instrument and voyage              -> cases_merkin, verify
add_subdirectory(sweeps)    # gyro_sweeps: sweeps, Monte Carlo, study, work-precision     -> casefile, cases
add_subdirectory(cli)       # gyro_cli and the gyrobench program: the command line       -> sweeps, report
if(GYRO_PYTHON)
  add_subdirectory(python)  # the Python module gyrobench                                  -> sweeps
endif()

# ---- installed and exported: find_package(gyrobench CONFIG) gives one target per layer (each
# folder's CMakeLists.txt names it): gyro::ode, gyro::solvers, gyro::models, gyro::results,
# gyro::report, gyro::verify, gyro::cases (with gyro::cases_roitenberg, gyro::cases_merkin),
# gyro::tracks, gyro::casefile (with gyro::casefile_reader), gyro::sweeps, gyro::cli (with gyro::cli_args; the command line, whose gyro::cli::run(argc, argv) a
# program of its own calls after registering its solvers: examples/own-solver) and gyro::bench
# (benchmarks/CMakeLists.txt).
set_target_properties(gyro_ode PROPERTIES EXPORT_NAME ode)
install(TARGETS gyro_ode gyro_solvers gyro_models gyro_results gyro_report gyro_verify gyro_cases_roitenberg
  gyro_cases_merkin gyro_cases gyro_tracks gyro_casefile_reader gyro_casefile gyro_sweeps gyro_cli_args gyro_cli gyrobench
  EXPORT gyrobenchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Only the public headers: those the layers share among themselves alone are listed in
# cmake/private-headers.txt and stay in the source tree (file by file: no empty folder either).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS cmake/private-headers.txt)
file(STRINGS cmake/private-headers.txt gyro_private_lines REGEX "^gyrobench/")
set(gyro_private_headers "")
foreach(line IN LISTS gyro_private_lines)
  string(REGEX REPLACE "[ \t]*#.*$" "" header "${line}")
  list(APPEND gyro_private_headers "${header}")
endforeach()
file(GLOB_RECURSE gyro_headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/include/gyrobench/*.hpp)
foreach(header IN LISTS gyro_headers)
  if(NOT header IN_LIST gyro_private_headers)
    get_filename_component(header_dir "${header}" DIRECTORY)
    install(FILES include/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${header_dir})
  endif()
endforeach()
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
install(FILES LICENSE NOTICE DESTINATION ${CMAKE_INSTALL_DOCDIR})
include(cmake/packaging.cmake)  # cpack -G DEB: gyrobench_<version>_<arch>.deb

if(GYRO_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# The rules' battery: built always (the main job's report shows its table), tested with the rest.
add_subdirectory(battery)

if(GYRO_FUZZ)
  add_subdirectory(fuzz)
endif()

if(GYRO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
