// The work-precision benchmarks as a library (gyro::bench), so that a program with solvers of
// its own times them beside the built-in ones: register the solvers, then
//     gyro::bench::register_work_precision();
//     return gyro::bench::run(argc, argv);
// (examples/own-solver/bench_main.cpp).  The rows are named wp/<case>/<solver>/<rung> and read
// by `gyrobench report --bench FILE`.
#pragma once

#include "gyrobench/verify/case.hpp"

#include <memory>
#include <string>

namespace gyro::bench {

// Registers wp/<case>/<solver>/<rung> for every case of the work-precision study, every solver
// registered so far and every rung of its ladder.  Call once, after the program's own
// register_solver() calls.
void register_work_precision();
// The same for one case of the program's own (a case file's, say) as `id`, at its own output
// times: its error at every output, against the exact propagator on the case's complex form
// where it has one, else against its reference.
void register_work_precision(const std::string& id, std::shared_ptr<const CaseRun> run);

// Google Benchmark's main, with the build recorded in the JSON context (gyro_build_type,
// gyro_cxx_flags, gyro_compiler, gyro_boost, gyro_eigen, gyro_sundials).  Returns the exit code
// (2 for an unrecognised argument).
int run(int argc, char** argv);

}  // namespace gyro::bench
