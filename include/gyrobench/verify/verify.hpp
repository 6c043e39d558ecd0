// The verification rules: one case instance × one solver → verdicts with the numbers behind them.
//
// Rules (each constant below carries its reason):
//   exact propagator   rel l∞ error <= 1e-12
//   adaptive solvers   rel l∞ error at rtol = 1e-10 <= max(1e-8, 2√N × 1e-10 × steps) for a
//                      multistep method (the sum of the local errors, see kAdaptiveTol), or
//                      max(1e-8, 2√N × 1e-10 × rate × span × max(1, error ratio)) for a
//                      one-step pair (one_step_error_bound, SolverInfo::error_ratio); the error
//                      falls as rtol falls over 1e-4 ... 1e-12
//                      on the rungs where the tolerance binds (verify_tolerance.cpp)
//   fixed-step solvers observed order from step halving = declared order ± 0.15, on a ladder
//                      chosen from the declared order (verify_order.cpp)
#pragma once

#include "gyrobench/results/records.hpp"
#include "gyrobench/verify/metrics.hpp"

#include <optional>
#include <string>
#include <vector>

namespace gyro {

// Verdict, VerifyRow, LadderPoint and ClaimRecord are the results schema's (results/records.hpp).

// Pass thresholds (relative l∞ errors).
// expm: the only errors are those of the step's matrix functions — the closed form's series and
// doublings on a segment of two complex equations, Eigen's scaled Padé approximant on any other
// (solvers/closed_form_step.hpp, solvers/expm_segment.hpp) — and of rounding in the ~1e3
// matrix-vector products of an output grid: all O(1e-15) relative per step.  1e-12 leaves three
// decades for the accumulation over long grids, and still catches any modelling slip.
inline constexpr double kExactTol = 1e-12;
// Adaptive at rtol 1e-10 (atol = rtol × state scale): every solver holds the local error of
// each step to about rtol × (scale + |x|) ≤ 2 rtol × scale per component (odeint in the max norm;
// CVODE in the weighted RMS norm, which lets one component reach √N times that).  On these
// stable (damped or neutrally stable) systems a local error is carried forward without growth,
// so the global error is at most the sum of the local ones (Hairer–Nørsett–Wanner I, §II.3,
// "Lady Windermere's fan"):
//     rel linf ≤ max(100 rtol, 2 √N × rtol × accepted steps).
// The 100 rtol floor is the bound for short runs; the step sum is what a long run of a
// multistep method accumulates (CVODE leaves up to ~1000 rtol on runs of 300–2250 steps, where
// the one-step pairs leave ~rtol: each method is judged by the bound its own controller implies).
inline constexpr double kAdaptiveRtol = 1e-10;
inline constexpr double kAdaptiveTol = 1e-8;  // the 100 rtol floor
double adaptive_error_bound(double rtol, long accepted_steps, std::size_t dim);
// A one-step method (MethodClass::one_step) carries the higher-order solution of its pair, whose
// local error is the estimate's times O(h x rate) (Hairer–Nørsett–Wanner I, §II.4: the error of
// order q against the estimate of order q - 1): a step of length h leaves about h x rate x
// 2 √N rtol, and the sum over the span T is
//     rel linf ≤ max(100 rtol, 2 √N × rtol × rate × T),
// the time integrated in units of the fastest rate, whatever the steps; the caller passes
// rate × T × max(1, κ), κ the pair's error ratio (SolverInfo::error_ratio: a pair whose estimate
// sees a fifth of its error, ARK4(3)7's explicit table, leaves five times as much).  Honest pairs of ARKODE
// and odeint leave at most 0.55 of it on the battery's cases; Verner 6(5) under ARKODE 6.4's
// stage reuse (order 3) leaves 13–21 times it on r3-fixed-base and r6-schuler.
double one_step_error_bound(double rtol, double rate_times_span, std::size_t dim);
// An adaptive solver's options at `rtol`, atol = rtol x scale in the state's units (the same
// relative demand on a state of size `scale`).  Throws CaseInputError, naming the scale, when that
// atol is not below 1: the states are too large for any tolerance relative to them (a case file's
// speed of 3e8 m/s, say), which is the input's problem, not the solver's.
SolverOptions adaptive_options(double rtol, double scale);
// Observed order must match the declared order within this (as Boost.Odeint's
// order_of_convergence test), plus half the spread of the fitted per-halving slopes; the step
// ladder is chosen to sit in the asymptotic range.
inline constexpr double kOrderTol = 0.15;
// Tolerance ladder for proportionality.
inline const std::vector<double> kRtolLadder = {1e-4, 1e-6, 1e-8, 1e-10, 1e-12};
// Errors below this (relative) are at the round-off floor and carry no slope information:
// ~1e3–1e4 steps of rounding in states of size 1, plus the reference's own rounding (the
// isometric-latitude difference of a rhumb line loses three digits).
inline constexpr double kRoundoffFloor = 1e-12;
// Complex and real forms are the same system computed two ways: they must agree to rounding.
inline constexpr double kFormsTol = 1e-13;

std::vector<VerifyRow> verify_solver(const std::string& case_id, const CaseRun& run, const Solver& solver);

// The claims of a case, measured once: one ClaimRecord per claim (verdict pass when the claim
// holds as measured, "finding" when it does not: the numbers say by how much), and in `checks`
// a failed row per solver that failed inside a claim (check "claim-solve") or, when the claims
// cannot be evaluated at all, one failed row (solver and check "claims").
VerifyDocument verify_claims(const Case& c, const ParamMap& overrides = {});

// The dt ladder used for fixed-step order checks: c / fastest_rate, c = 0.2, 0.1, 0.05, 0.025.
std::vector<double> dt_ladder(const CaseRun& run);

}  // namespace gyro
