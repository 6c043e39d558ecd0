// The exact propagator as a solver (solve through the registry), on problems with known answers:
// the oscillator, irregular output grids, nested and throwing segment builders, outputs late in
// time.  Its parts one by one: test_expm_propagator.cpp.
#include "gyrobench/solvers/solvers.hpp"
#include "oscillator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

using namespace gyro;
using namespace gyro::test;

// The exact propagator on the oscillator: 1e-14 at t = 1, output times off any grid.
TEST(ExpmSolver, ExactOnOscillator) {
  Problem<2> p = oscillator({0.0, 0.1, 0.37, 1.0});
  const auto r = solve<2>(get_solver("expm"), p, SolverOptions{});
  ASSERT_EQ(r.status, SolveStatus::ok);
  for (std::size_t i = 0; i < p.times.size(); ++i) {
    EXPECT_NEAR(r.states[i][0], std::cos(p.times[i]), 1e-15);
    EXPECT_NEAR(r.states[i][1], -std::sin(p.times[i]), 1e-15);
  }
}

// The exact propagator's run loop (equally spaced outputs stepped without look-ups) on grids
// that break it: uniform runs of two spacings, a repeated time, an irregular tail, a run that
// crosses a segment boundary, with constant inputs (x' = A x + b) and with a sinusoidal input
// (the general Φ, Γ, Ψ step).  Exact: x = (cos t, −sin t) + particular solution.
TEST(ExpmSolver, RunsOnIrregularGrids) {
  std::vector<double> ts;
  for (int i = 0; i <= 40; ++i) ts.push_back(0.05 * i);       // h = 0.05 up to t = 2
  for (int i = 1; i <= 30; ++i) ts.push_back(2.0 + 0.1 * i);  // h = 0.1 up to 5
  ts.push_back(5.0);                                          // repeated time
  for (double t : {5.3, 5.31, 6.0, 7.77, 9.0, 9.5, 10.0}) ts.push_back(t);
  // Two segments, [0, 3.33] and [3.33, 10]: the h = 0.1 run crosses the boundary.  Forcing b on
  // the first (constant, x' = A x + (0, 1)), a drive sin(2 τ) on x1' on the second.
  Problem<2> p = oscillator(ts);
  PiecewiseLti<2> lti;
  LtiSegment<2> s1, s2;
  s1.t_begin = 0;
  s1.t_end = 3.33;
  s1.A << 0, 1, -1, 0;
  s1.G = Eigen::MatrixXd::Zero(2, 1);
  s1.G(1, 0) = 1.0;
  s1.F = Eigen::MatrixXd::Zero(1, 1);
  s1.z0 = Eigen::VectorXd::Ones(1);
  s1.scale_group = {0};
  s2 = s1;
  s2.t_begin = 3.33;
  s2.t_end = 10.0;
  s2.G = Eigen::MatrixXd::Zero(2, 2);
  s2.G(1, 1) = 1.0;  // z = (cos 2τ, sin 2τ)
  s2.F = Eigen::MatrixXd::Zero(2, 2);
  s2.F(0, 1) = -2;
  s2.F(1, 0) = 2;
  s2.z0 = Eigen::Vector2d(1.0, 0.0);
  s2.scale_group = {0, 0};
  lti.segments = {s1, s2};
  p.lti = lti;
  p.x0 = {0.5, 0.2};
  const auto r = solve<2>(get_solver("expm"), p, SolverOptions{});
  ASSERT_EQ(r.status, SolveStatus::ok) << r.message;
  // Exact, from x0 = (0.5, 0.2).  Segment 1, x1'' + x1 = 1: x1 = 1 + (x1₀ − 1) cos t + x2₀ sin t.
  // Segment 2 from (a, b) at 3.33, x1'' + x1 = sin 2u (u = t − 3.33), particular −sin(2u)/3:
  // x1 = a cos u + (b + 2/3) sin u − sin(2u)/3, x2 = x1'.
  auto seg1 = [](double t, double& x1, double& x2) {
    x1 = 1 - 0.5 * std::cos(t) + 0.2 * std::sin(t);
    x2 = 0.5 * std::sin(t) + 0.2 * std::cos(t);
  };
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const double t = ts[i];
    double x1, x2;
    seg1(std::min(t, 3.33), x1, x2);
    if (t > 3.33) {
      const double a = x1, b = x2, u = t - 3.33;
      x1 = a * std::cos(u) + (b + 2.0 / 3) * std::sin(u) - std::sin(2 * u) / 3;
      x2 = -a * std::sin(u) + (b + 2.0 / 3) * std::cos(u) - 2.0 / 3 * std::cos(2 * u);
    }
    // ~100 products of rounding 1e-16 each, on states of size 1.
    EXPECT_NEAR(r.states[i][0], x1, 1e-13) << "t = " << t;
    EXPECT_NEAR(r.states[i][1], x2, 1e-13) << "t = " << t;
  }
}

