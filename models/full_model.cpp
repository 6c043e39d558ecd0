#include "gyrobench/models/full_model.hpp"
#include "gyrobench/ode/error.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <numeric>

namespace gyro::roitenberg {

namespace {

// B maps the forcing f of (2.12) into the accelerations: the rows of f_δ/a, −f_γ/b, f_β/c2,
// −f_α/c1 in the equations of (2.11) above.
Eigen::Matrix<double, 8, 4> forcing_map(const Inertia& in) {
  Eigen::Matrix<double, 8, 4> B = Eigen::Matrix<double, 8, 4>::Zero();
  B(4 + ALPHA, DELTA) = 1.0 / in.a;
  B(4 + BETA, GAMMA) = -1.0 / in.b;
  B(4 + GAMMA, BETA) = 1.0 / in.c2;
  B(4 + DELTA, ALPHA) = -1.0 / in.c1;
  return B;
}

}  // namespace

Jacobian<8> full_system_matrix(const VerticalParams& p, const Inertia& in, double w) {
  Jacobian<8> A = Jacobian<8>::Zero();
  for (int i = 0; i < 4; ++i) A(i, 4 + i) = 1.0;  // x' = u
  const int da = 4 + ALPHA, db = 4 + BETA, dg = 4 + GAMMA, dd = 4 + DELTA;
  // a α'' = −kα − ωγ − sδ − δ'
  A(da, ALPHA) = -p.k / in.a;
  A(da, GAMMA) = -w / in.a;
  A(da, DELTA) = -p.s / in.a;
  A(da, dd) = -1.0 / in.a;
  // b β'' = −kβ − ωδ + sγ + γ'
  A(db, BETA) = -p.k / in.b;
  A(db, DELTA) = -w / in.b;
  A(db, GAMMA) = p.s / in.b;
  A(db, dg) = 1.0 / in.b;
  // c2 γ'' = −ωα − rγ − β'
  A(dg, ALPHA) = -w / in.c2;
  A(dg, GAMMA) = -p.r * in.gamma_spring / in.c2;
  A(dg, db) = -1.0 / in.c2;
  // c1 δ'' = −ωβ − rδ + α'
  A(dd, BETA) = -w / in.c1;
  A(dd, DELTA) = -p.r / in.c1;
  A(dd, da) = 1.0 / in.c1;
  return A;
}

namespace {

// The start on the slow invariant subspace: y0 = y* + Re(V_s c), with y* the equilibrium of
// y' = A y + B f (f constant), V_s the eigenvectors of the 4 eigenvalues of smallest modulus
// (the precession modes; the other 4 are the nutation, |λ| ~ 1/μ), and c chosen so that the
// positions of y0 are x0.  The conjugate-closed selection makes Re() exact up to rounding.
State8 slow_start(const Jacobian<8>& A, const Eigen::Matrix<double, 8, 1>& Bf, const State4& x0) {
  const Eigen::Matrix<double, 8, 1> ystar = -A.partialPivLu().solve(Bf);
  Eigen::EigenSolver<Jacobian<8>> es(A);
  std::array<int, 8> idx;
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(),
            [&](int i, int j) { return std::abs(es.eigenvalues()[i]) < std::abs(es.eigenvalues()[j]); });
  Eigen::Matrix<std::complex<double>, 8, 4> Vs;
  for (int c = 0; c < 4; ++c) Vs.col(c) = es.eigenvectors().col(idx[c]);
  Eigen::Matrix<std::complex<double>, 4, 1> rhs;
  for (int i = 0; i < 4; ++i) rhs[i] = x0[i] - ystar[i];
  const Eigen::Matrix<std::complex<double>, 4, 1> coef = Vs.topRows(4).fullPivLu().solve(rhs);
  const Eigen::Matrix<double, 8, 1> y = ystar + (Vs * coef).real();
  State8 out;
  for (int i = 0; i < 8; ++i) out[i] = y[i];
  return out;
}

}  // namespace

