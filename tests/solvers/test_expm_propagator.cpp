// The exact propagator's parts (solvers/expm_propagator.hpp), each on its own: entering a
// segment, the step matrices and their cache, one step, loading segments in order and sharing
// their exponentials, the run of equal steps, and the coverage of the output interval.
//
// Every segment here is two complex equations with a constant, a ramp and a rotating input, taken
// both ways: in closed form (the segment carries its complex form) and by the general path (the
// same real segment without it: balancing and Padé).  The reference is Van Loan's exponential of
// the unbalanced augmented matrix by Eigen's Padé, on MatrixXd.  Precision: 64 eps · max(1,
// ||M h||_1) of the largest entry, as test_closed_form_step.cpp derives it for the blocks (both
// sides are scaling and squaring, rounding that grows with log2 ||M h||).
#include "gyrobench/ode/problem.hpp"
#include "gyrobench/solvers/expm_limit.hpp"
#include "solvers/expm_propagator.hpp"

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

using namespace gyro;
using namespace gyro::detail::expm;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// u' = C u + g0 + g1 r (t - tb) + g2 cos W (t - tb) + g3 sin W (t - tb) on [tb, te]; `scale`
// varies C so that two segments' coefficients differ.
LtiSegment<4> segment(double tb, double te, bool closed, double scale = 1) {
  using cd = std::complex<double>;
  ComplexLtiSegment c;
  c.t_begin = tb;
  c.t_end = te;
  c.C = {{{cd(-0.01, 0.3) * scale, cd(0.02, 0)}, {cd(-0.05, 0), cd(-0.02, 0.1)}}};
  c.p = 4;
  c.gen[0] = {ComplexLtiSegment::Kind::constant, -1, 0, 1.0, 0, {cd(0.1, 0), cd(0, 0.2)}};
  c.gen[1] = {ComplexLtiSegment::Kind::constant, -1, 0, 0.5, 1, {cd(0, 0.03), cd(0.04, 0)}};
  c.gen[2] = {ComplexLtiSegment::Kind::constant, -1, 0, 1.0, 2, {cd(0.3, 0), cd(0, 0)}};
  c.gen[3] = {ComplexLtiSegment::Kind::constant, -1, 0, 0.0, 2, {cd(0, 0), cd(0.2, 0.1)}};
  set_ramp(c, 1, 0, 0.2);
  set_rotation(c, 2, 3, 0.7);
  LtiSegment<4> s = realified(c);
  if (!closed) s.complex.reset();
  return s;
}

// exp of the unbalanced augmented matrix [[A, G], [0, F]] h applied to (x, z).
Eigen::VectorXd van_loan(const LtiSegment<4>& s, double h, const Eigen::Vector4d& x, const Eigen::VectorXd& z,
                         double* norm = nullptr) {
  const Eigen::Index p = s.z0.size();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(4 + p, 4 + p);
  M.topLeftCorner(4, 4) = s.A * h;
  M.topRightCorner(4, p) = s.G * h;
  M.bottomRightCorner(p, p) = s.F * h;
  if (norm) *norm = M.cwiseAbs().colwise().sum().maxCoeff();
  Eigen::VectorXd y(4 + p);
  y << x, z;
  return M.exp() * y;
}

// The generators z (unscaled) of the propagator's current segment, all of them.
Eigen::VectorXd unscaled(const ExpmPropagator<4>& e) {
  const auto& ps = e.prepared();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(e.segment().z0.size());
  for (std::size_t c = 0; c < ps.kept.size(); ++c)
    z[ps.kept[c]] = e.generators()[static_cast<Eigen::Index>(c)] * ps.scale[static_cast<Eigen::Index>(c)];
  return z;
}

struct Fixture {
  explicit Fixture(std::vector<LtiSegment<4>> segs) { lti.segments = std::move(segs); }
  PiecewiseLti<4> lti;
  Workspace<4> ws;
  Counters counters;
};

}  // namespace

// Entered inside a segment, the generators are those of its start advanced by the time in it
// (1, 0.5 + 0.2 tau, cos 0.7 tau, sin 0.7 tau); entered at its start, no exponential is counted.
TEST(ExpmPropagator, EnterAdvancesTheGenerators) {
  for (bool closed : {true, false}) {
    Fixture f({segment(10, 20, closed)});
    ExpmPropagator<4> e(f.lti, f.ws, f.counters);
    e.start(10);
    EXPECT_EQ(f.counters.matrix_exponentials, 0);
    const double tau = 3;
    e.enter(0, 10 + tau);
    EXPECT_EQ(f.counters.matrix_exponentials, 1);
    const Eigen::VectorXd z = unscaled(e);
    const double want[] = {1, 0.5 + 0.2 * tau, std::cos(0.7 * tau), std::sin(0.7 * tau)};
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(z[j], want[j], 64 * kEps * 2.1) << "closed " << closed << " z" << j;
  }
}

