// The written rules for the papers' verdicts (docs/verification-rules.md, "The papers' claims"):
// one test per rule, on made-up claims whose verdict is known before they run and on the
// claims of the papers that the rules moved.
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/models/constants.hpp"
#include "gyrobench/verify/claim_ladder.hpp"
#include "tests/cases/claims_of.hpp"

#include <cmath>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

using namespace gyro;

namespace {

// A made-up ladder on x = 0.1 ... 0.00625 whose relative error is rel(x).
ClaimRecord made_up(std::function<double(double)> rel, double order, double periods = 1,
                    std::optional<double> next_term = {}) {
  return ladder_claim({.claim = "made-up", .statement = "a made-up approximation", .truth = "its exact value"},
                      {.quantity = "q",
                       .interval = "its interval",
                       .parameter = "x",
                       .expected_order = order,
                       .rungs = halving(0.1),
                       .rung =
                           [rel](double x) {
                             return LadderRung{rel(x), 1.0};
                           },
                       .periods = periods,
                       .next_term = next_term});
}

}  // namespace

// Every claim of every case says which written rule gave its verdict, and every ladder claim
// names its quantity and its interval.
TEST(ClaimRules, EveryClaimFollowsARule) {
  int n = 0;
  for (const auto& c : case_list())
    for (const ClaimRecord& cl : c->claims(resolve_params(*c, {}))) {
      ++n;
      EXPECT_NE(cl.rule, ClaimRule::none) << c->info().id << " " << cl.claim;
      if (!cl.ladder.empty()) {
        EXPECT_FALSE(cl.quantity.empty()) << cl.claim;
        EXPECT_FALSE(cl.interval.empty()) << cl.claim;
      }
    }
  EXPECT_GT(n, 100);  // the papers' claims were all seen
}

// Rule (a): a ladder claim that names no quantity, or no interval, is refused.
TEST(ClaimRules, LadderNeedsQuantityAndInterval) {
  auto rung = [](double x) { return LadderRung{x, 1.0}; };
  EXPECT_THROW(ladder_claim({.claim = "no-quantity"},
                            {.interval = "i", .expected_order = 1, .rungs = halving(0.1), .rung = rung}),
               std::logic_error);
  EXPECT_THROW(ladder_claim({.claim = "no-interval"},
                            {.quantity = "q", .expected_order = 1, .rungs = halving(0.1), .rung = rung}),
               std::logic_error);
}

// Rule (a): the bound grows with the periods over which the error's phase accumulates.  An error
// of 158 x^2 (a phase drift over four circulations) is above (2 pi)^2 x^2 at x = 0.00625 only by
// a factor 4 — but fails the one-period bound and passes the four-period one, (8 pi)^2 x^2.
TEST(ClaimRules, BoundGrowsWithThePeriods) {
  auto drift = [](double x) { return 158 * x * x; };
  const ClaimRecord one = made_up(drift, 2, 1), four = made_up(drift, 2, 4);
  EXPECT_FALSE(claim_holds(one)) << one.detail;
  EXPECT_TRUE(claim_holds(four)) << four.detail;
  EXPECT_DOUBLE_EQ(*four.bound, std::pow(8 * std::numbers::pi, 2) * 0.00625 * 0.00625);
  // The paper's case: the gyros over four circulations at order 2.00, within (8 pi)^2 x^2.
  auto m = claims_of("r5-fast-circulation");
  EXPECT_TRUE(claim_holds(m["gyro-4-circ"])) << m["gyro-4-circ"].detail;
  EXPECT_EQ(m["gyro-4-circ"].rule, ClaimRule::ladder);
}

// Rule (a): a quantity is judged on its own scale over the statement's interval.  (5.30)'s
// pendulum after a full circulation is judged on its own excursion (8e-4 at the defaults), not
// on the gyros' 2kv/g (0.041): there its error is its whole size, a finding.
TEST(ClaimRules, PendulumOnItsOwnScale) {
  auto m = claims_of("r5-fast-circulation");
  const ClaimRecord& p = m["same-course-pendulum"];
  ASSERT_TRUE(p.scale);
  EXPECT_LT(*p.scale, 0.1 * *m["same-course-gyro"].scale);
  EXPECT_FALSE(claim_holds(p)) << p.detail;
  EXPECT_GT(p.ladder.back().rel_error, 0.5);
  EXPECT_TRUE(claim_holds(m["same-course-gyro"])) << m["same-course-gyro"].detail;
}

// Rule (b): the printed precision from the printed text.
TEST(ClaimRules, PrintedPrecision) {
  EXPECT_DOUBLE_EQ(printed_precision("14.5", Reading::as_printed), 0.05);
  EXPECT_DOUBLE_EQ(printed_precision("60", Reading::as_printed), 0.5);  // an integer: its units digit
  EXPECT_NEAR(printed_precision("4.25e-3", Reading::as_printed), 5e-6, 1e-20);
  EXPECT_NEAR(printed_precision("6372955.9257", Reading::as_printed), 5e-5, 1e-18);
  EXPECT_DOUBLE_EQ(printed_precision("30", Reading::about), 5);  // one significant digit
  EXPECT_DOUBLE_EQ(printed_precision("2", Reading::about), 0.5);
  EXPECT_NEAR(printed_precision("0.02", Reading::about), 0.005, 1e-18);
  EXPECT_THROW(printed_precision("6'", Reading::as_printed), std::invalid_argument);  // not a number
  // "almost X" is not above X.
  EXPECT_TRUE(claim_holds(number_claim({.claim = "a"}, {.printed = "6", .computed = 5.9, .reading = Reading::almost})));
  EXPECT_FALSE(
      claim_holds(number_claim({.claim = "b"}, {.printed = "6", .computed = 6.1, .reading = Reading::almost})));
  EXPECT_TRUE(claim_holds(number_claim({.claim = "c"}, {.printed = "6", .computed = 6.1, .reading = Reading::about})));
}

