// Baselines in the same binary as the wrapped solvers, so that ratios come from one run:
//
//   expm output stepping  against its limit (expm_limit.hpp): the closed-form step and a bare
//                         x <- Φ x + c loop on fixed-size Eigen types, the same outputs;
//   wrapped odeint        (gyrobench's solve<4>) against raw Boost.Odeint on std::array<double, 4>
//                         with (a) the same model callable and (b) a plain inline functor.
//
// The problem is r3-fixed-base (constant inputs, one segment): x' = A x + b.
#include "expm_limit.hpp"

#include "gyrobench/cases/registry.hpp"
#include "gyrobench/models/vertical_model.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/sweeps/monte_carlo.hpp"
#include "gyrobench/verify/case.hpp"

#include <benchmark/benchmark.h>
#include <boost/numeric/odeint.hpp>
#include <unsupported/Eigen/MatrixFunctions>

namespace {

using namespace gyro;
using namespace gyro::roitenberg;

constexpr double kT = 1200.0;

VerticalParams params() {
  VerticalParams p;
  p.phi = 45 * constants::deg;
  return p;
}

std::shared_ptr<const SegmentManoeuvre> fixed_base() {
  return std::make_shared<const SegmentManoeuvre>(0.0, 0.0, 30 * constants::deg,
                                                  std::vector<ManoeuvreSegment>{ManoeuvreSegment{}});
}

const State4 kX0{1e-3, -5e-4, 2e-4, 0.0};

// ---- expm output stepping ---------------------------------------------------------------------
// The solve against its limit (expm_limit.hpp: the closed-form step for each step length, then
// the bare x <- Φ x + c loop over the outputs), timed in pairs in the same iterations.
void BM_expm_solve(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const Problem<4> pr = make_problem(params(), fixed_base(), kX0, uniform_times(0, kT, n));
  bench::expm_against_limit(st, pr, bench::expm_limit(pr));
  st.counters["outputs"] = n;
}

// ---- odeint wrapper overhead ----------------------------------------------------------------------
constexpr double kDt = 1.0;  // 1200 RK4 steps

void BM_rk4_wrapped(benchmark::State& st) {
  const Problem<4> pr = make_problem(params(), fixed_base(), kX0, {0.0, kT});
  SolverOptions o;
  o.dt = kDt;
  const Solver& rk4 = get_solver("rk4");
  for (auto _ : st) {
    auto r = solve<4>(rk4, pr, o);
    benchmark::DoNotOptimize(r.states.data());
  }
}

void BM_rk4_raw_same_model(benchmark::State& st) {
  const Problem<4> pr = make_problem(params(), fixed_base(), kX0, {0.0, kT});
  auto sys = [&pr](const State4& x, State4& dx, double t) { pr.rhs(x, dx, t); };
  boost::numeric::odeint::runge_kutta4<State4> stepper;
  for (auto _ : st) {
    State4 x = kX0;
    boost::numeric::odeint::integrate_const(stepper, sys, x, 0.0, kT, kDt);
    benchmark::DoNotOptimize(x.data());
  }
}

struct PlainFixedBase {
  double s, k, r, ex, no;  // (2.12) at v = ω = 0 with constant forcing
  void operator()(const State4& x, State4& dx, double) const {
    dx[ALPHA] = r * x[DELTA] - ex;
    dx[BETA] = -r * x[GAMMA] - no;
    dx[GAMMA] = -s * x[GAMMA] + k * x[BETA];
    dx[DELTA] = -s * x[DELTA] - k * x[ALPHA];
  }
};

void BM_rk4_raw_plain(benchmark::State& st) {
  const VerticalParams p = params();
  const double c = p.U * std::cos(p.phi), psi = 30 * constants::deg;
  const PlainFixedBase sys{p.s, p.k, p.r, c * std::cos(psi), c * std::sin(psi)};
  boost::numeric::odeint::runge_kutta4<State4> stepper;
  for (auto _ : st) {
    State4 x = kX0;
    boost::numeric::odeint::integrate_const(stepper, sys, x, 0.0, kT, kDt);
    benchmark::DoNotOptimize(x.data());
  }
}

void BM_dopri5_wrapped(benchmark::State& st) {
  const Problem<4> pr = make_problem(params(), fixed_base(), kX0, {0.0, kT});
  SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-14;
  o.dt_initial = 1.0;
  const Solver& dopri5 = get_solver("dopri5");
  for (auto _ : st) {
    auto r = solve<4>(dopri5, pr, o);
    benchmark::DoNotOptimize(r.states.data());
  }
}

void BM_dopri5_raw_same_model(benchmark::State& st) {
  const Problem<4> pr = make_problem(params(), fixed_base(), kX0, {0.0, kT});
  auto sys = [&pr](const State4& x, State4& dx, double t) { pr.rhs(x, dx, t); };
  for (auto _ : st) {
    State4 x = kX0;
    auto ctrl =
        boost::numeric::odeint::make_controlled(1e-14, 1e-10, boost::numeric::odeint::runge_kutta_dopri5<State4>());
    boost::numeric::odeint::integrate_adaptive(ctrl, sys, x, 0.0, kT, 1.0);
    benchmark::DoNotOptimize(x.data());
  }
}

BENCHMARK(BM_expm_solve)
    ->Arg(240)
    ->Arg(100000)
    ->UseManualTime()
    ->Iterations(30)
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", bench::range_min)
    ->ComputeStatistics("max", bench::range_max);
BENCHMARK(BM_rk4_wrapped)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_rk4_raw_same_model)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_rk4_raw_plain)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_dopri5_wrapped)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_dopri5_raw_same_model)->Unit(benchmark::kMicrosecond);

}  // namespace

// ---- the sweeps at 1 and 2 threads -----------------------------------------------------------
#include "gyrobench/cases/roitenberg/ballistic_sim.hpp"
#include "gyrobench/verify/parallel.hpp"

namespace {

void BM_sweep_ballistic_grid(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(0));
  const int ns = 40, nk = 40;  // 1600 points (each: formulas + an 8-reversal expm run)
  std::vector<double> out(static_cast<std::size_t>(ns * nk));
  for (auto _ : st) {
    gyro::parallel_for(
        out.size(), threads, "grid",
        [&](std::size_t i) {
          const int is = static_cast<int>(i) / nk, ik = static_cast<int>(i) % nk;
          const double s = 0.3 + 2.7 * is / (ns - 1), lo = std::max(1.0, 0.25 * s * s) * 1.01;
          out[i] = gyro::worst_case_point(s, lo + (6.0 - lo) * (ik + 1) / nk, 15.0, 8).Wm_simulated;
        },
        false);
    benchmark::DoNotOptimize(out.data());
  }
  st.counters["points"] = static_cast<double>(out.size());
}

void BM_sweep_monte_carlo(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(0));
  const gyro::Case* c = gyro::find_case("r6-schuler");
  const gyro::Solver* s = gyro::find_solver("expm");
  std::vector<double> out(400);
  for (auto _ : st) {
    gyro::parallel_for(
        out.size(), threads, "mc",
        [&](std::size_t i) {
          // The sweep's own unit of work (cmd_sweep runs this function).
          out[i] = gyro::monte_carlo_sample(*c, *s, static_cast<long>(i)).rel_linf;
        },
        false);
    benchmark::DoNotOptimize(out.data());
  }
  st.counters["samples"] = static_cast<double>(out.size());
}

BENCHMARK(BM_sweep_ballistic_grid)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_sweep_monte_carlo)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