// One step from the segment's start agrees with Van Loan's exponential, on both paths.
TEST(ExpmPropagator, OneStepAgreesWithVanLoan) {
  for (bool closed : {true, false})
    for (double h : {1e-3, 0.5, 7.0}) {
      Fixture f({segment(0, 10, closed)});
      ExpmPropagator<4> e(f.lti, f.ws, f.counters);
      e.start(0);
      const Eigen::Vector4d x0(0.01, -0.02, 0.005, 0.03);
      e.state() = x0;
      e.apply(e.step_matrices(h, h));
      double norm = 0;
      const Eigen::VectorXd y = van_loan(f.lti.segments[0], h, x0, f.lti.segments[0].z0, &norm);
      const double tol = 64 * kEps * std::max(1.0, norm) * y.cwiseAbs().maxCoeff();
      for (int i = 0; i < 4; ++i) EXPECT_NEAR(e.state()[i], y[i], tol) << "closed " << closed << " h " << h;
      EXPECT_EQ(f.counters.steps_accepted, 1);
    }
}

// A step length is computed once: again, or within the rounding of the times it is a difference
// of, it comes from the cache; a ninth length evicts the oldest; a step too long for one
// exponential is refused.
TEST(ExpmPropagator, StepMatricesAreCachedByLength) {
  Fixture f({segment(0, 1e6, true)});
  ExpmPropagator<4> e(f.lti, f.ws, f.counters);
  e.start(0);
  const StepMatrices<4>* a = &e.step_matrices(0.25, 1000);
  EXPECT_EQ(&e.step_matrices(0.25, 1000), a);
  EXPECT_EQ(&e.step_matrices(0.25 * (1 + kEps), 1000), a);  // a length off by one rounding
  EXPECT_EQ(f.counters.matrix_exponentials, 1);
  for (int k = 1; k <= 8; ++k) e.step_matrices(0.25 + k, 1000);
  EXPECT_EQ(f.counters.matrix_exponentials, 9);
  EXPECT_EQ(e.prepared().cache.size(), ExpmPropagator<4>::kCachedSteps);
  e.step_matrices(0.25, 1000);  // evicted: computed again
  EXPECT_EQ(f.counters.matrix_exponentials, 10);
  EXPECT_THROW(e.step_matrices(1e13, 1e13), SolverUsageError);  // |M h|_1 far beyond 1e12
}

// Segments are built in order, each once; equal coefficients share their exponentials, and
// different ones do not.
TEST(ExpmPropagator, LoadsInOrderAndSharesEqualCoefficients) {
  for (bool same : {true, false}) {
    std::vector<std::size_t> asked;
    PiecewiseLti<4> lti;
    lti.count = 4;
    lti.segment = [&](std::size_t i) {
      asked.push_back(i);
      const double t = static_cast<double>(i);
      return segment(t, t + 1, true, same ? 1.0 : 1.0 + 0.1 * t);
    };
    Workspace<4> ws;
    Counters counters;
    ExpmPropagator<4> e(lti, ws, counters);
    e.start(0);
    State<4> x{0.01, 0, 0, 0};
    const std::vector<double> ot{0.5, 1.5, 2.5, 3.5};
    std::vector<State<4>> ox(ot.size());
    e.advance(x, 0, 4, ot.data(), ot.size(), ox.data());
    EXPECT_EQ(asked, (std::vector<std::size_t>{0, 1, 2, 3}));
    // Steps of 0.5 s: one length for every segment when they are equal, else one per segment.
    EXPECT_EQ(counters.matrix_exponentials, same ? 1 : 4);
  }
}

// A run of equally spaced outputs (one step reused) lands on the same bits as stepping to each
// output alone: the run reuses the very matrices of the single steps, so any difference would be
// a step skipped or repeated.  Runs of an odd and of an even length (39 and 40 steps after the
// first output): the run takes its steps in pairs, and its last step may be the pair's first.
TEST(ExpmPropagator, EqualStepsEqualSingleSteps) {
  for (int n : {40, 41})
    for (bool closed : {true, false}) {
      std::vector<double> ot;
      for (int k = 1; k <= n; ++k) ot.push_back(0.125 * k);  // exact in binary
      State<4> x0{0.01, -0.02, 0.005, 0.03};
      Fixture run({segment(0, 10, closed)}), single({segment(0, 10, closed)});
      ExpmPropagator<4> a(run.lti, run.ws, run.counters), b(single.lti, single.ws, single.counters);
      a.start(0);
      b.start(0);
      std::vector<State<4>> xa(ot.size()), xb(ot.size());
      State<4> sa = x0, sb = x0;
      a.advance(sa, 0, 10, ot.data(), ot.size(), xa.data());
      double t = 0;
      for (std::size_t k = 0; k < ot.size(); ++k) {
        b.advance(sb, t, ot[k], nullptr, 0, nullptr);
        xb[k] = sb;
        t = ot[k];
      }
      b.advance(sb, t, 10, nullptr, 0, nullptr);  // on from the run's end: the state it left
      for (std::size_t k = 0; k < ot.size(); ++k)
        for (int i = 0; i < 4; ++i) ASSERT_EQ(xa[k][i], xb[k][i]) << "closed " << closed << " output " << k;
      for (int i = 0; i < 4; ++i) EXPECT_EQ(sa[i], sb[i]) << "closed " << closed << ", at the segment's end";
      EXPECT_EQ(run.counters.steps_accepted, single.counters.steps_accepted);
      EXPECT_EQ(run.counters.matrix_exponentials, 2);  // the output spacing, and the rest to 10
    }
}

