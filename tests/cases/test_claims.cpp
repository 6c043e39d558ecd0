// The asymptotic claims, measured.  Each assertion pins the measured behaviour, so a change in
// the model, the approximation or the truth shows here; a finding stays a finding.
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/verify/claim_ladder.hpp"
#include "gyrobench/verify/verify.hpp"
#include "tests/cases/claims_of.hpp"

#include <functional>
#include <numbers>

#include <gtest/gtest.h>

using namespace gyro;

namespace {

// What a claim measured, and what it expected (results/records.hpp).
std::optional<double> observed(const ClaimRecord& c) { return claim_observed(c); }
std::optional<double> expected(const ClaimRecord& c) { return claim_expected(c); }

}  // namespace

// The judging rule (claim_ladder.hpp): a ladder claim holds when its observed order is the
// expected one AND its error at the finest rung, on the quantity's own scale, is within
// min(0.1, 4 pi^2 x^p).  Three made-up claims on the halving ladder 0.1 ... 0.00625:
//   - an error equal to the quantity at every rung (the formula describes nothing): order 0 and
//     error 1, fails both;
//   - the right order with a coefficient of 1000 (err = 1000 x^2 of the quantity: as large as it
//     down to x = 0.03): the order passes, the bound fails — a right order is no pass;
//   - err = 0.5 x^2 of the quantity: holds.
TEST(Claims, JudgingRuleNeedsOrderAndSmallError) {
  const std::vector<double> xs = halving(0.1);
  auto claim = [&](std::function<double(double)> rel) {
    return ladder_claim({.claim = "made-up", .statement = "a made-up approximation", .truth = "its own exact value"},
                        {.quantity = "q",
                         .interval = "its interval",
                         .parameter = "x",
                         .expected_order = 2.0,
                         .rungs = xs,
                         .rung = [rel](double x) {
                           return LadderRung{rel(x) * 3.0, 3.0};
                         }});
  };
  const ClaimRecord same = claim([](double) { return 1.0; });
  EXPECT_FALSE(claim_holds(same)) << same.detail;
  EXPECT_EQ(same.status, gyro::ClaimStatus::deviates);
  ASSERT_TRUE(observed(same));
  EXPECT_NEAR(*observed(same), 0.0, 1e-12);
  const ClaimRecord big = claim([](double x) { return 1000 * x * x; });
  ASSERT_TRUE(observed(big));
  EXPECT_NEAR(*observed(big), 2.0, 1e-9);  // the order alone would pass
  EXPECT_FALSE(claim_holds(big)) << big.detail;
  EXPECT_NE(big.detail.find("above the bound"), std::string::npos) << big.detail;
  const ClaimRecord good = claim([](double x) { return 0.5 * x * x; });
  EXPECT_TRUE(claim_holds(good)) << good.detail;
  // What the record carries: the quantity, its scale, the bound (min(0.1, 4 pi^2 0.00625^2)) and
  // the order tolerance.
  EXPECT_EQ(good.quantity, "q");
  EXPECT_EQ(*good.scale, 3.0);
  EXPECT_DOUBLE_EQ(*good.bound, 4 * std::numbers::pi * std::numbers::pi * 0.00625 * 0.00625);
  EXPECT_EQ(*good.order_tolerance, kClaimOrderTol);
  EXPECT_NEAR(good.ladder.back().rel_error, 0.5 * 0.00625 * 0.00625, 1e-15);
  // A scale that is not positive is the claim's bug, never a pass.
  EXPECT_THROW(ladder_claim({.claim = "bad", .statement = "", .truth = ""}, {.quantity = "q",
                                                                             .interval = "its interval",
                                                                             .parameter = "x",
                                                                             .expected_order = 1.0,
                                                                             .rungs = xs,
                                                                             .rung =
                                                                                 [](double) {
                                                                                   return LadderRung{0.0, 0.0};
                                                                                 }}),
               std::logic_error);
}

