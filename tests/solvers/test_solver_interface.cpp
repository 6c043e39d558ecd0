// The solver interface on small problems with known answers: counters, jumps, step budget,
// option checks, and "not applicable".
#include "gyrobench/solvers/solvers.hpp"
#include "oscillator.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <set>
#include <thread>

using namespace gyro;
using namespace gyro::test;

// RK4 takes exactly four evaluations per step; with outputs on the step grid nothing else.
TEST(SolverInterface, Rk4CountsFourEvaluationsPerStep) {
  Problem<2> p = oscillator({0.0, 0.5, 1.0});
  SolverOptions o;
  o.dt = 0.01;
  const auto r = solve<2>(get_solver("rk4"), p, o);
  ASSERT_EQ(r.status, SolveStatus::ok);
  EXPECT_EQ(r.counters.steps_accepted, 100);
  EXPECT_EQ(r.counters.rhs_evals, 400);
}

// A jump is applied exactly, after arrival, by every solver: x' = A x from (1, 0), at t = 1 the
// state jumps by (0, 2); after it the motion is the oscillator from the new state.
TEST(SolverInterface, JumpsAppliedByEverySolver) {
  Problem<2> p = oscillator({0.0, 0.5, 1.0, 1.5, 2.0});
  p.jumps.push_back({1.0, {0.0, 2.0}});
  const double c = std::cos(1.0), s = std::sin(1.0);
  const State<2> after{c, -s + 2};
  auto exact = [&](double t) -> State<2> {
    if (t < 1) return {std::cos(t), -std::sin(t)};
    const double u = t - 1;
    return {after[0] * std::cos(u) + after[1] * std::sin(u), -after[0] * std::sin(u) + after[1] * std::cos(u)};
  };
  for (const auto& info : solver_list()) {
    const auto r = solve<2>(info, p, tight());
    ASSERT_EQ(r.status, SolveStatus::ok) << info.id << ": " << r.message;
    for (std::size_t i = 0; i < p.times.size(); ++i) {
      const State<2> e = exact(p.times[i]);
      // rk4/abm at dt = 1e-3: global error ~ dt^4 = 1e-12; adaptive at rtol 1e-12.
      EXPECT_NEAR(r.states[i][0], e[0], 1e-9) << info.id << " t " << p.times[i];
      EXPECT_NEAR(r.states[i][1], e[1], 1e-9) << info.id << " t " << p.times[i];
    }
  }
}

// The time line's stops do not depend on how the breakpoints are given: ascending and distinct
// (walked where they are), or unordered with repeats, one at t0, one past the last output and one
// not finite (sorted into a copy): every solver gives the same bits and the same work either way.
TEST(SolverInterface, StopsDoNotDependOnTheBreakpointsOrder) {
  Problem<2> a = oscillator({0.0, 0.7, 1.3, 2.0});
  a.breakpoints = {0.25, 0.5, 1.0, 1.75};
  Problem<2> b = a;
  b.breakpoints = {1.75, 0.5, 0.0, 1.0, 0.25, 0.5, 9.0, std::numeric_limits<double>::quiet_NaN()};
  for (const auto& info : solver_list()) {
    const auto ra = solve<2>(info, a, tight()), rb = solve<2>(info, b, tight());
    ASSERT_EQ(ra.status, SolveStatus::ok) << info.id << ": " << ra.message;
    ASSERT_EQ(rb.status, SolveStatus::ok) << info.id << ": " << rb.message;
    for (std::size_t i = 0; i < a.times.size(); ++i)
      for (int k = 0; k < 2; ++k) EXPECT_EQ(ra.states[i][k], rb.states[i][k]) << info.id << " t " << a.times[i];
    EXPECT_EQ(ra.counters.steps_accepted, rb.counters.steps_accepted) << info.id;
  }
}

