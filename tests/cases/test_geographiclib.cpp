// GeographicLib as Merkin's second reference: the three claims hold on the cases' defaults, and
// each comparison can fail — GeographicLib reads the ellipsoid from a and f only, so an ellipsoid
// whose e^2 disagrees with its f (e^2 = 2f, Merkin's first order, not 2f - f^2) shows in every one.
#include "cases/merkin/geographiclib_reference.hpp"
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/models/constants.hpp"
#include "tests/cases/claims_of.hpp"

#include <map>

#include <gtest/gtest.h>

using namespace gyro;
namespace gl = gyro::merkin_geographiclib;

namespace {

// Merkin's ellipsoid with e^2 = 2f: R1 and R2 off by about f^2/2 = 5.7e-6 of themselves.
merkin::Ellipsoid first_order_e2() {
  merkin::Ellipsoid E = merkin::merkin_ellipsoid();
  E.e2 = 2 * E.f;
  return E;
}

}  // namespace

TEST(GeographicLib, ClaimsHold) {
  auto k = claims_of("m2-kinematics");
  for (const char* n : {"radii-geographiclib", "rates-geographiclib"}) {
    EXPECT_TRUE(claim_holds(k[n])) << n << ": " << k[n].detail;
    EXPECT_NE(k[n].truth.find("GeographicLib"), std::string::npos);  // the report names the reference
  }
  auto d = claims_of("m1-deflection");
  EXPECT_TRUE(claim_holds(d["deflection-geographiclib"])) << d["deflection-geographiclib"].detail;
}

TEST(GeographicLib, RadiiCanFail) {
  EXPECT_LE(gl::radii_residual(merkin::merkin_ellipsoid()), 1e-14);
  EXPECT_GT(gl::radii_residual(first_order_e2()), 1e-6);
}

TEST(GeographicLib, DeflectionCanFail) {
  // The angle is about U^2 R1 sin 2 phi / 2g: R1 off by 5.7e-6 of itself moves it by that share
  // of 1.7e-3 rad, 1e-8 rad, far above the claim's 1e-14.
  EXPECT_LE(gl::normal_gravity_deflection(merkin::merkin_ellipsoid(), gl::wgs84_GM()).residual, 1e-14);
  EXPECT_GT(gl::normal_gravity_deflection(first_order_e2(), gl::wgs84_GM()).residual, 1e-10);
}

TEST(GeographicLib, RhumbCanFail) {
  // A 20 000 s voyage at ~10 m/s: a rhumb line on the wrong e^2 drifts by metres.
  const auto tr = merkin_tracks::random_track(3, 5, 30 * constants::deg, false, first_order_e2());
  EXPECT_GT(gl::rhumb_residual_m(tr, 20000, 100), 1e-3);
}
