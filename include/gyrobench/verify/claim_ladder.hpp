// Building claims: a ladder claim (the error of an approximation at a sequence of values of its
// small parameter, the fitted log–log order beside the expected one) and a check claim (a
// statement confirmed by one computed measure against its bound).
#pragma once

#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gyro {

// Order within this of the expected one: the claim holds.  The ladders span a factor 16 in
// the small parameter, so 0.2 separates "order p" from the next half-order cleanly while
// allowing for the higher-order terms still visible at the coarse end.
inline constexpr double kClaimOrderTol = 0.2;

// Errors below this carry no order information (double rounding of the truth).
inline constexpr double kClaimFloor = 1e-13;

// Rule (a), an asymptotic claim.  An approximation "with error O(x^p)" has, relative to the
// quantity it describes, an error c x^p + o(x^p) with a leading coefficient c that the derivation
// bounds: the formula is then useful wherever x is small.  So at the finest rung x_f the error
// relative to the quantity's scale must be at most
//   bound = min(kClaimSmall, (2 pi N)^2 x_f^p)   for every order p,
// and the observed order must be p within kClaimOrderTol.  (2 pi N)^2, the square of the phase
// the statement's N periods span: an error in amplitude (c_a) and frequency (c_w) gives c = c_a +
// 2 pi N c_w at order 1 and about (2 pi N)^2 c_w^2/2 at order 2 (a fast circulation's gyros over
// one circulation: c = 10.4 against (2 pi)^2 = 39.5; over four, c = 158 = (8 pi)^2/4 against
// (8 pi)^2 = 632); the one allowance admits first-order coefficients up to 2 pi N each
// (docs/verification-rules.md, rule (a)).  A coefficient beyond it means the error reaches the
// quantity itself before x is small.  kClaimSmall = 0.1:
// at the finest rung (the paper's x over 16) the formula is within a tenth of the quantity.  A
// right order with an error as large as the quantity fails the bound; an error that shrinks at
// the wrong rate fails the order.
inline constexpr double kClaimSmall = 0.1;

inline double ladder_error_bound(double finest, double expected_order, double periods = 1) {
  const double phase = 2 * std::numbers::pi * periods;
  return std::min(kClaimSmall, phase * phase * std::pow(finest, expected_order));
}

// Rule (c), a derived limit: the derivation gives the error's leading term c x^p, so the
// measured coefficient e(x_f)/x_f^p at the finest rung must equal the derived c within twice its
// change over the last halving (the next term, c' x, moves it by c' x_f over that halving and
// leaves c' x_f to go; twice covers the terms after it on these ladders, whose successive
// changes fall by half), plus 1e-9 of c for rounding.
inline double coefficient_tolerance(double finest_coefficient, double previous_coefficient, double derived) {
  return 2 * std::abs(finest_coefficient - previous_coefficient) + 1e-9 * std::abs(derived);
}

// One rung of a ladder: the approximation's absolute error and the scale of the quantity it
// describes — the quantity's own largest value over the statement's interval (never another
// quantity's: a gyro's scale would hide a pendulum's error).  Both in the quantity's units.
struct LadderRung {
  double error = 0, scale = 0;
};

// The largest error over [0, T] and the largest size, sampled at n + 1 points: a quantity's error
// on its own scale over the interval [0, T].
inline LadderRung max_over(const std::function<std::array<double, 2>(double)>& err_and_size, double T, int n = 2048) {
  double e = 0, m = 0;
  for (int i = 0; i <= n; ++i) {
    const auto es = err_and_size(T * i / n);
    e = std::max(e, es[0]);
    m = std::max(m, es[1]);
  }
  return {e, m};
}

// What a claim says, where the paper says it, and what gyrobench measures it against: the text
// every claim carries, given by name (ladder_claim({.claim = "...", .source = ..., ...}, ...)).
struct ClaimText {
  std::string claim;      // short id within the case, e.g. "pendulum-order"
  Source source;          // roitenberg_1943({cite::eq(4, 4)})
  std::string statement;  // what the paper claims, with the equation
  std::string truth;      // what the claim is measured against
};

// The ladder of an asymptotic claim about one quantity (a claim about several is one ladder
// claim per quantity): the small parameter's values, coarse to fine, and at each the error and
// the quantity's scale over the statement's interval.
struct Ladder {
  std::string quantity;        // the quantity judged (required)
  std::string interval;        // the statement's own interval, where the scale is taken (required)
  const char* parameter = "";  // the small parameter's name
  double expected_order = 0;
  std::vector<double> rungs;
  std::function<LadderRung(double)> rung;
  double periods = 1;                    // N: the periods of the interval over which the error's phase accumulates
  std::optional<double> next_term = {};  // rule (c): the derived leading coefficient c of c x^p
};

inline ClaimRecord claim_of(ClaimText text) {
  ClaimRecord c;
  c.claim = std::move(text.claim);
  c.source = std::move(text.source);
  c.statement = std::move(text.statement);
  c.truth = std::move(text.truth);
  return c;
}