// expm keeps its segment slots per thread between solves.  A segment builder that itself runs
// expm (a nested solve on the same thread) and one that throws must leave every solve's result
// what a solve alone gives: the nested one gets slots of its own, and a throw frees the slots.
TEST(ExpmSolver, WorkspaceSurvivesNestingAndThrows) {
  std::vector<double> ts;
  for (int i = 0; i <= 60; ++i) ts.push_back(0.1 * i);
  const Problem<2> p = oscillator(ts);
  // Two segments: the free oscillator on [0, 3], forced (x2' = −x1 + 1) on [3, 6].
  auto segment = [&p](std::size_t i) {
    LtiSegment<2> s = p.lti->segments[0];
    s.t_begin = i == 0 ? 0.0 : 3.0;
    s.t_end = i == 0 ? 3.0 : 6.0;
    if (i == 1) s.G(1, 0) = 1.0;
    return s;
  };
  Problem<2> plain = p;
  PiecewiseLti<2> two;
  two.count = 2;
  two.segment = segment;
  plain.lti = two;
  const SolveResult<2> alone = solve<2>(get_solver("expm"), plain, SolverOptions{});
  ASSERT_EQ(alone.status, SolveStatus::ok) << alone.message;
  // The same segments, each built after a whole inner solve of another problem (p, one segment
  // over [0, 6]): were the slots shared, the inner solve would overwrite the outer's current
  // segment (its end, its matrices) and the outer would run past its boundary unforced.
  Problem<2> nested = plain;
  nested.lti->segment = [&p, segment](std::size_t i) {
    const SolveResult<2> inner = solve<2>(get_solver("expm"), p, SolverOptions{});
    if (inner.status != SolveStatus::ok) throw std::runtime_error("inner solve failed");
    return segment(i);
  };
  const SolveResult<2> outer = solve<2>(get_solver("expm"), nested, SolverOptions{});
  ASSERT_EQ(outer.status, SolveStatus::ok) << outer.message;
  EXPECT_EQ(outer.states, alone.states);
  // A builder that throws on its second segment: the error is the solve's, and the next solve
  // on this thread gives the bits of the first.
  Problem<2> throwing = plain;
  throwing.lti->segment = [segment](std::size_t i) {
    if (i == 1) throw std::runtime_error("no second segment");
    return segment(i);
  };
  EXPECT_THROW(solve<2>(get_solver("expm"), throwing, SolverOptions{}), std::runtime_error);
  const SolveResult<2> again = solve<2>(get_solver("expm"), plain, SolverOptions{});
  ASSERT_EQ(again.status, SolveStatus::ok);
  EXPECT_EQ(again.states, alone.states);
}

// Outputs late in time whose spacings differ by an ulp (t_k = t0 + span (k/n), t ~ 2e4 s): the
// exact propagator reuses a step within rounding of the one wanted, and must not let those
// differences add up.  Bound: the state's time stays within the reuse tolerance 8 eps t of the
// output's (error <= 8 eps t |x'| = 3.6e-11 here), plus the first exponential's rounding,
// ~eps |A h| = eps t for the step from 0 to 2e4, plus ~400 products' rounding: 10 eps t +
// 400 eps.  Before the state kept its own clock the differences added up: 2.9e-10, 525 of the
// 804 checks failed.
TEST(ExpmSolver, ReusedStepsDoNotDrift) {
  std::vector<double> ts = {0.0};
  const double t0 = 2e4, span = 400 * 0.3;
  for (int k = 0; k <= 400; ++k) ts.push_back(t0 + span * (static_cast<double>(k) / 400));
  const Problem<2> p = oscillator(ts);
  const auto r = solve<2>(get_solver("expm"), p, SolverOptions{});
  ASSERT_EQ(r.status, SolveStatus::ok) << r.message;
  const double bound = 10 * 2.2e-16 * (t0 + span) + 400 * 2.2e-16;  // |x'| = 1
  for (std::size_t i = 0; i < ts.size(); ++i) {
    EXPECT_NEAR(r.states[i][0], std::cos(ts[i]), bound) << "t = " << ts[i];
    EXPECT_NEAR(r.states[i][1], -std::sin(ts[i]), bound) << "t = " << ts[i];
  }
}
