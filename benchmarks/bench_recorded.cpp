// The recorded examples, examples/cases/zigzag-20-20.toml (a 20/20 zig-zag, 900 s, 450
// intervals) and turning-circle.toml (1200 s, 600 intervals): the exact propagator as `study`
// times it (CaseRun::solve_only, the case already built) beside its limit (expm_limit.hpp),
// in one run.
//
//   rec/<case>/expm   the solve; counters limit_us and ratio_to_limit, matrix_exponentials
//
// Which solver is cheapest at an accuracy target is study's to say (`gyrobench study`, its
// cheapest.csv); this benchmark says how far the exact one is from what it cannot skip.
#include "expm_limit.hpp"

#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verify/problem_case.hpp"

#include <benchmark/benchmark.h>

#include <exception>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

using namespace gyro;

struct Recorded {
  std::unique_ptr<CaseRun> run;
  const ProblemCaseRun<4>* problem = nullptr;
  bench::ExpmLimit limit;
};

const Recorded& recorded(const std::string& name) {
  static std::map<std::string, Recorded> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Recorded r;
  const LoadedCase lc = load_case_file(std::string(GYRO_SOURCE_DIR) + "/examples/cases/" + name + ".toml");
  r.run = lc.c->build({});
  r.problem = dynamic_cast<const ProblemCaseRun<4>*>(r.run.get());
  if (!r.problem) throw std::logic_error("rec/" + name + ": not a four-state problem");
  r.limit = bench::expm_limit(r.problem->problem());
  return cache.emplace(name, std::move(r)).first->second;
}

void BM_recorded_expm(benchmark::State& st, const std::string& name) {
  const Recorded* found = nullptr;
  try {
    found = &recorded(name);
  } catch (const std::exception& e) {  // a binary moved away from its source tree
    st.SkipWithError(e.what());
    return;
  }
  const Recorded& r = *found;
  const Solver& expm = get_solver("expm");
  Counters c;
  if (r.run->solve_only(expm, SolverOptions{}, &c) != SolveStatus::ok) {
    st.SkipWithError("expm failed on the case");
    return;
  }
  bench::timed_against_limit(
      st, [&] { benchmark::DoNotOptimize(r.run->solve_only(expm, SolverOptions{}, nullptr)); },
      [&] { benchmark::DoNotOptimize(bench::run_limit(r.limit)); });
  st.counters["matrix_exponentials"] = static_cast<double>(c.matrix_exponentials);
}

}  // namespace

BENCHMARK_CAPTURE(BM_recorded_expm, zigzag, std::string("zigzag-20-20"))
    ->Name("rec/zigzag-20-20/expm")
    ->UseManualTime()
    ->Iterations(30)
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", bench::range_min)
    ->ComputeStatistics("max", bench::range_max);
BENCHMARK_CAPTURE(BM_recorded_expm, turning, std::string("turning-circle"))
    ->Name("rec/turning-circle/expm")
    ->UseManualTime()
    ->Iterations(30)
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", bench::range_min)
    ->ComputeStatistics("max", bench::range_max);
