// Building claims: a ladder claim (the error of an approximation at a sequence of values of its
// small parameter, the fitted log–log order beside the expected one) and a check claim (a
// statement confirmed by one computed measure against its bound).
#pragma once

#include "gyrobench/verification/case.hpp"
#include "gyrobench/verification/metrics.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

namespace gyro {

// Order within this of the expected one: the claim holds.  The ladders span a factor 16 in
// the small parameter, so 0.2 separates "order p" from the next half-order cleanly while
// allowing for the higher-order terms still visible at the coarse end.
inline constexpr double kClaimOrderTol = 0.2;

// Errors below this carry no order information (double rounding of the truth).
inline constexpr double kClaimFloor = 1e-13;

inline ClaimResult ladder_claim(std::string name, std::string statement, std::string truth, double expected,
                                const std::vector<double>& params, const std::function<double(double)>& rel_error,
                                const char* param_name, std::string source = {}) {
  ClaimResult c;
  c.source = std::move(source);
  c.name = std::move(name);
  c.statement = std::move(statement);
  c.truth = std::move(truth);
  c.expected = expected;
  c.ladder_parameter = param_name;
  c.bound = kClaimOrderTol;
  std::vector<double> xs, ys;
  for (double x : params) {
    const double e = rel_error(x);
    c.ladder.push_back({x, e});
    if (e > kClaimFloor) {
      xs.push_back(x);
      ys.push_back(e);
    }
  }
  std::string buf;
  if (xs.size() >= 3) {
    // The order is fitted on the three finest rungs, the asymptotic range; the coarse end
    // starts at the paper's parameters, where higher-order terms may still show (the
    // whole-ladder slope is reported beside it).
    const std::vector<double> fx(xs.end() - 3, xs.end()), fy(ys.end() - 3, ys.end());
    c.observed = loglog_slope(fx, fy);
    c.holds = std::abs(*c.observed - expected) <= kClaimOrderTol;
    buf = fmt::format(
        "observed order {:.3f} (expected {:.0f}; whole ladder {:.2f}); rel error {:.2e} at {} = {:.3g}, {:.2e} at "
        "{:.3g}",
        *c.observed, expected, loglog_slope(xs, ys), c.ladder.front().second, param_name, c.ladder.front().first,
        c.ladder.back().second, c.ladder.back().first);
  } else {
    c.holds = false;
    buf = fmt::format("error at the rounding floor on most rungs: no order measurable");
  }
  c.detail = buf;
  c.status = c.holds ? "approximation" : "deviates";
  std::string pr, co;
  pr = fmt::format("approximation, error O(({})^{:.0f})", param_name, expected);
  if (c.observed)
    co = fmt::format("order {:.2f}; rel error {:.2e} at {} = {:.3g}", *c.observed, c.ladder.front().second, param_name,
                     c.ladder.front().first);
  else
    co = fmt::format("no measurable order");
  c.printed = pr;
  c.computed = co;
  return c;
}

// A printed number against the computed one.  Holds within the printed rounding `tol`.
inline ClaimResult number_claim(std::string name, std::string source, std::string statement, std::string truth,
                                double printed, double computed, double tol, const char* unit,
                                std::string detail = {}) {
  ClaimResult c;
  c.name = std::move(name);
  c.source = std::move(source);
  c.statement = std::move(statement);
  c.truth = std::move(truth);
  c.expected = printed;
  c.observed = computed;
  c.bound = tol;
  c.holds = std::abs(computed - printed) <= tol;
  c.rel_diff = printed != 0 ? (computed - printed) / std::abs(printed) : computed;
  std::string buf;
  buf = fmt::format("{:.6g}{}", printed, unit);
  c.printed = buf;
  buf = fmt::format("{:.6g}{}", computed, unit);
  c.computed = buf;
  c.status = c.holds ? "confirmed" : "deviates";
  c.detail = detail.empty() ? "printed " + c.printed + ", computed " + c.computed : std::move(detail);
  return c;
}

// x0, x0/2, ..., x0/2^(n-1)
inline std::vector<double> halving(double x0, int n = 5) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(x0 / std::pow(2.0, i));
  return v;
}

// A statement the harness confirms by computation (status confirmed, or deviates when not).
inline ClaimResult check_claim(std::string name, std::string source, std::string statement, std::string truth,
                               std::string printed, double measured, double bound, std::string computed) {
  ClaimResult c;
  c.name = std::move(name);
  c.source = std::move(source);
  c.statement = std::move(statement);
  c.truth = std::move(truth);
  c.printed = std::move(printed);
  c.computed = std::move(computed);
  c.expected = 0.0;
  c.observed = measured;
  c.bound = bound;
  c.holds = measured <= bound;
  c.status = c.holds ? "confirmed" : "deviates";
  std::string buf;
  buf = fmt::format("measured {:.2e} (bound {:.0e})", measured, bound);
  c.detail = buf;
  return c;
}

}  // namespace gyro
