// GeographicLib (C. F. F. Karney; Debian libgeographiclib-dev) as Merkin's second reference: the
// ellipsoid's radii of curvature, the rhumb line that (2.6) integrates along a voyage, and the
// angle between gravity and attraction from the normal gravity field.  Each function returns
// the largest difference from gyrobench's own computation, for a claim to judge.
#pragma once

#include "tracks.hpp"

#include <string>

namespace gyro::merkin_geographiclib {

using merkin::Ellipsoid;
using merkin_tracks::Track;

// "GeographicLib 2.1.2": the version the build links.
std::string version();

// R1 (prime vertical, GeographicLib's TransverseCurvatureRadius) and R2 (meridian,
// MeridionalCurvatureRadius) of (2.3) at every 0.5 deg of latitude in [0, 89.5]: the largest
// relative difference of either.
double radii_residual(const Ellipsoid& E);

// The track's exact rhumb lines (the closed form of (2.6), gyrobench's meridian arc and isometric
// latitude) against GeographicLib's Rhumb (exact) leg by leg, each leg from gyrobench's start:
// the largest distance between the two positions, in metres, at n + 1 times in [0, T].
double rhumb_residual_m(const Track& tr, double T, int n);

// The angle between gravity (normal gravity: the gradient of the potential U, normal to the
// ellipsoid) and the attraction (the gradient of V0 alone) on the ellipsoid's surface, from
// GeographicLib's NormalGravity with mass constant GM, against the exact angle of (1.3) with g
// the normal gravity there: the largest difference (rad) over 1..89 deg, and GeographicLib's
// largest angle (rad) and its latitude (rad).
struct DeflectionComparison {
  double residual = 0, largest = 0, at = 0;
};
DeflectionComparison normal_gravity_deflection(const Ellipsoid& E, double GM);

// WGS84's mass constant GM (m^3/s^2), GeographicLib's Constants::WGS84_GM().
double wgs84_GM();

}  // namespace gyro::merkin_geographiclib
