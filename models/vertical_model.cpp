#include "gyrobench/models/vertical_model.hpp"
#include "gyrobench/ode/error.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>

namespace gyro::roitenberg {

using cd = std::complex<double>;
static constexpr cd I{0.0, 1.0};

PrecessionModel::PrecessionModel(VerticalParams p, SmoothManoeuvre inputs, Form form)
    : p_(p), in_(std::move(inputs)), form_(form) {
  if (!in_) throw InputError("precession model needs an input history");
}

PrecessionModel::PrecessionModel(VerticalParams p, std::shared_ptr<const SegmentManoeuvre> inputs, Form form)
    : p_(p), seg_(std::move(inputs)), form_(form) {
  if (!seg_) throw InputError("precession model needs an input history");
}

InputSample PrecessionModel::inputs(double t, double mid) const {
  if (seg_) return std::isnan(mid) ? seg_->at(t) : seg_->at(t, mid);
  return in_(t);
}

void PrecessionModel::rhs(const State4& x, State4& dxdt, double t, double mid) const {
  const InputSample in = inputs(t, mid);
  const double s = p_.s, k = p_.k, r = p_.r, g = p_.g, w = in.omega;
  const double c = earth_rate_term(p_, in.latitude);
  const double inv_R = 1.0 / p_.R;  // 0 when R = +inf
  if (form_ == Form::real) {
    const double a = x[ALPHA], b = x[BETA], gm = x[GAMMA], d = x[DELTA];
    // Roitenberg (2.12), each line solved for the derivative; rolling term of (4.1).
    dxdt[DELTA] = -s * d - k * a - w * gm - k * in.v * w / g + k * in.roll;
    dxdt[ALPHA] = r * d + w * b - c * std::cos(in.psi);
    dxdt[GAMMA] = -s * gm + k * b + w * d - k * in.v_dot / g;
    dxdt[BETA] = -r * gm - w * a - c * std::sin(in.psi) - in.v * inv_R;
  } else {
    // Roitenberg (6.3)/(7.1) with the rolling term: w = α + iβ, θ = γ + iδ.
    const cd wv{x[ALPHA], x[BETA]}, th{x[GAMMA], x[DELTA]};
    const cd dw = -I * w * wv - I * r * th - c * std::exp(I * in.psi) - I * in.v * inv_R;
    const cd dth = -I * w * th - s * th - I * k * wv - (k / g) * (in.v_dot + I * in.v * w) + I * k * in.roll;
    dxdt[ALPHA] = dw.real();
    dxdt[BETA] = dw.imag();
    dxdt[GAMMA] = dth.real();
    dxdt[DELTA] = dth.imag();
  }
}

Jacobian<4> system_matrix(const VerticalParams& p, double w) {
  Jacobian<4> A = Jacobian<4>::Zero();
  // Rows: α', β', γ', δ' of (2.12).
  A(ALPHA, BETA) = w;
  A(ALPHA, DELTA) = p.r;
  A(BETA, ALPHA) = -w;
  A(BETA, GAMMA) = -p.r;
  A(GAMMA, BETA) = p.k;
  A(GAMMA, GAMMA) = -p.s;
  A(GAMMA, DELTA) = w;
  A(DELTA, ALPHA) = -p.k;
  A(DELTA, GAMMA) = -w;
  A(DELTA, DELTA) = -p.s;
  return A;
}

void PrecessionModel::jacobian(const State4& x, Jacobian<4>& J, double t, State4& dfdt, double mid) const {
  const InputSample in = inputs(t, mid);
  J = system_matrix(p_, in.omega);
  const double k = p_.k, g = p_.g, w = in.omega, wd = in.omega_dot;
  const double c = earth_rate_term(p_, in.latitude);
  const double inv_R = 1.0 / p_.R;
  // ∂f/∂t = A'(t) x + b'(t), with ψ' = −ω (6.4).  Same in both forms: they are one system.
  dfdt[ALPHA] = wd * x[BETA] - c * w * std::sin(in.psi);
  dfdt[BETA] = -wd * x[ALPHA] + c * w * std::cos(in.psi) - in.v_dot * inv_R;
  dfdt[GAMMA] = wd * x[DELTA] - k * in.v_ddot / g;
  dfdt[DELTA] = -wd * x[GAMMA] - k * (in.v_dot * w + in.v * wd) / g + k * in.roll_dot;
}

namespace {

// Generators of one segment: index of each in z, and the exosystem F.
struct Generators {
  int n = 0;
  int one = -1, tau = -1, cw = -1, sw = -1, cm = -1, sm = -1;
  decltype(LtiSegment<4>::F) F;
  decltype(LtiSegment<4>::z0) z0;
  std::array<int, kMaxLtiGenerators> group{};
};

Generators generators(double omega, double roll_freq, bool rolling) {
  Generators gen;
  gen.one = gen.n++;
  gen.tau = gen.n++;
  if (omega != 0) {
    gen.cw = gen.n++;
    gen.sw = gen.n++;
  }
  if (rolling) {
    gen.cm = gen.n++;
    gen.sm = gen.n++;
  }
  gen.F.setZero(gen.n, gen.n);
  gen.z0.setZero(gen.n);
  gen.z0[gen.one] = 1;
  gen.F(gen.tau, gen.one) = 1;  // dτ/dt = 1
  gen.group[gen.tau] = 1;
  auto rotation = [&](int c, int s, double W, int grp) {
    gen.z0[c] = 1;
    gen.F(c, s) = -W;  // (cos Wτ)' = −W sin Wτ
    gen.F(s, c) = W;   // (sin Wτ)' =  W cos Wτ
    gen.group[c] = gen.group[s] = grp;
  };
  if (gen.cw >= 0) rotation(gen.cw, gen.sw, omega, 2);
  if (gen.cm >= 0) rotation(gen.cm, gen.sm, roll_freq, 3);
  return gen;
}

}  // namespace

namespace {

LtiSegment<4> lti_segment(const VerticalParams& p, const SegmentManoeuvre& m, std::size_t i, double t_end, Form form) {
  const auto& segs = m.segments();
  const double inv_R = 1.0 / p.R;
  const double k = p.k, r = p.r, s = p.s, g = p.g;
  {
    const double tb = m.segment_start(i);
    const double te = i + 1 < segs.size() ? std::min(m.segment_start(i + 1), t_end) : t_end;
    const auto& sg = segs[i];
    const double c = earth_rate_term(p, sg.latitude);
    const double w = sg.turn_rate, j = sg.accel;
    const double vs = m.speed_at_start(i), ps = m.course_at_start(i);
    const bool rolling = sg.roll_amp != 0 && sg.roll_freq != 0;
    const Generators gen = generators(w, sg.roll_freq, rolling);
    LtiSegment<4> seg;
    seg.t_begin = tb;
    seg.t_end = te;
    seg.F = gen.F;
    seg.z0 = gen.z0;
    seg.scale_group = gen.group;
    seg.G.setZero(4, gen.n);
    // cos ψ and sin ψ over the segment: ψ = ψs − ωτ.
    //   cos ψ = cos ψs cos ωτ + sin ψs sin ωτ,   sin ψ = sin ψs cos ωτ − cos ψs sin ωτ.
    const int cw = gen.cw >= 0 ? gen.cw : gen.one;  // ω = 0: cos ωτ = 1
    // Rolling: sin m(tb + τ) = sin m tb cos mτ + cos m tb sin mτ.
    const double ra = rolling ? sg.roll_amp : 0.0;
    const double rs = rolling ? std::sin(sg.roll_freq * tb) : 0.0;
    const double rc = rolling ? std::cos(sg.roll_freq * tb) : 0.0;
    if (form == Form::real) {
      seg.A = system_matrix(p, w);
      // Right-hand sides of (2.12) with v = vs + jτ, v' = j.
      seg.G(ALPHA, cw) += -c * std::cos(ps);
      if (gen.sw >= 0) seg.G(ALPHA, gen.sw) += -c * std::sin(ps);
      seg.G(BETA, cw) += -c * std::sin(ps);
      if (gen.sw >= 0) seg.G(BETA, gen.sw) += c * std::cos(ps);
      seg.G(BETA, gen.one) += -vs * inv_R;
      seg.G(BETA, gen.tau) += -j * inv_R;
      seg.G(GAMMA, gen.one) += -k * j / g;
      seg.G(DELTA, gen.one) += -k * w * vs / g;
      seg.G(DELTA, gen.tau) += -k * w * j / g;
      if (rolling) {
        seg.G(DELTA, gen.cm) += k * ra * rs;
        seg.G(DELTA, gen.sm) += k * ra * rc;
      }
    } else {
      // From (6.3)/(7.1): complex 2x2 system on (w, θ), realified (a + ib ↦ [[a, −b], [b, a]]).
      Eigen::Matrix2cd Ac;
      Ac << -I * w, -I * r, -I * k, -I * w - s;
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
          seg.A(2 * a, 2 * b) = Ac(a, b).real();
          seg.A(2 * a, 2 * b + 1) = -Ac(a, b).imag();
          seg.A(2 * a + 1, 2 * b) = Ac(a, b).imag();
          seg.A(2 * a + 1, 2 * b + 1) = Ac(a, b).real();
        }
      Eigen::MatrixXcd Gc = Eigen::MatrixXcd::Zero(2, gen.n);
      // −c e^{iψ}, e^{iψ} = e^{iψs}(cos ωτ − i sin ωτ)
      const cd e = std::exp(I * ps);
      Gc(0, cw) += -c * e;
      if (gen.sw >= 0) Gc(0, gen.sw) += I * c * e;
      Gc(0, gen.one) += -I * vs * inv_R;
      Gc(0, gen.tau) += -I * j * inv_R;
      // −(k/g)(v' + i v ω) + i k (ϑ/g) sin mt
      Gc(1, gen.one) += -(k / g) * (j + I * vs * w);
      Gc(1, gen.tau) += -(k / g) * (I * j * w);
      if (rolling) {
        Gc(1, gen.cm) += I * k * ra * rs;
        Gc(1, gen.sm) += I * k * ra * rc;
      }
      for (int col = 0; col < gen.n; ++col) {
        seg.G(ALPHA, col) = Gc(0, col).real();
        seg.G(BETA, col) = Gc(0, col).imag();
        seg.G(GAMMA, col) = Gc(1, col).real();
        seg.G(DELTA, col) = Gc(1, col).imag();
      }
    }
    // Both forms are (6.3) realified in the pairing (α + iβ, γ + iδ): (2.12) by its equations'
    // pairs, (6.3)/(7.1) by construction.  The generators' kinds are those generators() couples.
    ComplexLtiSegment cs = paired(seg);
    set_ramp(cs, gen.tau, gen.one, 1.0);
    if (gen.cw >= 0) set_rotation(cs, gen.cw, gen.sw, w);
    if (gen.cm >= 0) set_rotation(cs, gen.cm, gen.sm, sg.roll_freq);
    seg.complex = cs;
    return seg;
  }
}

// The segments lti_form holds: those that start before t_end (at least the first).
std::size_t lti_count(const SegmentManoeuvre& m, double t_end) {
  std::size_t n = 1;
  while (n < m.segments().size() && m.segment_start(n) < t_end) ++n;
  return n;
}

}  // namespace

