// The benchmarks' work–precision data in the report: Google Benchmark's JSON of the wp/
// benchmarks (benchmarks/bench_solve.cpp) read back, turned into error-against-time figures, a
// time-to-accuracy table per case, the CVODE comparison on the LTI cases, and a CSV.
#pragma once

#include "report_doc.hpp"

#include "gyrobench/verification/case.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace gyro::cli {

struct BenchPoint {
  std::string case_id, solver, rung;
  double knob = 0, rel_error = 0, rhs_evals = 0, steps = 0, rejected = 0;
  double cpu_us = 0;  // median CPU time per solve (µs)
  double cv = 0;      // its coefficient of variation over the repetitions (0 with one)
  int repetitions = 1;
};

struct BenchData {
  std::string source;  // the file, as given
  std::vector<std::pair<std::string, std::string>> context;
  std::vector<BenchPoint> points;
};

// Reads a --benchmark_out JSON file.  Throws UsageError (one line, exit 2) if the file cannot be
// read, is not Google Benchmark's JSON, holds no wp/ benchmark, names a benchmark with other
// than plain characters, or gives a time that is not finite and positive.
BenchData read_bench(const std::filesystem::path& file);
// The same on the file's text (`file` names it in messages): the fuzz target's entry.
BenchData parse_bench(const std::string& text, const std::string& file);

// Adds the section to `d`, writes work_time.csv and time_to_accuracy.csv to `dir` and the
// figures to dir/figures.  `lti_cases`: the cases the exact propagator solves (for the CVODE
// comparison).
void add_bench_section(Doc& d, const BenchData& b, const std::filesystem::path& dir,
                       const std::vector<std::string>& lti_cases);

}  // namespace gyro::cli
