// Google Benchmark's main, plus the build in the JSON context (build type, compiler and flags,
// library versions), so that a result file says what produced it.
#include "gyrobench/benchmarks/work_precision_bench.hpp"

#include <benchmark/benchmark.h>
#include <Eigen/Core>
#include <boost/version.hpp>

#ifdef GYRO_HAVE_CVODE
#include <sundials/sundials_config.h>
#endif

#include <string>

int gyro::bench::run(int argc, char** argv) {
  benchmark::AddCustomContext("gyro_build_type", GYRO_BUILD_TYPE);
  benchmark::AddCustomContext("gyro_cxx_flags", GYRO_CXX_FLAGS);
  benchmark::AddCustomContext("gyro_compiler", "g++ " __VERSION__);
  benchmark::AddCustomContext("gyro_boost", BOOST_LIB_VERSION);
  benchmark::AddCustomContext("gyro_eigen", std::to_string(EIGEN_WORLD_VERSION) + "." +
                                                std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                                std::to_string(EIGEN_MINOR_VERSION));
#ifdef GYRO_HAVE_CVODE
  benchmark::AddCustomContext("gyro_sundials", SUNDIALS_VERSION);
#else
  benchmark::AddCustomContext("gyro_sundials", "not built");
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
