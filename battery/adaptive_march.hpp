// An adaptive march for the battery: odeint's Dormand–Prince 5(4) error stepper under a PI step
// controller written here (Gustafsson 1991; Hairer & Wanner II, §IV.2, (2.43c)), with the ways
// of being wrong the battery needs as switches — an error norm that drops atol, outputs filled
// by straight lines between steps instead of landing on them.
#pragma once

#include "march.hpp"

namespace gyro::battery {

struct AdaptiveFlaws {
  bool drop_atol = false;       // err = |e| / (rtol |x|): a controller that never heard of atol
  bool linear_outputs = false;  // step over output times and join the steps by straight lines
};

template <int N>
SolveResult<N> march_pi_dopri5(const Problem<N>& p, const SolverOptions& opt, AdaptiveFlaws flaws = {}) {
  using S = State<N>;
  return by_pieces<N>(p, opt, [&](Piece<N>& q) {
    const PieceSystem<N>& sys = q.sys;
    S& x = q.x;
    const double a = q.a, b = q.b;
    const double* ot = q.ot;
    const std::size_t n_out = q.n_out;
    S* ox = q.ox;
    odeint::runge_kutta_dopri5<S> st;
    S dxdt, xn, dxn, xerr;
    sys(x, dxdt, a);
    double t = a, h = opt.dt_initial > 0 ? opt.dt_initial : (b - a) * 1e-3, err_prev = 1e-4;
    std::size_t k = 0;
    const std::vector<double> stops = piece_stops(b, ot, n_out);
    while (t < b) {
      // Land on the next output time (or only on b, when outputs are interpolated).
      const double target = flaws.linear_outputs ? b : stops[k];
      const bool last = h >= target - t;
      const double hs = last ? target - t : h;
      q.budget.spend();
      st.do_step(sys, x, dxdt, t, xn, dxn, hs, xerr);
      double err = 0;
      for (int i = 0; i < N; ++i) {
        const double big = std::max(std::abs(x[i]), std::abs(xn[i]));
        const double sc = flaws.drop_atol ? opt.rtol * big : opt.atol + opt.rtol * big;
        err = std::max(err, std::abs(xerr[i]) / sc);
      }
      if (!std::isfinite(err)) err = 1e10;  // a zero scale: reject and shrink
      // PI control: exponents 0.7/5 and 0.4/5, safety 0.9, growth within [0.2, 5].
      const double fac = err == 0 ? 5.0 : 0.9 * std::pow(err, -0.14) * std::pow(err_prev, 0.08);
      const double grow = std::min(5.0, std::max(0.2, fac));
      if (err > 1) {
        ++q.counters.steps_rejected;
        h = hs * std::min(1.0, grow);
        continue;
      }
      ++q.counters.steps_accepted;
      const double t_new = last ? target : t + hs;
      for (; k < n_out && ot[k] <= t_new; ++k) {
        if (!flaws.linear_outputs && ot[k] != t_new) break;
        const double w = (ot[k] - t) / (t_new - t);
        for (int i = 0; i < N; ++i) ox[k][i] = (1 - w) * x[i] + w * xn[i];
      }
      x = xn;
      dxdt = dxn;
      t = t_new;
      err_prev = std::max(err, 1e-4);
      h = last ? std::max(h, hs * grow) : hs * grow;
    }
  });
}

}  // namespace gyro::battery
