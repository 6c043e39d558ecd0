// Every physical constant used by gyrobench, with its source.
//
// The papers use their own values; a tight comparison with a printed number must use the
// paper's value, so each is named after its source rather than "the" value.
#pragma once

#include <numbers>

namespace gyro::constants {

// ---- Roitenberg (1943) ---------------------------------------------------------------
// sqrt(gR) = 7904.46 m/s, printed with (7.38) ("√(gR) = 7904.46 м/сек, 1/√(gR) = 1.27e-4").
inline constexpr double roitenberg_sqrt_gR = 7904.46;  // m/s
// g is not printed; 9.81 m/s^2 is the value of the period's Soviet texts (Bulgakov 1939).
inline constexpr double roitenberg_g = 9.81;  // m/s^2
// R follows from the two above: R = (sqrt(gR))^2 / g = 6.3690e6 m.
inline constexpr double roitenberg_R = roitenberg_sqrt_gR * roitenberg_sqrt_gR / roitenberg_g;
// Earth rate as used in the footnote of §6 ("45 × 7.3 × 10^-5 sin φ").
inline constexpr double roitenberg_U = 7.3e-5;  // rad/s
// Schuler period quoted throughout (§6): T = 84.4 min.
inline constexpr double roitenberg_schuler_period_min = 84.4;

// Example of §4 (rolling): T = 300 s, k = r = 0.02 1/s, s ≈ 0.01 1/s, rolling period 10 s,
// ϑ/g = 0.123 (a wave slope of 7°).  Also the default parameters of the §3–§5 cases.
inline constexpr double roitenberg_k = 0.02;                // 1/s
inline constexpr double roitenberg_r = 0.02;                // 1/s
inline constexpr double roitenberg_s = 0.01;                // 1/s
inline constexpr double roitenberg_roll_period = 10.0;      // s
inline constexpr double roitenberg_roll_amplitude = 0.123;  // ϑ/g, rad

// ---- Merkin (1963) -------------------------------------------------------------------
// (2.1): a = 6378.4 km, flattening α = (a − b)/a = 1/296.3 (Hayford / Krasovsky-era values).
inline constexpr double merkin_a = 6378.4e3;  // m
inline constexpr double merkin_flattening = 1.0 / 296.3;

// ---- WGS84 (NIMA TR8350.2) --------------------------------------------------------------
inline constexpr double wgs84_a = 6378137.0;  // m
inline constexpr double wgs84_inv_flattening = 298.257223563;
// Earth rate.  Several values are in use (7.292115, 7.2921151467, 7.2921155, 7.2921157
// ×1e-5); tight comparisons must name theirs.  gyrobench's Merkin cases use this one (Merkin
// prints none).
inline constexpr double wgs84_omega = 7.292115e-5;  // rad/s

// ---- Unit conversions -------------------------------------------------------------------
inline constexpr double deg = std::numbers::pi / 180.0;
inline constexpr double arcmin = deg / 60.0;
inline constexpr double arcsec = deg / 3600.0;
inline constexpr double knot = 1852.0 / 3600.0;  // m/s (international nautical mile)

}  // namespace gyro::constants