// (4.4): with k, r, s scaled together the error falls like k/m (order 1: the neglected
// quadrature terms are O(s/m)); with s = 0 like (k/m)² (order 2).  Orders within ±0.2.
TEST(Claims, RollingFastOrders) {
  auto m = claims_of("r4-rolling-fast");
  for (const char* name : {"pendulum-order", "gyro-order", "pendulum-order-s0", "gyro-order-s0"}) {
    ASSERT_TRUE(m.count(name)) << name;
    const ClaimRecord& c = m[name];
    ASSERT_TRUE(observed(c) && expected(c));
    EXPECT_NEAR(*observed(c), *expected(c), 0.2) << name << ": " << c.detail;
    EXPECT_TRUE(claim_holds(c)) << name;
    ASSERT_EQ(c.ladder.size(), 5u);
    for (std::size_t i = 1; i < c.ladder.size(); ++i) EXPECT_LT(c.ladder[i].rel_error, c.ladder[i - 1].rel_error);
  }
  // At the paper's parameters (k/m = 0.032) the relative error is a few per cent: the
  // dropped damping term s/m = 0.016 dominates.
  EXPECT_NEAR(m["pendulum-order"].ladder.front().rel_error, 0.016, 0.004);
}

// The §4 example.  13.4' holds; so does 25", read with its rounded inputs: (4.4) with the printed
// m = 0.63 gives 25.57" (truncated to 25), 0.57" from it, inside the 0.5" of its last digit plus
// the 0.51" that m = 0.63 (+-0.005, alpha ~ 1/m^2) and theta/g = 0.123 (+-0.0005) carry into it.
// Without that spread it would be a finding: the tolerance is the rule's, not the claim's.
TEST(Claims, RollingExampleNumbers) {
  auto m = claims_of("r4-rolling-fast");
  EXPECT_TRUE(claim_holds(m["example-gyro"])) << m["example-gyro"].detail;
  EXPECT_NEAR(*observed(m["example-gyro"]), 13.424, 0.001);
  EXPECT_TRUE(claim_holds(m["example-pendulum"])) << m["example-pendulum"].detail;
  EXPECT_NEAR(*observed(m["example-pendulum"]), 25.569, 0.001);
  EXPECT_NEAR(*m["example-pendulum"].bound, 0.5 + 25.569 * (2 * 0.005 / 0.63 + 0.0005 / 0.123), 1e-3);
  EXPECT_TRUE(claim_holds(m["ellipse-ratio"]));
  EXPECT_NEAR(*observed(m["ellipse-ratio"]), 31.5, 0.05);
}

// The claim rows of `gyrobench verify`: a finding is reported as such, not as pass or fail
// (r4-one-gyro: Bulgakov's k* and 25' and the "almost 2 times" are its three findings).
TEST(Claims, VerifyRowsCarryFindings) {
  const VerifyDocument doc = verify_claims(*find_case("r4-one-gyro"));
  EXPECT_TRUE(doc.checks.empty());  // no solver failed inside a claim
  int findings = 0;
  for (const auto& r : doc.claims) {
    EXPECT_EQ(r.case_id, "r4-one-gyro");
    EXPECT_NE(r.verdict, Verdict::fail);
    findings += r.verdict == Verdict::finding;
  }
  EXPECT_EQ(findings, 3);
}

// §6: the Schuler invariant over 20 seeded random manoeuvres (expm), the detuned control, and
// the footnote's 30 knots = 45 m/s (a finding: 30 knots is 15.43 m/s; with it the printed
// 1e-4 g ↔ 0.3' is right, with 45 m/s it would be 3.4e-4 g).
TEST(Claims, SchulerInvariant) {
  auto m = claims_of("r6-schuler");
  EXPECT_TRUE(claim_holds(m["pendulum-on-vertical"])) << m["pendulum-on-vertical"].detail;
  EXPECT_LE(*observed(m["pendulum-on-vertical"]), 1e-12);
  EXPECT_TRUE(claim_holds(m["gyros-follow-velocity"])) << m["gyros-follow-velocity"].detail;
  EXPECT_TRUE(claim_holds(m["detuned-control"]));
  EXPECT_GE(*observed(m["detuned-control"]), 1e-6);  // the test of the invariant can fail
  EXPECT_TRUE(claim_holds(m["pendulum-on-vertical-smooth"])) << m["pendulum-on-vertical-smooth"].detail;
  EXPECT_FALSE(claim_holds(m["footnote-30-knots"]));
  EXPECT_NEAR(*observed(m["footnote-30-knots"]), 45 * 7.3e-5 / 9.81, 1e-9);
}