// A step budget that is too small ends the solve with status failed and a message, not a hang.
// A fixed-step solver knows its step count in advance: it refuses the options at once (a usage
// error naming the budget), before any step.
TEST(SolverInterface, StepBudgetStopsTheSolve) {
  Problem<2> p = oscillator({0.0, 100.0});
  SolverOptions o = tight();
  o.max_steps = 10;
  for (const auto& info : solver_list()) {
    if (info.kind == SolverKind::exact) continue;  // expm takes no steps to speak of
    if (info.kind == SolverKind::fixed_step) {
      try {
        (void)solve<2>(info, p, o);
        ADD_FAILURE() << info.id << " accepted a step count beyond its budget";
      } catch (const SolverUsageError& e) {
        EXPECT_NE(std::string(e.what()).find("step budget"), std::string::npos) << info.id << ": " << e.what();
      }
      continue;
    }
    const auto r = solve<2>(info, p, o);
    EXPECT_EQ(r.status, SolveStatus::failed) << info.id;
    EXPECT_NE(r.message.find("step limit"), std::string::npos) << info.id << ": " << r.message;
  }
}

// A step so small that (t1 - t0)/dt exceeds a long: refused, never an integer overflow that
// collapses the march into one step (an old defect: rk4 at dt = 1e-16 took 1 step, error 1e4).
TEST(SolverInterface, FixedStepCountBeyondLongIsRefused) {
  Problem<2> p = oscillator({0.0, 1200.0});
  SolverOptions o = tight();
  o.dt = 1e-16;
  for (const char* id : {"rk4", "adams_bashforth_moulton"})
    EXPECT_THROW((void)solve<2>(get_solver(id), p, o), SolverUsageError) << id;
}

// An exception thrown by the model leaves every solver unchanged, whether the stepper is C++
// (odeint) or C (CVODE, whose callbacks must not let it cross): the caller sees the model's own
// exception.  And a model that turns non-finite makes every solver fail with a message.
TEST(SolverInterface, ModelExceptionsAndNonFiniteStates) {
  Problem<2> p = oscillator({0.0, 1.0, 2.0});
  p.rhs = [](const State<2>& x, State<2>& dx, double t) {
    if (t > 0.5) throw std::domain_error("model outside its domain");
    dx = {x[1], -x[0]};
  };
  for (const auto& info : solver_list()) {
    if (info.kind == SolverKind::exact) continue;  // expm never calls rhs
    EXPECT_THROW(solve<2>(info, p, tight()), std::domain_error) << info.id;
  }
  p.rhs = [](const State<2>& x, State<2>& dx, double t) { dx = {t > 0.5 ? NAN : x[1], -x[0]}; };
  SolverOptions o = tight();
  o.max_steps = 100000;  // ~2000 steps reach t = 0.5; more means creeping up on the bad instant
  for (const auto& info : solver_list()) {
    if (info.kind == SolverKind::exact) continue;
    const auto r = solve<2>(info, p, o);
    EXPECT_EQ(r.status, SolveStatus::failed) << info.id;
    // Named as non-finite, not as a step limit: a controller that shrinks its step towards
    // t = 0.5 without end (NaN error estimates) would hit the budget instead.
    EXPECT_NE(r.message.find("non-finite"), std::string::npos) << info.id << ": " << r.message;
  }
}

// Options out of range and unknown ids are usage errors.
TEST(SolverInterface, BadOptionsAreUsageErrors) {
  Problem<2> p = oscillator({0.0, 1.0});
  SolverOptions o;
  o.dt = 0;
  EXPECT_THROW(solve<2>(get_solver("rk4"), p, o), SolverUsageError);
  o.dt = -1;
  EXPECT_THROW(solve<2>(get_solver("adams_bashforth_moulton"), p, o), SolverUsageError);
  o.rtol = 0;
  EXPECT_THROW(solve<2>(get_solver("dopri5"), p, o), SolverUsageError);
  o.rtol = 2;
  EXPECT_THROW(solve<2>(get_solver("cash_karp54"), p, o), SolverUsageError);
  EXPECT_THROW(solve<2>(get_solver("euler"), p, SolverOptions{}), SolverUsageError);
  Problem<2> bad = oscillator({0.0, 1.0});
  // Output times are checked when they are set (OutputTimes), once, not by every solve: a
  // decreasing pair, a NaN inside, an infinite end and one step back in the middle (the
  // vectorised count must see a single bad pair anywhere) are refused at the assignment.
  for (const std::vector<double>& ts :
       {std::vector<double>{1.0, 0.5}, std::vector<double>{0.0, NAN, 1.0}, std::vector<double>{0.0, 0.5, INFINITY},
        std::vector<double>{NAN}, std::vector<double>{0.0, 0.2, 0.1, 0.3, 0.4}})
    EXPECT_THROW(bad.times = ts, ProblemError) << ts.size();
  // A start before t0 is the solve's to refuse (t0 may be set after the times).
  bad.times = {-1.0, 0.5};
  EXPECT_THROW(solve<2>(get_solver("expm"), bad, SolverOptions{}), SolverUsageError);
  EXPECT_THROW(solve<2>(get_solver("dopri5"), bad, SolverOptions{}), SolverUsageError);
  bad.times = {0.0, 0.5, 0.5, 1.0};  // repeated times are allowed (non-decreasing)
  EXPECT_NO_THROW(solve<2>(get_solver("expm"), bad, SolverOptions{}));
}