PiecewiseLti<4> lti_form(const VerticalParams& p, const SegmentManoeuvre& m, double t_end, Form form) {
  PiecewiseLti<4> out;
  for (std::size_t i = 0, n = lti_count(m, t_end); i < n; ++i)
    out.segments.push_back(lti_segment(p, m, i, t_end, form));
  return out;
}

PiecewiseLti<4> lti_form(const VerticalParams& p, std::shared_ptr<const SegmentManoeuvre> m, double t_end, Form form) {
  PiecewiseLti<4> out;
  out.count = lti_count(*m, t_end);
  out.segment = [p, m, t_end, form](std::size_t i) { return lti_segment(p, *m, i, t_end, form); };
  return out;
}

namespace {

template <class Inputs>
Problem<4> base_problem(const VerticalParams& p, Inputs in, const State4& x0, std::vector<double> times, Form form) {
  auto model = std::make_shared<PrecessionModel>(p, std::move(in), form);
  Problem<4> pr;
  pr.rhs = [model](const State4& x, State4& dx, double t) { model->rhs(x, dx, t); };
  pr.jacobian = [model](const State4& x, Jacobian<4>& J, double t, State4& dfdt) { model->jacobian(x, J, t, dfdt); };
  if (model->piecewise())
    pr.piece =
        pieces_by_midpoint<4>([model](const State4& x, State4& dx, double t, double mid) { model->rhs(x, dx, t, mid); },
                              [model](const State4& x, Jacobian<4>& J, double t, State4& dfdt, double mid) {
                                model->jacobian(x, J, t, dfdt, mid);
                              });
  pr.x0 = x0;
  pr.times = std::move(times);
  pr.t0 = 0.0;
  return pr;
}

}  // namespace