// §5a, short acceleration.  γ(t1) of (5.8) converges (order 1 with s > 0), β_max (5.13) at
// order 2, (5.9) β = 0 and (5.12) at order 1 — and (5.8)'s β = −sΔv/2g is a finding: the
// exact β(t1) → 0 with t1, so the error tends to the constant s/2k of the motion's scale.
TEST(Claims, ShortAcceleration) {
  auto m = claims_of("r5-short-acceleration");
  for (const char* n : {"end-gamma", "end-beta-s0", "beta-max-s0", "after-s0-beta", "after-s0-gamma"}) {
    EXPECT_TRUE(claim_holds(m[n])) << n << ": " << m[n].detail;
    EXPECT_NEAR(*observed(m[n]), *expected(m[n]), kClaimOrderTol) << n;
  }
  EXPECT_FALSE(claim_holds(m["end-beta"]));
  EXPECT_LT(*observed(m["end-beta"]), 0.5);
  const double s = 0.01, k = 0.02;  // the case's defaults
  EXPECT_NEAR(m["end-beta"].ladder.back().rel_error, s / (2 * k), 0.05);
}

// §5b, fast circulation.  Gyros: (5.23) and (5.28) converge at order 2, (5.30) and (5.32) too;
// (5.34) at order 2.  Pendulum: (5.29) and (5.32) at order 1 on the swing a reversal leaves it;
// (5.23)/(5.28) do not converge at all (the exact motion is a slow swing at the free frequency
// that (5.22) discards), its largest excursion in one circulation is π times the printed one and
// comes near ωt = 360°, not at the 180° of (5.27), and after a full circulation it keeps that
// excursion (5.30), on its own scale.
TEST(Claims, FastCirculation) {
  auto m = claims_of("r5-fast-circulation");
  for (const char* n : {"gyro-1-circ", "gyro-4-circ", "gyro-modulus", "pendulum-vanishes", "same-course-gyro",
                        "reversal-state-pendulum", "reversal-state-gyro", "reversal-beta-max"}) {
    EXPECT_TRUE(claim_holds(m[n])) << n << ": " << m[n].detail;
  }
  for (const char* n :
       {"pendulum-1-circ", "pendulum-4-circ", "pendulum-modulus", "pendulum-max-ratio", "same-course-pendulum"})
    EXPECT_FALSE(claim_holds(m[n])) << n;
  // (5.23)'s gyros over four circulations: order 2 with the coefficient 158 = (8 pi)^2/4, the
  // phase drift of four circulations, within the rule's (2 pi N)^2 for N = 4.
  EXPECT_NEAR(*observed(m["gyro-4-circ"]), 2.0, kClaimOrderTol);
  const ClaimRecord& g4 = m["gyro-4-circ"];
  EXPECT_NEAR(g4.ladder.back().rel_error / std::pow(g4.ladder.back().parameter, 2), 158, 2) << g4.detail;
  EXPECT_NEAR(*observed(m["pendulum-1-circ"]), 0.0, 0.1);
  // The largest excursion: the error tends to 1 - 1/pi of it (the exact one is pi times (5.28)'s).
  EXPECT_NEAR(m["pendulum-max-ratio"].ladder.back().rel_error, 1 - 1 / std::numbers::pi, 0.01);
  // "The largest deviations are at omega t = 180 deg": the gyros' is (order 2); the pendulum's is
  // near 360 deg, and nearer it as sqrt(kr)/omega shrinks (327 deg at 0.1, 358 deg at 0.00625):
  // its distance from 180 deg tends to pi, not to 0.
  EXPECT_TRUE(claim_holds(m["max-at-180"])) << m["max-at-180"].detail;
  const ClaimRecord& p180 = m["max-at-180-pendulum"];
  EXPECT_FALSE(claim_holds(p180)) << p180.detail;
  EXPECT_NEAR(p180.ladder.front().rel_error, (327.27 - 180) / 180, 0.002) << p180.detail;
  EXPECT_NEAR(p180.ladder.back().rel_error, (357.76 - 180) / 180, 0.002) << p180.detail;
}

