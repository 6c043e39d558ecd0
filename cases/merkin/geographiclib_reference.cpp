// GeographicLib as Merkin's second reference (geographiclib_reference.hpp).  GeographicLib works
// in degrees; everything here converts at the call.
#include "geographiclib_reference.hpp"

#include "gyrobench/models/constants.hpp"

#include <GeographicLib/Config.h>
#include <GeographicLib/Constants.hpp>
#include <GeographicLib/Ellipsoid.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <GeographicLib/Rhumb.hpp>

#include <cmath>

namespace gyro::merkin_geographiclib {

using constants::deg;

std::string version() { return std::string("GeographicLib ") + GEOGRAPHICLIB_VERSION_STRING; }

double wgs84_GM() { return GeographicLib::Constants::WGS84_GM(); }

double radii_residual(const Ellipsoid& E) {
  const GeographicLib::Ellipsoid g(E.a, E.f);
  double worst = 0;
  for (int i = 0; i < 180; ++i) {
    const double phi = 0.5 * i;
    const double r1 = merkin::R1(E, phi * deg), r2 = merkin::R2(E, phi * deg);
    worst = std::max({worst, std::abs(r1 - g.TransverseCurvatureRadius(phi)) / r1,
                      std::abs(r2 - g.MeridionalCurvatureRadius(phi)) / r2});
  }
  return worst;
}

double rhumb_residual_m(const Track& tr, double T, int n) {
  const GeographicLib::Rhumb rh(tr.E.a, tr.E.f, true);
  double worst = 0;
  for (int k = 0; k <= n; ++k) {
    const double t = T * k / n;
    const std::size_t i = tr.index(t);
    const auto& l = tr.legs[i];
    const double tau = t - l.t0, s = l.v0 * tau + 0.5 * l.a * tau * tau;
    double lat = 0, lon = 0, area = 0;
    rh.GenDirect(tr.start_phi[i] / deg, tr.start_lam[i] / deg, l.chi / deg, s,
                 GeographicLib::Rhumb::LATITUDE | GeographicLib::Rhumb::LONGITUDE | GeographicLib::Rhumb::LONG_UNROLL,
                 lat, lon, area);
    const auto ours = tr.exact(t);
    const double north = (ours[0] - lat * deg) * merkin::R2(tr.E, ours[0]);
    const double east = (ours[1] - lon * deg) * merkin::R1(tr.E, ours[0]) * std::cos(ours[0]);
    worst = std::max(worst, std::hypot(north, east));
  }
  return worst;
}

DeflectionComparison normal_gravity_deflection(const Ellipsoid& E, double GM) {
  const GeographicLib::NormalGravity ng(E.a, GM, E.U, E.f, true);
  DeflectionComparison out;
  for (int i = 1; i <= 89 * 4; ++i) {
    const double lat = 0.25 * i;
    double X = 0, Y = 0, Z = 0;
    ng.Earth().Forward(lat, 0, 0, X, Y, Z);
    double gx = 0, gy = 0, gz = 0, Gx = 0, Gy = 0, Gz = 0;
    ng.U(X, Y, Z, gx, gy, gz);   // gravity: attraction plus centrifugal
    ng.V0(X, Y, Z, Gx, Gy, Gz);  // the attraction alone
    const double cross = std::hypot(gy * Gz - gz * Gy, gz * Gx - gx * Gz, gx * Gy - gy * Gx);
    const double angle = std::atan2(cross, gx * Gx + gy * Gy + gz * Gz);
    Ellipsoid F = E;
    F.g = std::hypot(gx, gy, gz);  // (1.3) with the normal gravity at this latitude
    const double ours = merkin::deflection_exact(F, lat * deg);
    out.residual = std::max(out.residual, std::abs(ours - angle));
    if (angle > out.largest) {
      out.largest = angle;
      out.at = lat * deg;
    }
  }
  return out;
}

}  // namespace gyro::merkin_geographiclib
