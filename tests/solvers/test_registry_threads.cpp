// The solver registry under threads: one thread registers new solvers while others look solvers
// up, list them and solve with them.  A registration moves nothing another thread holds, so every
// solve gives the bits of the same solve made alone, and every SolverInfo taken before a
// registration still reads the same afterwards.  Run under ThreadSanitizer by CI (.ci/run): a
// registry without its lock reports a race here; one whose infos live in a std::vector
// reallocates under the readers (a use after free under AddressSanitizer).
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verify/case.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

using namespace gyro;

namespace {

// Explicit Euler with the problem's own step, a solver the registrations copy under new names:
// what it computes does not matter here, only that it is registered while others read.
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

SolverInfo euler_info(const std::string& id) {
  SolverInfo i;
  i.id = id;
  i.kind = SolverKind::fixed_step;
  i.order = 1;
  i.family = "test_registry_threads";
  i.description = "explicit Euler (a test's own solver)";
  return i;
}

std::vector<std::vector<double>> rows_of(const CaseRun& run, const std::string& solver, const SolverOptions& opt) {
  const auto out = run.run(solver, opt);
  EXPECT_EQ(out.status, SolveStatus::ok) << solver << ": " << out.message;
  return out.numeric.states;
}

}  // namespace

// 200 registrations against three readers: dopri5 and rk4 solved and listed meanwhile.  The
// readers' results equal the single-threaded ones bit for bit (the same solve, the same inputs).
TEST(RegistryThreads, RegistrationsMoveNothingReadersHold) {
  const Case* c = find_case("r3-fixed-base");
  ASSERT_NE(c, nullptr);
  const auto run = build_case(*c);
  SolverOptions adaptive;
  adaptive.rtol = 1e-8;
  adaptive.atol = 1e-10;
  SolverOptions fixed;
  fixed.dt = 0.5;
  const auto want_dopri = rows_of(*run, "dopri5", adaptive);
  const auto want_rk4 = rows_of(*run, "rk4", fixed);
  const SolverInfo* rk4 = find_solver("rk4");  // taken before any registration, read after
  ASSERT_NE(rk4, nullptr);
  const std::string rk4_description = rk4->description;

  constexpr int registrations = 200;
  std::atomic<bool> done{false};
  std::atomic<int> mismatches{0}, lookups{0};
  auto reader = [&](const std::string& solver, const SolverOptions& opt, const std::vector<std::vector<double>>& want) {
    while (!done.load()) {
      if (rows_of(*run, solver, opt) != want) ++mismatches;
      std::size_t listed = 0;
      for (const SolverInfo& s : solver_list()) listed += s.id.empty() ? 0 : 1;  // reads every entry
      if (listed == 0 || !find_solver(solver)) ++mismatches;
      ++lookups;
    }
  };
  std::thread a(reader, "dopri5", adaptive, want_dopri), b(reader, "rk4", fixed, want_rk4),
      d(reader, "dopri5", adaptive, want_dopri);
  for (int k = 0; k < registrations; ++k)
    register_solver(make_solver(euler_info("test_threads_" + std::to_string(k)), GYRO_SOLVE_FUNCTIONS(solve_euler)));
  // Let each reader finish at least one round after the last registration.
  const int seen = lookups.load();
  while (lookups.load() < seen + 3) std::this_thread::yield();
  done = true;
  a.join();
  b.join();
  d.join();
  EXPECT_EQ(mismatches.load(), 0);
  EXPECT_EQ(rk4, find_solver("rk4"));  // the same object: nothing moved
  EXPECT_EQ(rk4->description, rk4_description);
  for (int k = 0; k < registrations; k += 37) {
    const std::string id = "test_threads_" + std::to_string(k);
    ASSERT_NE(find_solver(id), nullptr) << id;
    EXPECT_EQ(rows_of(*run, id, fixed).size(), want_rk4.size()) << id;
  }
}