Problem<4> make_problem(const VerticalParams& p, std::shared_ptr<const SegmentManoeuvre> m, const State4& x0,
                        std::vector<double> times, Form form) {
  Problem<4> pr = base_problem(p, m, x0, std::move(times), form);
  pr.t0 = m->t0();
  pr.breakpoints = m->boundaries();
  // Roitenberg (2.12): γ' = … − k v'/g, so a speed step Δv makes γ jump by −k Δv/g (the limit of
  // (5.6)–(5.9) as the acceleration's duration goes to 0); the other equations see v only, not v'.
  for (const auto& [t, dv] : m->speed_jumps()) {
    State4 d{};
    d[GAMMA] = -p.k * dv / p.g;
    pr.jumps.push_back({t, d});
  }
  const double t_end = pr.times.empty() ? pr.t0 : pr.times.back();
  pr.lti = lti_form(p, m, std::max(t_end, pr.t0), form);  // segments built as the solver reaches them
  return pr;
}

Problem<4> make_problem(const VerticalParams& p, SmoothManoeuvre m, const State4& x0, std::vector<double> times,
                        Form form) {
  Problem<4> pr = base_problem(p, std::move(m), x0, std::move(times), form);
  pr.lti_absent_reason = "the manoeuvre is a general smooth input, not constant-coefficient segments";
  return pr;
}

}  // namespace gyro::roitenberg