// Without an lti form the exact propagator says so; without a Jacobian, rosenbrock4 does.
TEST(SolverInterface, NotApplicableIsReported) {
  Problem<2> p = oscillator({0.0, 1.0});
  p.lti.reset();
  p.lti_absent_reason = "nonlinear model";
  auto r = solve<2>(get_solver("expm"), p, SolverOptions{});
  EXPECT_EQ(r.status, SolveStatus::not_applicable);
  EXPECT_EQ(r.message, "nonlinear model");
  p.jacobian = nullptr;
  r = solve<2>(get_solver("rosenbrock4"), p, SolverOptions{});
  EXPECT_EQ(r.status, SolveStatus::not_applicable);
}

// Every solver integrates each piece with that piece's own functions (Problem::piece): every
// call of f is of the functions of a piece [a, b] between restart instants with a <= t <= b —
// also at t = b, where a Runge–Kutta stage must see the segment that ends there.  The
// whole-line rhs is never called when a piece factory exists (it throws here), and the Jacobian
// comes from the piece too.
TEST(SolverInterface, EveryPieceUsesItsOwnFunctions) {
  const std::vector<std::pair<double, double>> pieces = {{0, 0.5}, {0.5, 1.0}, {1.0, 1.5}, {1.5, 2.0}};
  for (const auto& info : solver_list()) {
    if (info.kind == SolverKind::exact) continue;  // expm never calls f
    Problem<2> p = oscillator({0.0, 0.4, 1.0, 2.0});
    p.breakpoints = {0.5, 1.5};
    p.jumps.push_back({1.0, {0.0, 0.0}});
    std::vector<std::pair<double, double>> seen;   // (t, midpoint of the piece whose f it was)
    std::vector<std::pair<double, double>> asked;  // the pieces the solver asked for
    p.rhs = [](const State<2>&, State<2>&, double) { throw std::logic_error("whole-line rhs called"); };
    p.jacobian = [](const State<2>&, Jacobian<2>&, double, State<2>&) {
      throw std::logic_error("whole-line jacobian called");
    };
    p.piece = [&](double a, double b) {
      asked.emplace_back(a, b);
      const double mid = 0.5 * (a + b);
      return PieceFunctions<2>{[&seen, mid](const State<2>& x, State<2>& dx, double t) {
                                 seen.emplace_back(t, mid);
                                 dx = {x[1], -x[0]};
                               },
                               [&seen, mid](const State<2>&, Jacobian<2>& J, double t, State<2>& dfdt) {
                                 seen.emplace_back(t, mid);
                                 J << 0, 1, -1, 0;
                                 dfdt = {0, 0};
                               }};
    };
    const auto r = solve<2>(info, p, tight());
    ASSERT_EQ(r.status, SolveStatus::ok) << info.id << ": " << r.message;
    EXPECT_EQ(asked, pieces) << info.id << ": the pieces asked for";
    std::set<double> mids;
    for (const auto& [t, mid] : seen) {
      bool inside = false;
      // Bulirsch–Stoer's substeps sum to b only to rounding (it was seen at b + 2 ulp).
      const double slack = 8 * std::numeric_limits<double>::epsilon() * 2.0;
      for (const auto& [a, b] : pieces) inside |= mid == 0.5 * (a + b) && t >= a - slack && t <= b + slack;
      EXPECT_TRUE(inside) << info.id << ": f at t = " << t << " was the function of the piece around " << mid;
      mids.insert(mid);
    }
    EXPECT_EQ(mids.size(), pieces.size()) << info.id << ": not every piece was integrated with its functions";
  }
  // An exception thrown by a piece's function ends the solve and reaches the caller.
  Problem<2> p = oscillator({0.0, 1.0});
  p.breakpoints = {0.5};
  p.rhs = [](const State<2>& x, State<2>& dx, double t) {
    if (t > 0.6) throw std::domain_error("stop");
    dx = {x[1], -x[0]};
  };
  EXPECT_THROW(solve<2>(get_solver("dopri5"), p, tight()), std::domain_error);
}

