// The r7 claims that check the §7–§8 model itself rather than a printed number: §8's single
// velocity change, the bound W_m(∞) over random admissible manoeuvres, (7.19) for a smooth
// velocity history, and (7.2)–(7.6) (geographic against track axes).
#pragma once

#include "ballistic_case.hpp"

#include "gyrobench/verify/case.hpp"

#include <vector>

namespace gyro::ballistic_case {

// §8: one instantaneous velocity change: (8.1)–(8.4), C1 > C0.
std::vector<ClaimRecord> single_change_claims(const Setup& s);
// §8's statements on the formulas themselves: (8.1)'s exponent, (8.10) and its quadrant,
// (8.12)-(8.13)'s substitution, the accumulation factor against s; e^pi and Bulgakov's damping
// time (the §7 example).
std::vector<ClaimRecord> section8_claims(const Setup& s);
// §7's worked example at s = 1.73 nu and §8's C1 > C0 (section7_example.cpp).
std::vector<ClaimRecord> section7_example_claims();
// No admissible manoeuvre (|v| <= v_m, random reversals) exceeds W_m(∞).
ClaimRecord bound_claim(const Setup& s, unsigned seed);
// (7.19) for a smooth velocity history, by quadrature against the numerical solution.
ClaimRecord duhamel_smooth_claim(const Setup& s, unsigned seed);
// (7.2)–(7.6): the deviations in geographic and in track axes are one motion.
ClaimRecord track_geographic_claim(const Setup& s, unsigned seed);
// (7.15): at s = 0 with Schuler tuning the vertical stays at (w*, theta*) for any motion.
ClaimRecord equilibrium_715_claim(const Setup& s, unsigned seed);

}  // namespace gyro::ballistic_case