// The segments must cover the outputs: one that begins after t0 is refused at the start, one
// that ends before the last output when the march reaches it, and a gap between two when the
// second is loaded.
TEST(ExpmPropagator, CoverageIsChecked) {
  {
    Fixture f({segment(1, 10, true)});
    ExpmPropagator<4> e(f.lti, f.ws, f.counters);
    EXPECT_THROW(e.start(0), SolverUsageError);
  }
  {
    Fixture f({segment(0, 10, true)});
    ExpmPropagator<4> e(f.lti, f.ws, f.counters);
    e.start(0);
    State<4> x{};
    const double ot[] = {5, 12};
    State<4> ox[2];
    EXPECT_THROW(e.advance(x, 0, 12, ot, 2, ox), SolverUsageError);
  }
  {
    Fixture f({segment(0, 5, true), segment(6, 10, true)});
    ExpmPropagator<4> e(f.lti, f.ws, f.counters);
    e.start(0);
    State<4> x{};
    EXPECT_THROW(e.advance(x, 0, 8, nullptr, 0, nullptr), SolverUsageError);
  }
  {
    PiecewiseLti<4> none;
    Workspace<4> ws;
    Counters c;
    EXPECT_THROW(ExpmPropagator<4>(none, ws, c), SolverUsageError);
  }
}

// The limit (gyrobench/solvers/expm_limit.hpp) counts the solve's own work: one closed-form step
// for each step length the solve takes (three segments of different coefficients, outputs every
// 0.75 s: the spacing and the partial steps at the segments' edges), one product for every step
// it takes, and every output written.  Its states are not the solution (it starts from a fixed x and
// z = 1), only its work is the solve's.
TEST(ExpmLimit, CountsTheSolvesStepsAndEveryOutput) {
  Problem<4> p;
  p.t0 = 0;
  p.x0 = {0.01, -0.02, 0.005, 0.03};
  std::vector<double> ts;
  for (int k = 0; k <= 40; ++k) ts.push_back(0.75 * k);  // 0 .. 30 s, exact in binary
  p.times = ts;
  PiecewiseLti<4> lti;
  lti.segments = {segment(0, 10, true, 1.0), segment(10, 21, true, 1.5), segment(21, 30, true, 2.0)};
  p.lti = lti;
  const ExpmLimit w = expm_limit(p);
  std::size_t counted = 0;
  for (std::size_t n : w.outputs_in) counted += n;
  EXPECT_EQ(counted, p.times.size());
  ASSERT_EQ(w.first_step.size(), 4u);

  Fixture f({lti.segments});
  ExpmPropagator<4> e(f.lti, f.ws, f.counters);
  e.start(0);
  std::vector<State<4>> xs(p.times.size());
  State<4> x = p.x0;
  e.advance(x, 0, 10, p.times.data() + 1, 13, xs.data() + 1);     // 0.75 .. 9.75
  e.advance(x, 10, 21, p.times.data() + 14, 14, xs.data() + 14);  // 10.5 .. 20.25
  e.advance(x, 21, 30, p.times.data() + 28, 13, xs.data() + 28);  // 21 .. 30
  EXPECT_EQ(static_cast<long>(w.step_h.size()), f.counters.matrix_exponentials);
  std::size_t steps = 0;
  for (std::size_t n : w.steps_in) steps += n;
  EXPECT_EQ(static_cast<long>(steps), f.counters.steps_accepted);

  std::vector<std::array<double, 4>> out(w.outputs, {NAN, NAN, NAN, NAN});
  const double sink = run_expm_limit(w, out.data());
  EXPECT_TRUE(std::isfinite(sink));
  for (std::size_t k = 0; k < out.size(); ++k)
    for (double v : out[k]) ASSERT_TRUE(std::isfinite(v)) << "output " << k << " not written";
}