// (2.11) → (2.12): the precession solution is the limit of the full equations at order 1 in
// μ sqrt(kr), from either start; and the full equations are stiff: started on the slow
// manifold, rosenbrock4 needs several times fewer steps than the best explicit solver.
TEST(Claims, NutationLimitAndStiffness) {
  auto m = claims_of("r2-nutation");
  for (const char* n : {"pendulum-limit", "gyros-limit", "pendulum-limit-slow-start", "gyros-limit-slow-start"}) {
    EXPECT_TRUE(claim_holds(m[n])) << n << ": " << m[n].detail;
    EXPECT_NEAR(*observed(m[n]), 1.0, kClaimOrderTol) << n;
  }
  EXPECT_TRUE(claim_holds(m["stiff-work"])) << m["stiff-work"].detail;
  EXPECT_GT(*observed(m["stiff-work"]), 2.0) << m["stiff-work"].detail;
}

// The misprints behind the exact cases: each printed form fails the model (2.12) by O(1), the
// corrected one satisfies it to the difference formula's accuracy (1e-8 bound).
TEST(Claims, ErrataAreConfirmedByTheModel) {
  const std::vector<std::pair<const char*, const char*>> errata = {{"r3-fixed-base", "delta-bracket"},
                                                                   {"r4-rolling", "forced-delta-cos"},
                                                                   {"r5-circulation", "steady-factor"},
                                                                   {"r5-resonance", "resonance-factor"},
                                                                   {"r5-acceleration", "initial-condition"}};
  for (const auto& [id, name] : errata) {
    auto m = claims_of(id);
    ASSERT_TRUE(m.count(name)) << id << " " << name;
    EXPECT_EQ(m[name].status, gyro::ClaimStatus::erratum) << id << " " << name << ": " << m[name].detail;
  }
  // Formulas printed right: confirmed.
  EXPECT_EQ(claims_of("r5-acceleration")["formula-5.5"].status, gyro::ClaimStatus::confirmed);
  EXPECT_EQ(claims_of("r5-circulation")["formula-5.20"].status, gyro::ClaimStatus::confirmed);
  EXPECT_EQ(claims_of("r5-circulation")["characteristic-polynomial"].status, gyro::ClaimStatus::confirmed);
  // (5.18) under the paper's premise (every coefficient of (5.15) positive, s > 0): confirmed;
  // its detail keeps the s = 0 case, outside the premise, where (5.17) is 0.
  const ClaimRecord h = claims_of("r5-circulation")["hurwitz"];
  EXPECT_EQ(h.status, gyro::ClaimStatus::confirmed) << h.detail;
  EXPECT_NE(h.detail.find("premise"), std::string::npos);
  EXPECT_NE(h.detail.find("at s = 0, (5.17) is 0 (exactly"), std::string::npos) << h.detail;
  EXPECT_EQ(claims_of("r6-schuler")["schuler-period"].status, gyro::ClaimStatus::confirmed);
}

// Every claim with a source carries what the audit table needs.
TEST(Claims, AuditFieldsPresent) {
  for (const auto& c : case_list())
    for (const auto& cl : c->claims(resolve_params(*c, {}))) {
      if (cl.source.empty()) continue;  // a measurement of ours, not a printed statement
      EXPECT_FALSE(cl.printed.empty()) << c->info().id << " " << cl.claim;
      EXPECT_FALSE(cl.computed.empty()) << c->info().id << " " << cl.claim;
      EXPECT_TRUE(cl.status == gyro::ClaimStatus::confirmed || cl.status == gyro::ClaimStatus::deviates ||
                  cl.status == gyro::ClaimStatus::erratum || cl.status == gyro::ClaimStatus::approximation)
          << c->info().id << " " << cl.claim << ": " << gyro::claim_status_name(cl.status);
    }
}

