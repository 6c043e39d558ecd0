#include "gyrobench/models/worst_case_manoeuvre.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace gyro::roitenberg {

// The first reversal index with σ_n > 0.  (7.28) counts from n = 1, which presumes
// π − ε − λ > 0; when ε + λ > π (possible for kr < ν²) σ_1 is negative and the sequence starts
// at n = 2.
int first_reversal(const WorstCase& w) { return reversal_sigma(w, 1) > 0 ? 1 : 2; }

// The worst-case manoeuvre for evaluation at T: v = ±v_m e^{iχ}, reversing at T − σ_n for
// N consecutive n from first_reversal, the signs alternating so that every reversal adds to
// W(T) (conditions 1–4 of §7); optionally one more reversal at T itself.
VelocityHistory worst_history(const WorstCaseSetup& s, int N, double T, bool end_reversal) {
  // Jump n (at σ_n) contributes −A e^{−sσ_n/2} cos(qσ_n + ε) Δ_n, cos(qσ_n + ε) = cos(nπ − λ)
  // = (−1)^n cos λ: with Δ_n = 2 v_m (−1)^(n+1) e^{iχ} all terms are +2A v_m cos λ e^{...} e^{iχ}.
  // The velocity after jump n is then v_m (−1)^(n+1) e^{iχ}, before it its negative.
  const cplx dir = std::polar(1.0, s.chi);
  const int n0 = first_reversal(s.wc), n1 = n0 + N - 1;
  auto after = [&](int n) { return s.vm * (n % 2 ? 1.0 : -1.0) * dir; };
  std::vector<Leg> legs;
  auto leg = [&](double t, cplx v) { legs.push_back({t, v.real(), v.imag(), 0, 0}); };
  leg(0.0, -after(n1));  // before the earliest jump
  for (int n = n1; n >= n0; --n) leg(T - reversal_sigma(s.wc, n), after(n));
  if (end_reversal) leg(T, -after(n0));
  return VelocityHistory(std::move(legs));
}

// W(t), Θ(t) by the Duhamel solution (7.19): a sum of impulse responses over the jumps.
std::array<cplx, 2> duhamel(const WorstCaseSetup& s, const VelocityHistory& h, double t) {
  cplx W = 0, Th = 0;
  for (const auto& [tj, d] : h.jumps())
    if (tj <= t) {
      W += kernel_W(s.bp, t - tj) * d;
      Th += kernel_Theta(s.bp, t - tj) * d;
    }
  return {W, Th};
}

State<4> geographic_state(const WorstCaseSetup& s, const VelocityHistory& h, double t) {
  const auto wt = duhamel(s, h, t);
  State<4> x = no_deviation_state(s.gp, h.velocity(t));
  x[0] += wt[0].real();
  x[1] += wt[0].imag();
  x[2] += wt[1].real();
  x[3] += wt[1].imag();
  return x;
}

}  // namespace gyro::roitenberg