namespace detail {

// Rule (c)'s coefficient: measured at the finest rung against the derived one, with its
// tolerance; appended to the claim's detail.  Returns whether it holds.
inline bool judge_coefficient(ClaimRecord& c, double derived) {
  const std::size_t n = c.ladder.size();
  if (n < 2) throw std::logic_error("claim " + c.claim + ": a derived limit needs two rungs");
  const double p = *c.expected_order;
  auto coef = [&](std::size_t i) { return c.ladder[i].rel_error / std::pow(c.ladder[i].parameter, p); };
  const double cf = coef(n - 1), tol = coefficient_tolerance(cf, coef(n - 2), derived);
  const bool ok = std::abs(cf - derived) <= tol;
  c.detail += fmt::format("; leading coefficient {:.4f} measured, {:.4g} derived (within {:.2g}: {})", cf, derived, tol,
                          ok ? "the derivation's next term" : "not the derivation's term");
  return ok;
}

}  // namespace detail

// An asymptotic claim judged by rule (a) (ladder_error_bound and kClaimOrderTol), and by rule
// (c) where the derivation gives the leading coefficient.
inline ClaimRecord ladder_claim(ClaimText text, const Ladder& l) {
  ClaimRecord c = claim_of(std::move(text));
  if (l.quantity.empty() || l.interval.empty())
    throw std::logic_error("claim " + c.claim + ": a ladder claim names its quantity and its interval");
  const double expected = l.expected_order;
  const char* param_name = l.parameter;
  c.expected_order = expected;
  c.ladder_parameter = param_name;
  c.quantity = l.quantity;
  c.interval = l.interval;
  c.order_tolerance = kClaimOrderTol;
  c.rule = l.next_term ? ClaimRule::derived_limit : ClaimRule::ladder;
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
  c.bound = ladder_error_bound(finest_x, expected, l.periods);
  const bool small = finest_e <= *c.bound;
  bool holds = false;
  std::string why;
  const std::string over = l.periods != 1 ? fmt::format(", {:g} periods", l.periods) : std::string();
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
        "{}: observed order {:.3f} (expected {:.0f}; whole ladder {:.2f}); error relative to {}'s scale {:.3g} over "
        "{}{}: "
        "{:.2e} at {} = {:.3g}, {:.2e} at {:.3g} (bound {:.2g}){}",
        c.quantity, *c.observed_order, expected, loglog_slope(xs, ys), c.quantity, *c.scale, c.interval, over,
        c.ladder.front().rel_error, param_name, c.ladder.front().parameter, finest_e, finest_x, *c.bound, why);
  } else {
    // At the rounding floor on most rungs: no order to measure, but an error that small on the
    // quantity's own scale is the claim holding better than its order says.
    holds = small;
    c.detail = fmt::format("{}: error at the rounding floor on most rungs, no order measurable; {:.2e} at {} = {:.3g}",
                           c.quantity, finest_e, param_name, finest_x);
  }
  if (l.next_term) holds = detail::judge_coefficient(c, *l.next_term) && holds;
  c.verdict = claim_verdict(holds);
  c.status = holds ? ClaimStatus::approximation : ClaimStatus::deviates;
  c.printed = fmt::format("approximation, error O(({})^{:.0f})", param_name, expected);
  c.computed = c.observed_order ? fmt::format("order {:.2f}; error {:.2e} of {} at {} = {:.3g}", *c.observed_order,
                                              finest_e, c.quantity, param_name, finest_x)
                                : std::string("no measurable order");
  return c;
}

// Rule (b): how a printed number is read.  `as_printed` ("= 14.5'"): to half a unit of its last
// printed digit (14.5: 0.05; 60: 0.5; 4.25e-3: 0.5e-5).  `about` ("~ 30", "of the order of",
// "approximately"): to one significant digit, half a unit of its leading digit (30: 5; 2: 0.5).
// `almost` ("almost 6'"): as `about`, and not above the printed number.
enum class Reading { as_printed, about, almost };

// The precision of a printed number by rule (b), from its text: half a unit of the last printed
// digit, or of the leading digit for `about` and `almost`.  Throws on text that is not a number.
inline double printed_precision(std::string_view text, Reading reading) {
  const std::string t(text);
  std::size_t used = 0;
  const double value = std::stod(t, &used);
  if (used != t.size() || !std::isfinite(value)) throw std::invalid_argument("not a printed number: '" + t + "'");
  if (reading != Reading::as_printed)
    return value == 0 ? 0.5 : 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(value))));
  const std::size_t e = t.find_first_of("eE");
  const std::string mantissa = t.substr(0, e);
  const int exponent = e == std::string::npos ? 0 : std::stoi(t.substr(e + 1));
  const std::size_t dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  return 0.5 * std::pow(10.0, exponent - decimals);
}

