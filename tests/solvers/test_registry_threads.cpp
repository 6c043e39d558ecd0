// Solver values under threads: every thread solves with the catalogue's solvers and with values
// of its own, never registered, while the others do the same.  Nothing is shared but the closed
// catalogue, which no thread writes, so every solve gives the bits of the same solve made alone.
// Run under ThreadSanitizer by CI (.ci/run): a catalogue read while it could still change, or
// state a solve shares, reports a race here.
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/verify.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

using namespace gyro;

namespace {

// Explicit Euler with the problem's own step, a solver each thread makes a value of under a name
// of its own: what it computes does not matter here, only that no two threads share anything.
template <int N>
SolveResult<N> solve_euler(const Problem<N>& p, const SolverOptions& opt) {
  SolveResult<N> r;
  State<N> x = p.x0;
  double t = p.t0;
  for (double out : p.times) {
    while (t < out) {
      const double h = std::min(opt.dt, out - t);
      State<N> dx{};
      p.rhs(x, dx, t);
      for (int j = 0; j < N; ++j) x[j] += h * dx[j];
      t += h;
      ++r.counters.rhs_evals;
    }
    r.states.push_back(x);
  }
  return r;
}

Solver euler(const std::string& id) {
  SolverInfo i;
  i.id = id;
  i.kind = SolverKind::fixed_step;
  i.order = 1;
  i.family = "test_registry_threads";
  i.description = "explicit Euler (a test's own solver)";
  return make_solver(i, [](const auto& p, const SolverOptions& o) { return solve_euler(p, o); });
}

std::vector<std::vector<double>> rows_of(const CaseRun& run, const Solver& solver, const SolverOptions& opt) {
  const auto out = run.run(solver, opt);
  EXPECT_EQ(out.status, SolveStatus::ok) << solver.id << ": " << out.message;
  return out.numeric.states;
}

}  // namespace

// Four threads, 50 rounds each: dopri5 and rk4 from the catalogue, looked up and listed in every
// round, and a new Euler value per round, solved and verified.  Every result equals the
// single-threaded one bit for bit (the same solve, the same inputs).
TEST(RegistryThreads, SolverValuesShareNothing) {
  const Case* c = find_case("r3-fixed-base");
  ASSERT_NE(c, nullptr);
  const auto run = build_case(*c);
  SolverOptions adaptive;
  adaptive.rtol = 1e-8;
  adaptive.atol = 1e-10;
  SolverOptions fixed;
  fixed.dt = 0.5;
  const auto want_dopri = rows_of(*run, get_solver("dopri5"), adaptive);
  const auto want_rk4 = rows_of(*run, get_solver("rk4"), fixed);
  const auto want_euler = rows_of(*run, euler("test_euler"), fixed);
  const auto want_rows = verify_solver("r3-fixed-base", *run, euler("test_euler"));
  const Solver* rk4 = find_solver("rk4");
  std::atomic<int> mismatches{0};
  auto worker = [&](int w) {
    for (int k = 0; k < 50; ++k) {
      if (rows_of(*run, get_solver("dopri5"), adaptive) != want_dopri) ++mismatches;
      if (rows_of(*run, *find_solver("rk4"), fixed) != want_rk4) ++mismatches;
      const Solver own = euler("test_euler");  // one name in every thread: values, not entries
      if (rows_of(*run, own, fixed) != want_euler) ++mismatches;
      if (k % 10 == w % 10) {
        const auto rows = verify_solver("r3-fixed-base", *run, own);
        if (rows.size() != want_rows.size()) ++mismatches;
        for (std::size_t i = 0; i < rows.size() && i < want_rows.size(); ++i)
          if (rows[i].verdict != want_rows[i].verdict || rows[i].detail != want_rows[i].detail) ++mismatches;
      }
      std::size_t listed = 0;
      for (const Solver& s : solver_list()) listed += s.id.empty() ? 0 : 1;  // reads every entry
      if (listed != solver_list().size() || find_solver("rk4") != rk4) ++mismatches;
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < 4; ++w) threads.emplace_back(worker, w);
  for (auto& t : threads) t.join();
  EXPECT_EQ(mismatches.load(), 0);
  EXPECT_EQ(find_solver("test_euler"), nullptr);  // no value reached the catalogue
}