// §7–§8.  The worst-case manoeuvre reproduces (1 − D^N) W_m(∞) by expm and reaches (7.37) to
// 1e-9 for every (s, kr) with σ_1 > 0; outside that tacit domain (s = ν, kr = 0.5ν²) the best
// manoeuvre of the family stays 8% below (7.38).  (7.32), (7.36), (7.39) confirmed; Table 1 has
// cells beyond its rounding and its q/ν column fits s ≈ 1.708ν; B's minimum lies at 2.20ν², not
// 2ν²; C1 > C0 from kr = ν² on, not 1.25ν²; the printed 14.5' is not the printed 4.25e-3 rad.
TEST(Claims, Ballistic) {
  auto m = claims_of("r7-worst-case");
  EXPECT_TRUE(claim_holds(m["worst-case-limit"])) << m["worst-case-limit"].detail;
  EXPECT_LE(*observed(m["worst-case-limit"]), 1e-9);
  EXPECT_FALSE(claim_holds(m["sigma1-negative"]));
  EXPECT_NEAR(*observed(m["sigma1-negative"]), 1 - 0.9205, 0.001);  // best simulated / (7.38) = 0.9205
  for (const char* n :
       {"sin-eps-739", "A-cos-lambda-736", "cos-eps-negative", "damping-time", "inv-sqrt-gR", "vs-one-gyro"})
    EXPECT_TRUE(claim_holds(m[n])) << n << ": " << m[n].detail;
  EXPECT_FALSE(claim_holds(m["table1"]));
  EXPECT_GT(*observed(m["table1"]), 100);
  // "kr = 2 nu^2, (sqrt(kr))* = 1.41 nu": the sentence fixes kr* to 2.00 +- 0.014; it is 2.2044.
  EXPECT_FALSE(claim_holds(m["B-minimum"])) << m["B-minimum"].detail;
  EXPECT_NEAR(*observed(m["B-minimum"]), 2.204, 0.002);
  EXPECT_NEAR(*observed(m["C1-exceeds-C0"]), 1.0, 0.001);
  // Evaluated at the kr = 2 nu^2 the example names (rule (d)): 14.76', against 14.644' at the
  // minimiser (in the detail).
  EXPECT_FALSE(claim_holds(m["Wm-example-arcmin"]));
  EXPECT_NEAR(*observed(m["Wm-example-arcmin"]), 14.759, 0.002);
  EXPECT_NE(m["Wm-example-arcmin"].detail.find("14.644"), std::string::npos);
}

// §8 by simulation, the bound, (7.19) for smooth f, and track against geographic axes.
TEST(Claims, BallisticSimulations) {
  auto m = claims_of("r7-worst-case");
  for (const char* n : {"W0-C0", "Wmax-C1-t1", "accumulation-factor", "bound", "duhamel-smooth", "track-geographic"})
    EXPECT_TRUE(claim_holds(m[n])) << n << ": " << m[n].detail;
  // The optimiser approaches the bound from below.
  EXPECT_GT(*observed(m["bound"]), 0.99);
  EXPECT_LE(*observed(m["bound"]), 1 + 1e-12);
}

