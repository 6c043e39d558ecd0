// gyrobench's benchmark binary: the work-precision ladders of every built-in solver
// (work_precision_bench.cpp) on the study's cases and on the two recorded examples
// (examples/cases/zigzag-20-20.toml and turning-circle.toml, at their own output grids), and
// the baselines (bench_*.cpp, registered statically).
#include "gyrobench/benchmarks/work_precision_bench.hpp"
#include "gyrobench/casefile/case_file.hpp"

#include <cstdio>
#include <exception>
#include <memory>
#include <string>

int main(int argc, char** argv) {
  gyro::bench::register_work_precision();
  for (const char* name : {"zigzag-20-20", "turning-circle"}) {
    const std::string file = std::string(GYRO_SOURCE_DIR) + "/examples/cases/" + name + ".toml";
    try {
      const gyro::LoadedCase lc = gyro::load_case_file(file);
      gyro::bench::register_work_precision(name, std::shared_ptr<const gyro::CaseRun>(lc.c->build({})));
    } catch (const std::exception& e) {  // a binary moved away from its source tree
      std::fprintf(stderr, "gyro_benchmarks: wp/%s not registered: %s\n", name, e.what());
    }
  }
  return gyro::bench::run(argc, argv);
}
