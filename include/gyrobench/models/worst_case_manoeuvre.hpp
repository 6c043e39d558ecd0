// Roitenberg (1943) §7: Bulgakov's worst-case manoeuvre in the geographic axes of (7.7) and the
// Duhamel solution (7.19) along it — the mathematics of the r7/r9 cases, no integrator.
#pragma once

#include "gyrobench/models/ballistic.hpp"
#include "gyrobench/models/geographic_model.hpp"

#include <array>

namespace gyro::roitenberg {

// One instrument and manoeuvre of the worst-case analysis.
struct WorstCaseSetup {
  GeographicParams gp;
  Ballistic bp;
  WorstCase wc;    // (7.20)-(7.38) for bp
  double vm, chi;  // full speed, direction of the line of motion (from east)
  int reversals;   // N
  double T;        // the evaluation time
};

// The first reversal index with σ_n > 0 (1, or 2 when ε + λ > π, possible for kr < ν²).
int first_reversal(const WorstCase& w);

// The worst-case manoeuvre for evaluation at T: v = ±v_m e^{iχ}, reversing at T − σ_n (7.28) for
// N consecutive n, the signs alternating so that every reversal adds to W(T); optionally one
// more reversal at T itself.
VelocityHistory worst_history(const WorstCaseSetup& s, int N, double T, bool end_reversal = false);

// W(t), Θ(t) by the Duhamel solution (7.19): a sum of impulse responses over the jumps.
std::array<cplx, 2> duhamel(const WorstCaseSetup& s, const VelocityHistory& h, double t);

// The state (w1, θ1) of (7.7) at t: the no-deviation state (7.9) plus W, Θ (7.12).
State<4> geographic_state(const WorstCaseSetup& s, const VelocityHistory& h, double t);

}  // namespace gyro::roitenberg