// A printed number against the computed one, judged by rule (b): within the printed precision,
// plus what the computed value inherits from printed inputs (`propagated`: their own precision
// carried through, derived where the claim is built).
struct PrintedNumber {
  std::string printed;  // as the paper prints it: "14.5", "4.25e-3", "30"
  double computed = 0;
  Reading reading = Reading::as_printed;
  double propagated = 0;
  const char* unit = "";
  std::string detail = {};  // empty: "printed X, computed Y"
  // > 0: the finest precision the statement's sentence prints for this number, which it is read
  // to instead of its own digits (one sentence, one precision: "B is least at kr = 2 nu^2,
  // (sqrt(kr))* = 1.41 nu" fixes kr* to 2 * 1.41 * 0.005 = 0.014, not to the 2's 0.5).
  double sentence_precision = 0;
};

inline std::string_view reading_words(Reading r) {
  switch (r) {
    case Reading::as_printed:
      return "to its last printed digit";
    case Reading::about:
      return "'about': to one significant digit";
    case Reading::almost:
      return "'almost': to one significant digit, not above it";
  }
  return "";
}

inline ClaimRecord number_claim(ClaimText text, PrintedNumber n) {
  ClaimRecord c = claim_of(std::move(text));
  const double printed = std::stod(n.printed);
  const double own = n.sentence_precision > 0 ? n.sentence_precision : printed_precision(n.printed, n.reading);
  const double tolerance = own + n.propagated;
  c.rule = ClaimRule::printed_number;
  c.expected_value = printed;
  c.computed_value = n.computed;
  c.bound = tolerance;
  const bool holds =
      std::abs(n.computed - printed) <= tolerance && (n.reading != Reading::almost || n.computed <= printed);
  c.verdict = claim_verdict(holds);
  c.rel_diff = printed != 0 ? (n.computed - printed) / std::abs(printed) : n.computed;
  c.printed = n.printed + n.unit;
  c.computed = fmt::format("{:.6g}{}", n.computed, n.unit);
  c.status = holds ? ClaimStatus::confirmed : ClaimStatus::deviates;
  c.detail = n.detail.empty() ? "printed " + c.printed + ", computed " + c.computed : std::move(n.detail);
  c.detail += fmt::format(
      " (read {}: +-{:.3g})",
      n.sentence_precision > 0 ? std::string_view("to the finest digit its sentence prints") : reading_words(n.reading),
      tolerance);
  return c;
}

// Rule (d): a worked example is evaluated at the point the paper names; where the harness finds
// another (the true minimiser, say), the value there is shown beside it.  The verdict is the
// named point's, by rule (b).
struct WorkedExample {
  PrintedNumber number;     // computed at the named point
  std::string named_point;  // "kr = 2 nu^2"
  std::string found_point;  // empty when the same
  double at_found = 0;
};

inline ClaimRecord example_claim(ClaimText text, WorkedExample w) {
  const std::string unit = w.number.unit;
  ClaimRecord c = number_claim(std::move(text), std::move(w.number));
  c.rule = ClaimRule::worked_example;
  c.detail = "at the named " + w.named_point + ": " + c.detail;
  if (!w.found_point.empty())
    c.detail += fmt::format("; at the harness's {}: {:.6g}{}", w.found_point, w.at_found, unit);
  return c;
}

// x0, x0/2, ..., x0/2^(n-1)
inline std::vector<double> halving(double x0, int n = 5) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(x0 / std::pow(2.0, i));
  return v;
}

// A statement the harness confirms by computation: a measure of how far it fails (a residual,
// 0 where it holds exactly) within its bound — or, for a control that shows a test can fail
// (`at_least`), a measure that must reach its bound.
struct Check {
  std::string printed;  // what the paper prints, in words
  double measured = 0, bound = 0;
  std::string computed;  // what gyrobench computes, in words
  bool at_least = false;
};

inline ClaimRecord check_claim(ClaimText text, Check k) {
  ClaimRecord c = claim_of(std::move(text));
  c.printed = std::move(k.printed);
  c.computed = std::move(k.computed);
  c.expected_value = 0.0;
  c.computed_value = k.measured;
  c.bound = k.bound;
  c.rule = ClaimRule::residual;
  const bool holds = k.at_least ? k.measured >= k.bound : k.measured <= k.bound;
  c.verdict = claim_verdict(holds);
  c.status = holds ? ClaimStatus::confirmed : ClaimStatus::deviates;
  c.detail = fmt::format("measured {:.2e} ({} {:.0e})", k.measured, k.at_least ? "at least" : "bound", k.bound);
  return c;
}

// The harness's own measurement beside the papers (no source, no status): a control that shows a
// claim's test can fail, or a property of the model the papers do not state.  Judged as a check.
inline ClaimRecord observation_claim(ClaimText text, Check k) {
  ClaimRecord c = check_claim(std::move(text), std::move(k));
  c.rule = ClaimRule::observation;
  c.status = ClaimStatus::none;
  return c;
}

}  // namespace gyro
