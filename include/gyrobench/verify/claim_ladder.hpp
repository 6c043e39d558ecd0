// Building claims: a ladder claim (the error of an approximation at a sequence of values of its
// small parameter, the fitted log–log order beside the expected one) and a check claim (a
// statement confirmed by one computed measure against its bound).
#pragma once

#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>

namespace gyro {

// Order within this of the expected one: the claim holds.  The ladders span a factor 16 in
// the small parameter, so 0.2 separates "order p" from the next half-order cleanly while
// allowing for the higher-order terms still visible at the coarse end.
inline constexpr double kClaimOrderTol = 0.2;

// Errors below this carry no order information (double rounding of the truth).
inline constexpr double kClaimFloor = 1e-13;

// The judging rule for an asymptotic claim.  An approximation "with error O(x^p)"
// has, relative to the quantity it describes, an error c x^p + o(x^p) with a leading
// coefficient c of order one: the formula is then useful wherever x is small.  So at the finest
// rung x_f the error relative to the quantity's scale must be at most
//   bound = min(kClaimSmall, kClaimLeadCoef x_f^p),
// and the observed order must be p within kClaimOrderTol.  kClaimLeadCoef = 4 pi^2: the claims'
// coefficients come from phases of up to one period, 2 pi, squared at order 2 (a fast
// circulation's gyros over one circulation: c = 10.4); a coefficient beyond that means the error
// reaches the quantity itself before x is small (the same gyros over four circulations: c = 158,
// an error of 93% at the paper's x = 0.1).  kClaimSmall = 0.1: at the finest rung (the paper's x
// over 16) the formula is within a tenth of the quantity.  A right order with an error as large
// as the quantity fails the bound; an error that shrinks at the wrong rate fails the order.
inline constexpr double kClaimLeadCoef = 4 * std::numbers::pi * std::numbers::pi;
inline constexpr double kClaimSmall = 0.1;

inline double ladder_error_bound(double finest, double expected_order) {
  return std::min(kClaimSmall, kClaimLeadCoef * std::pow(finest, expected_order));
}

// One rung of a ladder: the approximation's absolute error and the scale of the quantity it
// describes — the quantity's own largest value over the interval the statement is about, as the
// claim derives it in a comment (never another quantity's: a gyro's scale would hide a
// pendulum's error).  Both in the quantity's units.
struct LadderRung {
  double error = 0, scale = 0;
};

// What a claim says, where the paper says it, and what gyrobench measures it against: the text
// every claim carries, given by name (ladder_claim({.claim = "...", .source = ..., ...}, ...)).
struct ClaimText {
  std::string claim;      // short id within the case, e.g. "pendulum-order"
  std::string source;     // "Roitenberg (1943) (4.4)"
  std::string statement;  // what the paper claims, with the equation
  std::string truth;      // what the claim is measured against
};

// The ladder of an asymptotic claim about one quantity (a claim about several is one ladder
// claim per quantity): the small parameter's values, coarse to fine, and at each the error and
// the quantity's scale.
struct Ladder {
  std::string quantity;        // the quantity judged
  const char* parameter = "";  // the small parameter's name
  double expected_order = 0;
  std::vector<double> rungs;
  std::function<LadderRung(double)> rung;
};

inline ClaimRecord claim_of(ClaimText text) {
  ClaimRecord c;
  c.claim = std::move(text.claim);
  c.source = std::move(text.source);
  c.statement = std::move(text.statement);
  c.truth = std::move(text.truth);
  return c;
}

// An asymptotic claim judged by the rule above (ladder_error_bound and kClaimOrderTol).
inline ClaimRecord ladder_claim(ClaimText text, const Ladder& l) {
  ClaimRecord c = claim_of(std::move(text));
  const double expected = l.expected_order;
  const char* param_name = l.parameter;
  c.expected_order = expected;
  c.ladder_parameter = param_name;
  c.quantity = l.quantity;
  c.order_tolerance = kClaimOrderTol;
  std::vector<double> xs, ys;
  for (double x : l.rungs) {
    const LadderRung r = l.rung(x);
    if (!(r.scale > 0) || !std::isfinite(r.scale))
      throw std::logic_error(
          fmt::format("claim {}: the scale of {} at {} = {} is not positive", c.claim, c.quantity, param_name, x));
    const double e = r.error / r.scale;
    c.ladder.push_back({x, e});
    c.scale = r.scale;  // the finest rung's, kept
    if (e > kClaimFloor) {
      xs.push_back(x);
      ys.push_back(e);
    }
  }
  const double finest_x = c.ladder.back().parameter, finest_e = c.ladder.back().rel_error;
  c.bound = ladder_error_bound(finest_x, expected);
  const bool small = finest_e <= *c.bound;
  bool holds = false;
  std::string why;
  if (xs.size() >= 3) {
    // The order is fitted on the three finest rungs, the asymptotic range; the coarse end
    // starts at the paper's parameters, where higher-order terms may still show (the
    // whole-ladder slope is reported beside it).
    const std::vector<double> fx(xs.end() - 3, xs.end()), fy(ys.end() - 3, ys.end());
    c.observed_order = loglog_slope(fx, fy);
    const bool order_ok = std::abs(*c.observed_order - expected) <= kClaimOrderTol;
    holds = order_ok && small;
    if (!order_ok) why = fmt::format("; the order is not {:.0f}", expected);
    if (!small)
      why += fmt::format("; the error is {:.2g} of {} at the finest rung, above the bound {:.2g}", finest_e, c.quantity,
                         *c.bound);
    c.detail = fmt::format(
        "{}: observed order {:.3f} (expected {:.0f}; whole ladder {:.2f}); error relative to {}'s scale {:.3g}: "
        "{:.2e} at {} = {:.3g}, {:.2e} at {:.3g} (bound {:.2g}){}",
        c.quantity, *c.observed_order, expected, loglog_slope(xs, ys), c.quantity, *c.scale, c.ladder.front().rel_error,
        param_name, c.ladder.front().parameter, finest_e, finest_x, *c.bound, why);
  } else {
    // At the rounding floor on most rungs: no order to measure, but an error that small on the
    // quantity's own scale is the claim holding better than its order says.
    holds = small;
    c.detail = fmt::format("{}: error at the rounding floor on most rungs, no order measurable; {:.2e} at {} = {:.3g}",
                           c.quantity, finest_e, param_name, finest_x);
  }
  c.verdict = claim_verdict(holds);
  c.status = holds ? ClaimStatus::approximation : ClaimStatus::deviates;
  c.printed = fmt::format("approximation, error O(({})^{:.0f})", param_name, expected);
  c.computed = c.observed_order ? fmt::format("order {:.2f}; error {:.2e} of {} at {} = {:.3g}", *c.observed_order,
                                              finest_e, c.quantity, param_name, finest_x)
                                : std::string("no measurable order");
  return c;
}

// A printed number against the computed one.  Holds within the printed rounding `tolerance`.
struct PrintedNumber {
  double printed = 0, computed = 0, tolerance = 0;
  const char* unit = "";
  std::string detail = {};  // empty: "printed X, computed Y"
};

inline ClaimRecord number_claim(ClaimText text, PrintedNumber n) {
  ClaimRecord c = claim_of(std::move(text));
  c.expected_value = n.printed;
  c.computed_value = n.computed;
  c.bound = n.tolerance;
  const bool holds = std::abs(n.computed - n.printed) <= n.tolerance;
  c.verdict = claim_verdict(holds);
  c.rel_diff = n.printed != 0 ? (n.computed - n.printed) / std::abs(n.printed) : n.computed;
  c.printed = fmt::format("{:.6g}{}", n.printed, n.unit);
  c.computed = fmt::format("{:.6g}{}", n.computed, n.unit);
  c.status = holds ? ClaimStatus::confirmed : ClaimStatus::deviates;
  c.detail = n.detail.empty() ? "printed " + c.printed + ", computed " + c.computed : std::move(n.detail);
  return c;
}

// x0, x0/2, ..., x0/2^(n-1)
inline std::vector<double> halving(double x0, int n = 5) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(x0 / std::pow(2.0, i));
  return v;
}

// A statement the harness confirms by computation: a measure of how far it fails (a residual,
// 0 where it holds exactly) within its bound.
struct Check {
  std::string printed;  // what the paper prints, in words
  double measured = 0, bound = 0;
  std::string computed;  // what gyrobench computes, in words
};

inline ClaimRecord check_claim(ClaimText text, Check k) {
  ClaimRecord c = claim_of(std::move(text));
  c.printed = std::move(k.printed);
  c.computed = std::move(k.computed);
  c.expected_value = 0.0;
  c.computed_value = k.measured;
  c.bound = k.bound;
  const bool holds = k.measured <= k.bound;
  c.verdict = claim_verdict(holds);
  c.status = holds ? ClaimStatus::confirmed : ClaimStatus::deviates;
  c.detail = fmt::format("measured {:.2e} (bound {:.0e})", k.measured, k.bound);
  return c;
}

}  // namespace gyro