// §9: B1 of (9.4) against (7.38) at order 1 (the derived (4 sin²λ − 1) ν²/kr: 2.67e-2 at
// kr = 36ν², s = 1.4 sqrt(kr)); the aperiodic limit (9.5) at order 2; the ratio e.
TEST(Claims, ShortPeriod) {
  auto m = claims_of("r9-short-period");
  for (const char* n : {"B1-short-period", "aperiodic-limit", "9.6-vs-exact", "one-gyro-approx", "ratio-e"})
    EXPECT_TRUE(claim_holds(m[n])) << n << ": " << m[n].detail;
  EXPECT_NEAR(m["B1-short-period"].ladder.front().rel_error, 0.96 / 36, 0.002);
  // (9.6) against the exact (7.38) at the aperiodic limit: error 3 nu^2/kr of B (derived), the
  // measured coefficient within 2% of it at the finest rung (the O(1/x^2) term: 3/576 of it).
  const ClaimRecord& c96 = m["9.6-vs-exact"];
  EXPECT_NEAR(c96.ladder.back().rel_error / c96.ladder.back().parameter, 3.0, 0.06) << c96.detail;
  // The ratio e: 2.575 at kr = 36 nu^2 is e (1 - 2 nu^2/kr), the derivation's next term with its
  // coefficient 2 (rule (c)): an approximation.
  EXPECT_NEAR(m["ratio-e"].ladder.front().rel_error, std::numbers::e / 2.575 - 1, 0.001);  // relative to the ratio
  // "Periods of the order of 10-15 min" (+-5 min) correspond to 6-9 nu: 8.44 nu at 10 min is
  // within 0.5 + 4.2 nu of 9 (read to the 9's digit alone, it was not), 5.63 nu at 15 min
  // within 0.5 + 1.9 nu of 6, the end nearer its bound, judged.
  EXPECT_TRUE(claim_holds(m["periods-10-15-min"])) << m["periods-10-15-min"].detail;
  EXPECT_NEAR(*observed(m["periods-10-15-min"]), 5.625, 0.001);
}

// Merkin: (2.8)-(2.10) against the twice-differentiated inertial position (to rounding), the
// μ-expansions at order 2, (1.6) at order 1 with its maximum 5.94' near 45°, Q_x : Q'_x = 2.
TEST(Claims, Merkin) {
  auto k = claims_of("m2-kinematics");
  for (const char* n :
       {"accel-2.9", "accel-2.8", "accel-2.10", "identity-2.4", "wgs84-meridian-50", "wgs84-prime-vertical-50"}) {
    EXPECT_TRUE(claim_holds(k[n])) << n << ": " << k[n].detail;
  }
  EXPECT_LE(*observed(k["accel-2.9"]), 1e-12);
  auto f = claims_of("m3-first-order");
  // Each on its own scale: order 2 for the O(1) quantities, order 1 for the two that are
  // themselves O(mu) (mu-dot, V-y), whose first-order forms are their leading terms.
  for (const char* n : {"R1/R2", "tan-theta", "sin-theta", "cos-theta", "V-x", "omega1", "w-zeta", "w-x", "w-y"}) {
    EXPECT_NEAR(*observed(f[n]), 2.0, kClaimOrderTol) << n;
    EXPECT_TRUE(claim_holds(f[n])) << n << ": " << f[n].detail;
  }
  for (const char* n : {"mu-dot", "V-y", "w-x-3.9", "w-y-3.9", "w-z-3.9"}) {
    EXPECT_NEAR(*observed(f[n]), 1.0, kClaimOrderTol) << n;
    EXPECT_TRUE(claim_holds(f[n])) << n << ": " << f[n].detail;
  }
  // 0.00675 is e² to first order in the flattening (2/296.3 = 0.0067499), the paper's premise;
  // the exact e² = 0.0067385 is in the detail.
  EXPECT_TRUE(claim_holds(f["mu-range"])) << f["mu-range"].detail;
  EXPECT_NEAR(*observed(f["mu-range"]), 2 / 296.3, 1e-15);
  EXPECT_NE(f["mu-range"].detail.find("0.0067385"), std::string::npos) << f["mu-range"].detail;
  auto d = claims_of("m1-deflection");
  EXPECT_TRUE(claim_holds(d["max-deflection"]));
  EXPECT_NEAR(*observed(d["max-deflection"]), 5.943, 0.001);
  EXPECT_NEAR(*observed(d["first-order"]), 1.0, kClaimOrderTol);
  auto q = claims_of("m4-force-ratio");
  EXPECT_TRUE(claim_holds(q["ratio-2"]));
  EXPECT_NEAR(*observed(q["ratio-2"]), 2.0, 1e-4);
}

