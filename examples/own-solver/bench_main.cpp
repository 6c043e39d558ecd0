// gyrobench's work-precision benchmarks with one more solver: register it, then the wp/ rows of
// every registered solver (`gyrobench-tsit5 report --bench FILE` shows them beside the others).
#include "tsit5.hpp"

#include <gyrobench/benchmarks/work_precision_bench.hpp>
#include <gyrobench/solvers/solvers.hpp>

int main(int argc, char** argv) {
  gyro::register_solver(own::make_tsit5_solver());
  gyro::bench::register_work_precision();
  return gyro::bench::run(argc, argv);
}