Problem<8> make_full_problem(const VerticalParams& p, const Inertia& in, std::shared_ptr<const SegmentManoeuvre> m,
                             const State4& x0, std::vector<double> times, Start start) {
  if (!(in.a > 0 && in.b > 0 && in.c1 > 0 && in.c2 > 0))
    throw InputError("(2.11): the inertia terms A, B, C1, C2 must be > 0");
  // A speed step is an impulse in (2.11)'s forcing: the nutation's response to it is not the
  // precession's jump of γ, and this model has no jump of its own.
  if (!m->speed_jumps().empty())
    throw InputError(
        "(2.11): a manoeuvre with an instantaneous speed change is not supported; "
        "give the acceleration a duration");
  // The precession model supplies f(t) = rhs(0, t) and f'(t) = ∂f/∂t at x = 0.
  auto prec = std::make_shared<PrecessionModel>(p, m);
  const Eigen::Matrix<double, 8, 4> B = forcing_map(in);
  Problem<8> pr;
  // f and J on the piece that holds `mid` (NaN: the segment that holds t), as for (2.12).
  auto rhs = [prec, B, p, in](const State8& y, State8& dy, double t, double mid) {
    State4 f, zero{};
    prec->rhs(zero, f, t, mid);
    const double w = prec->inputs(t, mid).omega;  // ω enters A; constant within a piece
    Eigen::Map<const Eigen::Matrix<double, 8, 1>> yv(y.data());
    Eigen::Map<Eigen::Matrix<double, 8, 1>> dv(dy.data());
    Eigen::Map<const Eigen::Matrix<double, 4, 1>> fv(f.data());
    dv = full_system_matrix(p, in, w) * yv + B * fv;
  };
  auto jac = [prec, B, p, in](const State8& y, Jacobian<8>& J, double t, State8& dfdt, double mid) {
    State4 zero{}, f_t;
    Jacobian<4> J4;
    prec->jacobian(zero, J4, t, f_t, mid);  // at x = 0 its ∂f/∂t is the forcing's derivative
    // J4 = A(ω) of (2.12): its (α, β) entry is ω.
    J = full_system_matrix(p, in, J4(ALPHA, BETA));
    Eigen::Map<Eigen::Matrix<double, 8, 1>> d(dfdt.data());
    Eigen::Map<const Eigen::Matrix<double, 4, 1>> fv(f_t.data());
    d = B * fv;  // segment manoeuvres: ω' = 0 inside a piece, so A(ω(t)) has no t-derivative
    (void)y;
  };
  constexpr double whole = PrecessionModel::kWholeLine;
  pr.rhs = [rhs](const State8& y, State8& dy, double t) { rhs(y, dy, t, whole); };
  pr.jacobian = [jac](const State8& y, Jacobian<8>& J, double t, State8& dfdt) { jac(y, J, t, dfdt, whole); };
  pr.piece = pieces_by_midpoint<8>(rhs, jac);
  pr.t0 = m->t0();
  pr.breakpoints = m->boundaries();
  pr.times = std::move(times);
  if (start == Start::precession_velocity) {
    // Initial velocities of the precession motion through x0.
    State4 v0;
    PrecessionModel(p, m).rhs(x0, v0, pr.t0);
    for (int i = 0; i < 4; ++i) {
      pr.x0[i] = x0[i];
      pr.x0[4 + i] = v0[i];
    }
  } else {
    const auto& s0 = m->segments().front();
    if (s0.accel != 0 || s0.turn_rate != 0 || s0.roll_amp != 0)
      throw InputError("(2.11): the slow-manifold start needs constant inputs (fixed base or straight run)");
    State4 f, zero{};
    PrecessionModel(p, m).rhs(zero, f, pr.t0);
    Eigen::Map<const Eigen::Matrix<double, 4, 1>> fv(f.data());
    pr.x0 = slow_start(full_system_matrix(p, in, 0.0), B * fv, x0);
  }
  // lti form: the precession segments' generators, mapped by B; A8 per segment.
  const double t_end = pr.times.empty() ? pr.t0 : pr.times.back();
  const PiecewiseLti<4> l4 = lti_form(p, *m, std::max(t_end, pr.t0));
  PiecewiseLti<8> l8;
  for (const auto& s4 : l4.segments) {
    LtiSegment<8> s8;
    s8.t_begin = s4.t_begin;
    s8.t_end = s4.t_end;
    s8.A = full_system_matrix(p, in, s4.A(ALPHA, BETA));
    s8.G = B * s4.G;
    s8.F = s4.F;
    s8.z0 = s4.z0;
    s8.scale_group = s4.scale_group;
    l8.segments.push_back(std::move(s8));
  }
  pr.lti = std::move(l8);
  return pr;
}

}  // namespace gyro::roitenberg
