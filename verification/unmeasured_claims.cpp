// The papers' statements that gyrobench does not measure (yet), each with the reason, as claims
// of status "not measured" (verdict not applicable): they stand in the audit beside the
// measured ones, so the list of what the papers say is complete and a reader sees what is not
// checked and why.  The list was read against both papers end to end; a statement that
// becomes measurable moves from here into its case's claims.
#include "unmeasured_claims.hpp"

#include <string>
#include <vector>

namespace gyro {

namespace {

struct Unmeasured {
  const char* case_id;
  const char* name;
  const char* source;
  const char* statement;
  const char* reason;
};

// clang-format off
const Unmeasured kUnmeasured[] = {
    {"r2-nutation", "derivation-2.1-2.11", "Roitenberg (1943) (2.1)-(2.11)",
     "the full equations (2.11) of the four gyros on the pendulum, derived from (2.1)-(2.10)",
     "(2.11) is checked only through its limit (2.12) (claims *-limit): an independent check of its inertia terms "
     "needs a multibody model of the four gyroscopes and the pendulum, which neither paper gives"},
    {"r2-nutation", "springs-2.13", "Roitenberg (1943) (2.13)",
     "R1/2H = R2/H = r: the two springs' constants give both precession equations the same r",
     "R1 and R2 appear only inside the derivation (2.1)-(2.10); the model starts at (2.12) with r one parameter, so "
     "the relation cannot be measured without that derivation"},
    {"r4-rolling-fast", "one-gyro-13.4", "Roitenberg (1943) §4",
     "an ordinary one-gyro pendulum with a vertical gyro swings by 13.4' on the same rolling",
     "needs a one-gyro pendulum model, which the paper does not give (it cites Bulgakov's book); the four-gyro "
     "vertical's 13.4' (delta) is measured (example-gyro)"},
    {"r5-fast-circulation", "max-at-180", "Roitenberg (1943) (5.27)",
     "the largest deviation in a circulation is at omega t = 180 deg and it vanishes at 360 deg",
     "measured through the states at those instants: reversal-state-* (180 deg: gamma = -2kv/g) and "
     "same-course-* (360 deg: w, theta -> 0), each on its own scale; the argmax itself is not fitted"},
    {"r5-fast-circulation", "law-5.33", "Roitenberg (1943) (5.33)",
     "after a fast reversal beta = 2 (sqrt(kr) v/g) sin qt, gamma = -2 (kv/g) cos qt",
     "its amplitude is measured (reversal-beta-max, (5.34)); the time law needs the free motion from the exact "
     "reversal state, not yet written as a claim"},
    {"r6-schuler", "forms-6.5-6.13", "Roitenberg (1943) (6.5), (6.7), (6.9)-(6.11), (6.13)",
     "the second-order forms (6.5)/(6.7) of (6.3), the relations (6.9)-(6.11) for v1 = iRU cos phi e^(i psi), and "
     "the form of (6.13)",
     "their consequence, (6.13)-(6.16) (the pendulum on the vertical, the gyros following V), is measured on 20 random "
     "and 5 smooth manoeuvres (pendulum-on-vertical, gyros-follow-velocity); the intermediate forms are not"},
    {"r7-worst-case", "equilibrium-7.15", "Roitenberg (1943) (7.15)",
     "with s = 0 and Schuler tuning, w* = 0 and theta* = i(V_E + iV_N)/(rR)",
     "the §6 result in geographic axes; r6-schuler measures it in track axes, and track-geographic shows the two "
     "axes carry one motion; (7.15) itself is not evaluated"},
    {"r7-worst-case", "finite-duration-8.1", "Roitenberg (1943) (8.1)-(8.4)",
     "(8.1)-(8.4) for a manoeuvre of finite duration (the exponential and cosine frozen over it)",
     "measured for the instantaneous limit only (W0-C0, Wmax-C1-t1, 8.1-exponent); the error of freezing the "
     "kernel over a manoeuvre of length t1 (order q t1) is not yet a ladder"},
    {"r7-worst-case", "bulgakov-k-1.118", "Roitenberg (1943) §7",
     "Bulgakov's one-gyro pendulum: k = 1.118 nu minimises its accumulated deviation at s = 0.866 nu, 25'",
     "a one-gyro pendulum result quoted from Bulgakov's book (p. 82): no one-gyro model in the paper "
     "(bulgakov-tau checks the quoted damping time)"},
    {"r9-short-period", "bulgakov-2.058", "Roitenberg (1943) §9",
     "for a one-gyro pendulum with s > 2.058 nu the aperiodic gyro is the best (Bulgakov)",
     "quoted from Bulgakov's book (p. 75); no one-gyro model in the paper"},
    {"r9-short-period", "9.3-as-q-to-0", "Roitenberg (1943) (9.3)",
     "(9.3) stays valid for arbitrarily small q, down to the aperiodic limit",
     "measured through its consequences: aperiodic-limit ((9.4) -> (9.5)) and 9.6-vs-exact ((9.6) against the "
     "exact (7.38) at q = 0, continuous there since #8)"},
    {"r7-worst-case", "figs-9-10", "Roitenberg (1943) Figs. 9, 10",
     "the curves of B, C1, C0 against kr at s = 1.73 nu as printed",
     "the key points the text gives are measured: B's minimum at kr = 2 nu^2 (B-minimum), C1 > C0 for kr > 1.25 "
     "nu^2 (C1-exceeds-C0), and Table 1, the curves' values, cell by cell (table1); the scanned curves carry no "
     "other readable numbers, so they are not digitised"},
    {"m1-deflection", "schuler-gyrocompass", "Merkin (1963) §1",
     "a gyrocompass with Schuler's period shows beta_r exactly equal to (1.6) on a fixed base",
     "needs a gyrocompass model (the paper cites [16] for it); not in either paper"},
    {"m3-first-order", "omega-3.7", "Merkin (1963) (3.7)",
     "omega = omega0 + mu (theta0' - 2 (V_eta^2/V^2) omega0) to first order in mu",
     "needs the exact theta' along the motion (the derivative of (3.1) through phi(t)); omega1 of (3.7) is "
     "measured (omega1)"},
    {"m3-first-order", "omega-x-3.6", "Merkin (1963) (3.6)",
     "omega_e about x° is 0",
     "it holds by the choice of y° along the frame rate's horizontal part ((3.1)); it is used, not re-derived"},
    {"m4-force-ratio", "50-knots", "Merkin (1963) §4",
     "for v <= 50 knots, V^2/R1 << g and Q_z differs little from Q'_z",
     "Q_x : Q'_x = 2 is measured (ratio-2); the vertical components' ratio is not yet a claim"},
    {"m5-gyroframe-merkin", "reduction-5.2-5.4", "Merkin (1963) (5.2)-(5.4)",
     "the reduction of (5.1) at alpha = beta = gamma = 0 to (5.2), its solution (5.3), and Ishlinsky's (5.4) as the "
     "sphere's case",
     "(5.3) and (5.4) are measured as moments that hold the frame (m5-gyroframe-*: the true vertical kept, the "
     "pseudo-horizon shown); the algebra of the reduction is not"},
};
// clang-format on

}  // namespace

std::vector<ClaimResult> unmeasured_claims(const std::string& case_id) {
  std::vector<ClaimResult> out;
  for (const Unmeasured& u : kUnmeasured) {
    if (case_id != u.case_id) continue;
    ClaimResult c;
    c.name = u.name;
    c.source = u.source;
    c.statement = u.statement;
    c.truth = "not measured";
    c.printed = u.statement;
    c.computed = "not measured";
    c.status = kNotMeasured;
    c.holds = true;  // not a finding: verify reports it as not applicable
    c.detail = u.reason;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace gyro