// Merkin §5: with (5.3) the frame keeps the true vertical to the solvers' tolerance (drift
// inside 1e-8/min|cos eps| for every realisable run); some motions are not realisable with
// M'_x = 0; the equilibrium is not stable (a 1e-5 start grows ~120x in 10^4 s); Ishlinsky's
// moments show the pseudo-horizon: tilt = nu to 3.4e-3 relative, 10-80 deg.
TEST(Claims, Gyroframe) {
  auto m = claims_of("m5-gyroframe-merkin");
  EXPECT_TRUE(claim_holds(m["true-vertical"])) << m["true-vertical"].detail;
  EXPECT_FALSE(claim_holds(m["realisable"]));
  EXPECT_FALSE(claim_holds(m["perturbed-envelope"])) << m["perturbed-envelope"].detail;
  auto i = claims_of("m5-gyroframe-ishlinsky");
  EXPECT_TRUE(claim_holds(i["pseudo-horizon"])) << i["pseudo-horizon"].detail;
  EXPECT_LE(*observed(i["pseudo-horizon"]), 1e-2);
  EXPECT_TRUE(claim_holds(i["equilibrium-holds"]));
  EXPECT_TRUE(claim_holds(i["pseudo-horizon-moving"])) << i["pseudo-horizon-moving"].detail;
}

// The papers' later statements: §8's formulas, the accumulation factor, e^pi and Bulgakov's
// damping time; §9's least value at lambda = pi/2; Merkin's accelerometer and (2.13).
TEST(Claims, PapersRoundTwo) {
  auto r7 = claims_of("r7-worst-case");
  // (8.1) prints exp(+st/2): the impulse response is matched by exp(-st/2) to rounding.
  EXPECT_EQ(r7["8.1-exponent"].status, gyro::ClaimStatus::erratum) << r7["8.1-exponent"].detail;
  EXPECT_GT(*observed(r7["8.1-exponent"]), 1e3);  // as printed, against the kernel
  EXPECT_NE(r7["8.1-exponent"].detail.find("matched to 4.2e-16"), std::string::npos) << r7["8.1-exponent"].detail;
  EXPECT_EQ(r7["8.13-reference"].status, gyro::ClaimStatus::erratum);
  for (const char* n : {"8.10-second-quadrant", "accumulation-grows", "e-pi", "bulgakov-tau"})
    EXPECT_TRUE(claim_holds(r7[n])) << n << ": " << r7[n].detail;
  EXPECT_LE(*observed(r7["8.10-second-quadrant"]), 1e-12);
  EXPECT_NE(r7["8.10-second-quadrant"].detail.find("700 of 700"), std::string::npos)
      << r7["8.10-second-quadrant"].detail;
  auto r9 = claims_of("r9-short-period");
  EXPECT_TRUE(claim_holds(r9["least-at-pi-2"])) << r9["least-at-pi-2"].detail;
  auto m1 = claims_of("m1-deflection");
  EXPECT_TRUE(claim_holds(m1["accelerometer"])) << m1["accelerometer"].detail;
  EXPECT_NEAR(*observed(m1["accelerometer"]), 1.0, kClaimOrderTol);
  auto m3 = claims_of("m3-first-order");
  EXPECT_TRUE(claim_holds(m3["w-xi-eta-2.13"])) << m3["w-xi-eta-2.13"].detail;
}

// The statements not measured are in the audit with their reasons: each names a built-in case,
// has a reason, and verify reports it as not applicable — never a pass, never a finding.
TEST(Claims, UnmeasuredStatementsCarryTheirReasons) {
  int total = 0;
  for (const auto& c : case_list()) {
    const VerifyDocument doc = verify_claims(*c);
    for (const auto& r : doc.claims) {
      if (r.status != gyro::ClaimStatus::not_measured) continue;
      ++total;
      EXPECT_EQ(r.verdict, Verdict::not_applicable) << r.case_id << " " << r.claim;
      EXPECT_GT(r.detail.size(), 40u) << r.case_id << " " << r.claim;
      EXPECT_FALSE(r.source.empty()) << r.claim;
    }
  }
  EXPECT_EQ(total, 1);  // the unmeasured statements the cases carry (Case::unmeasured)
}