// The models hold no state of a solve, so one Problem solved on two threads at once gives what
// it gives on one: a multi-segment problem whose f depends on the piece, 50 solves per thread.
TEST(SolverInterface, OneProblemOnTwoThreads) {
  Problem<2> p = oscillator(std::vector<double>{0.0, 1.0, 2.0, 3.0});
  p.breakpoints = {1.0, 2.0};
  // A forcing that is piecewise constant by piece: wrong pieces would change the result.
  p.piece = [](double a, double b) {
    const double level = std::floor(0.5 * (a + b));
    return PieceFunctions<2>{[level](const State<2>& x, State<2>& dx, double) {
                               dx = {x[1], -x[0] + level};
                             },
                             [](const State<2>&, Jacobian<2>& J, double, State<2>& dfdt) {
                               J << 0, 1, -1, 0;
                               dfdt = {0, 0};
                             }};
  };
  for (const char* id : {"rk4", "dopri5", "rosenbrock4"}) {
    const auto want = solve<2>(get_solver(id), p, tight());
    ASSERT_EQ(want.status, SolveStatus::ok) << id;
    std::atomic<int> mismatches{0};
    auto work = [&] {
      for (int i = 0; i < 50; ++i)
        if (solve<2>(get_solver(id), p, tight()).states != want.states) ++mismatches;
    };
    std::thread t1(work), t2(work);
    t1.join();
    t2.join();
    EXPECT_EQ(mismatches.load(), 0) << id;
  }
}

// The `stiff` flag tells the truth.  Prothero–Robinson, y' = −λ (y − cos t) − sin t with
// λ = 1e6, y(0) = 1, exact y = cos t on [0, 10] (second component idle): a stiff solver follows
// the smooth solution in a few hundred steps; an explicit one is held to h ≲ 3/λ by stability,
// ~3e6 steps, and runs into a budget of 20000.  Run with and without the Jacobian: cvode_bdf
// then uses CVODE's difference quotients (and must count no model Jacobian).
TEST(SolverInterface, StiffFlagMatchesBehaviour) {
  constexpr double lambda = 1e6;
  Problem<2> p;
  p.rhs = [](const State<2>& x, State<2>& dx, double t) { dx = {-lambda * (x[0] - std::cos(t)) - std::sin(t), 0.0}; };
  p.jacobian = [](const State<2>&, Jacobian<2>& J, double t, State<2>& dfdt) {
    J << -lambda, 0, 0, 0;
    dfdt = {-lambda * std::sin(t) - std::cos(t), 0.0};
  };
  p.lti_absent_reason = "test problem";
  p.x0 = {1.0, 0.0};
  p.times = {0.0, 5.0, 10.0};
  SolverOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  o.max_steps = 20000;
  for (bool with_jacobian : {true, false}) {
    Problem<2> q = p;
    if (!with_jacobian) q.jacobian = nullptr;
    for (const auto& info : solver_list()) {
      if (info.kind != SolverKind::adaptive) continue;
      const auto r = solve<2>(info, q, o);
      if (info.needs_jacobian && !with_jacobian) {
        EXPECT_EQ(r.status, SolveStatus::not_applicable) << info.id;
      } else if (info.stiff) {
        ASSERT_EQ(r.status, SolveStatus::ok) << info.id << ": " << r.message;
        EXPECT_LT(r.counters.steps_accepted, 2000) << info.id;
        // Global error of a damped stiff solve: a few hundred local errors of 1e-8 at most.
        EXPECT_NEAR(r.states[2][0], std::cos(10.0), 1e-6) << info.id;
        if (with_jacobian) {
          EXPECT_GT(r.counters.jacobian_evals, 0) << info.id;
        } else {
          EXPECT_EQ(r.counters.jacobian_evals, 0) << info.id;
        }
      } else {
        EXPECT_EQ(r.status, SolveStatus::failed) << info.id << " took " << r.counters.steps_accepted;
      }
    }
  }
}
