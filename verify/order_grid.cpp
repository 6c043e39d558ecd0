// The order rule's grid (order_grid.hpp).
#include "order_grid.hpp"

#include <algorithm>
#include <cmath>

namespace gyro::detail {

std::vector<std::pair<double, double>> pieces(const CaseRun& run) {
  const auto& ts = run.times();
  std::vector<std::pair<double, double>> p;
  double a = ts.front();
  for (double r : run.restarts()) {
    p.emplace_back(a, r);
    a = r;
  }
  p.emplace_back(a, ts.back());
  return p;
}

double common_piece_length(const std::vector<std::pair<double, double>>& ps, double span) {
  std::vector<double> lengths;
  for (const auto& [a, b] : ps) lengths.push_back(b - a);
  std::sort(lengths.begin(), lengths.end());
  double best = 0, best_cover = 0;
  for (std::size_t i = 0; i < lengths.size();) {
    std::size_t j = i;
    double cover = 0;
    while (j < lengths.size() && lengths[j] - lengths[i] <= 1e-9 * lengths[i]) cover += lengths[j++];
    if (cover > best_cover) best = lengths[i], best_cover = cover;
    i = j;
  }
  return best_cover >= 0.9 * span ? best : 0;
}

double coarsest_rung(double L, double D0) { return L > 0 ? L / std::ceil(L / D0 * (1 - 1e-12)) : D0; }

OrderGrid order_grid(const CaseRun& run, const std::vector<std::pair<double, double>>& ps, double D, double L) {
  const double span = run.times().back() - run.times().front();
  OrderGrid g;
  // A whole number of the coarsest rung, less one part in 1e9: an interval then holds its
  // 2^k steps of dt with a margin over the rounding of t += dt and of (t1 - t0) / dt, so that
  // neither a loop of steps of dt nor ceil((t1 - t0) / dt) adds a step of nothing (or a second
  // step of half the length) where the division came out a hair above the whole number.
  // No more outputs than the case's own grid has: where that grid is coarser than D, the spacing
  // is the multiple of D nearest above its spacing (every rung still divides it).  More outputs
  // would only add the rounding of a reference propagated from output to output (an expm
  // reference over 3781 outputs instead of 451 holds 3e-14 where rk4's finest rung is 2e-14).
  const double most = std::max<double>(10, static_cast<double>(run.times().size()));
  double m = std::max(1.0, std::ceil(span / D / most));
  // Where the pieces share a length of n rungs D, the fewest whole D that divide it and reach m:
  // their remainder is then nothing.
  const double n = L > 0 ? std::round(L / D) : 0;
  if (n >= 1 && std::abs(n * D - L) <= 1e-9 * L) {
    double k = m;
    while (k < n && std::fmod(n, k) != 0) ++k;
    m = std::min(k, n);
  }
  g.spacing = D * m * (1 - 1e-9);
  g.times.push_back(run.times().front());
  double rem = 0;
  for (const auto& [a, b] : ps) {
    // a + i spacing, short of b by more than rounding (a point within 1e-9 spacing is b itself).
    const double whole = std::floor((b - a) / g.spacing * (1 + 1e-12));
    for (double i = 1; i <= whole && a + i * g.spacing < b - 1e-9 * g.spacing; ++i)
      g.times.push_back(a + i * g.spacing);
    g.times.push_back(b);
    // A remainder of the spacing's margin alone (a piece of whole spacings) is no remainder.
    const double tail = (b - a) - whole * g.spacing;
    if (tail > 1e-8 * (b - a)) rem += tail;
  }
  g.times.erase(std::unique(g.times.begin(), g.times.end()), g.times.end());
  g.remainder_share = span > 0 ? rem / span : 0;
  return g;
}

}  // namespace gyro::detail