// Rule (b): one statement, one verdict.  §9's "periods of the order of 10-15 min correspond to
// 6-9 nu" is one claim; both ends are 6.25% low (2 pi/nu taken as 90 min).  "Of the order of"
// reads the periods to one significant digit (+-5 min), a spread carried to sqrt(kr) as
// 84.4 min * 5 min / T^2: the end nearer its bound, 15 min (5.63 nu within 0.5 + 1.88 of 6), is
// judged, and holds.  Read to the 9's digit alone, 10 min's 8.44 nu did not.
TEST(ClaimRules, OneStatementOneVerdict) {
  auto m = claims_of("r9-short-period");
  EXPECT_EQ(m.count("period-15-min") + m.count("period-10-min"), 0u);
  ASSERT_TRUE(m.count("periods-10-15-min"));
  const ClaimRecord& c = m["periods-10-15-min"];
  EXPECT_TRUE(claim_holds(c)) << c.detail;
  EXPECT_NEAR(*c.computed_value, 5.625, 0.001);
  // Schuler's period 2 pi sqrt(R/g) in minutes, with the paper's sqrt(gR) and g.
  const double schuler_min =
      2 * std::numbers::pi * std::sqrt(gyro::constants::roitenberg_R / gyro::constants::roitenberg_g) / 60;
  EXPECT_NEAR(*c.bound, 0.5 + schuler_min * 5 / 225, 1e-12);
}

// Rule (b): one sentence, one precision.  A number is read to the finest digit its sentence
// prints for it: "kr = 2 nu^2, (sqrt(kr))* = 1.41 nu" fixes kr* to 2 * 1.41 * 0.005; the 2 alone
// would allow 0.5.  B's true minimiser 2.2044 passes the one and not the other.
TEST(ClaimRules, OneSentenceOnePrecision) {
  EXPECT_TRUE(claim_holds(number_claim({.claim = "coarse"}, {.printed = "2", .computed = 2.2044})));
  const ClaimRecord fine =
      number_claim({.claim = "fine"}, {.printed = "2", .computed = 2.2044, .sentence_precision = 2 * 1.41 * 0.005});
  EXPECT_FALSE(claim_holds(fine)) << fine.detail;
  EXPECT_NEAR(*fine.bound, 0.0141, 1e-12);
  auto m = claims_of("r7-worst-case");
  ASSERT_TRUE(m.count("B-minimum"));
  EXPECT_FALSE(claim_holds(m["B-minimum"])) << m["B-minimum"].detail;
  EXPECT_NEAR(*m["B-minimum"].bound, 0.0141, 1e-12);
}

// Rule (c): a derived limit passes when its error is the derivation's next term with the derived
// coefficient, and is a finding when the coefficient is another.
TEST(ClaimRules, DerivedLimitCoefficient) {
  auto rel = [](double x) { return 2 * x + 5 * x * x; };
  const ClaimRecord right = made_up(rel, 1, 1, 2.0), wrong = made_up(rel, 1, 1, 3.0);
  EXPECT_TRUE(claim_holds(right)) << right.detail;
  EXPECT_FALSE(claim_holds(wrong)) << wrong.detail;
  EXPECT_EQ(right.rule, ClaimRule::derived_limit);
  // The paper's ratio e: 2.575 at kr = 36 nu^2 is e (1 - 2 nu^2/kr): an approximation.
  auto m = claims_of("r9-short-period");
  EXPECT_TRUE(claim_holds(m["ratio-e"])) << m["ratio-e"].detail;
  EXPECT_EQ(m["ratio-e"].rule, ClaimRule::derived_limit);
  EXPECT_TRUE(claim_holds(m["9.6-vs-exact"])) << m["9.6-vs-exact"].detail;
}

// Rule (d): the §7 example is evaluated at the kr = 2 nu^2 the paper names, the minimiser shown
// beside it: T* = 59.66 min there (60 to its digit), 56.83 at the minimiser; W_m(inf) = 14.76'
// against the printed 14.5' (a finding at both points).
TEST(ClaimRules, WorkedExampleAtTheNamedPoint) {
  auto m = claims_of("r7-worst-case");
  const ClaimRecord& t = m["T-star"];
  EXPECT_EQ(t.rule, ClaimRule::worked_example);
  EXPECT_NEAR(*t.computed_value, 59.665, 0.001);
  EXPECT_TRUE(claim_holds(t)) << t.detail;
  EXPECT_NE(t.detail.find("56.83"), std::string::npos) << t.detail;
  EXPECT_NEAR(*m["Wm-example-arcmin"].computed_value, 14.759, 0.001);
  EXPECT_FALSE(claim_holds(m["Wm-example-arcmin"]));
}
