// gyrobench's benchmark binary: the work-precision ladders of every built-in solver
// (work_precision_bench.cpp) and the baselines (bench_baselines.cpp, registered statically).
#include "gyrobench/benchmarks/work_precision_bench.hpp"

int main(int argc, char** argv) {
  gyro::bench::register_work_precision();
  return gyro::bench::run(argc, argv);
}
