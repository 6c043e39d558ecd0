// Case files for Ishlinsky's gyroframe, the reading: the frame, the ellipsoid, a smooth motion and
// the start offsets, each key checked (no solver: the case is built in gyroframe.cpp).
#include "reader.hpp"

#include "gyrobench/models/ellipsoid.hpp"

namespace gyro::case_file_detail {

using namespace merkin;

GyroframeFileSpec parse_gyroframe(const toml::table& root, const std::string& name) {
  GyroframeFileSpec g;
  const Reader in(*table_at(root, "instrument", name, true), name, "[instrument]",
                  {"model", "moments", "B", "ml", "sphere_radius_m"});
  const std::string mo = in.text("moments").value_or("");
  in.require(mo == "merkin" || mo == "ishlinsky", "moments",
             "must be \"merkin\" ((5.3): the true vertical) or \"ishlinsky\" ((5.4), made for a sphere)");
  g.frame.moments = mo == "merkin" ? Moments::merkin : Moments::ishlinsky;
  g.frame.B = in.required("B");
  in.require(g.frame.B > 0, "B", "must be > 0 (each gyro's angular momentum, N m s)");
  g.frame.ml = in.required("ml");
  in.require(g.frame.ml > 0, "ml", "must be > 0 (the pendulosity, kg m)");
  in.require(g.frame.moments == Moments::ishlinsky || !in.has("sphere_radius_m"), "sphere_radius_m",
             "belongs to Ishlinsky's moments (5.4) only");
  // ---- the ellipsoid ----------------------------------------------------------------------------
  const toml::table* et = table_at(root, "earth", name, false);
  static const toml::table empty;
  const Reader earth(et ? *et : empty, name, "[earth]", {"ellipsoid", "latitude_deg", "longitude_deg"});
  const std::string el = earth.text("ellipsoid").value_or("merkin");
  earth.require(el == "merkin" || el == "wgs84", "ellipsoid",
                "must be \"merkin\" (a = 6378.4 km, 1/296.3, (2.1)) or \"wgs84\"");
  g.earth = el == "wgs84" ? wgs84() : merkin_ellipsoid();
  const double lat = earth.number("latitude_deg", 0);
  earth.require(std::abs(lat) <= 80, "latitude_deg", "must be in [-80, 80] for the gyroframe");
  g.lat0 = lat * kDeg;
  g.lon0 = earth.number("longitude_deg", 0) * kDeg;
  g.frame.R_sphere = in.number("sphere_radius_m", R1(g.earth, g.lat0));  // (5.4)'s sphere: the local R1
  in.require(g.frame.R_sphere > 0, "sphere_radius_m", "must be > 0 (m)");
  // ---- the motion -------------------------------------------------------------------------------
  const toml::table* mt = table_at(root, "manoeuvre", name, true);
  for (const char* k : {"segment", "track"})
    if (const toml::node* n = mt->get(k))
      throw CaseFileError(
          fmt::format("{}:{}:{}: [manoeuvre].{}: the gyroframe takes a smooth motion (speed, "
                      "course_deg and their swings): Merkin's moments (5.3) need v''",
                      name, n->source().begin.line, n->source().begin.column, k));
  const Reader man(
      *mt, name, "[manoeuvre]",
      {"speed", "course_deg", "speed_swing", "speed_swing_period_s", "course_swing_deg", "course_swing_period_s"});
  g.speed = man.number("speed", 0);
  man.require(g.speed >= 0, "speed", "must be >= 0 (m/s)");
  g.course = man.number("course_deg", 0) * kDeg;
  g.speed_swing = man.number("speed_swing", 0);
  man.require(g.speed_swing >= 0 && g.speed_swing <= g.speed, "speed_swing",
              "must be in [0, speed] (the speed speed + speed_swing sin(2 pi t/T) stays >= 0)");
  man.require(!man.has("speed_swing_period_s") || man.required("speed_swing_period_s") > 0, "speed_swing_period_s",
              "must be > 0 (s)");
  man.require(g.speed_swing == 0 || man.has("speed_swing_period_s"), "speed_swing", "needs speed_swing_period_s");
  g.speed_swing_period = man.number("speed_swing_period_s", 1);
  g.course_swing = man.number("course_swing_deg", 0) * kDeg;
  man.require(!man.has("course_swing_period_s") || man.required("course_swing_period_s") > 0, "course_swing_period_s",
              "must be > 0 (s)");
  man.require(g.course_swing == 0 || man.has("course_swing_period_s"), "course_swing_deg",
              "needs course_swing_period_s");
  g.course_swing_period = man.number("course_swing_period_s", 1);
  // ---- the start --------------------------------------------------------------------------------
  if (const toml::table* it = table_at(root, "initial", name, false)) {
    const Reader init(*it, name, "[initial]",
                      {"alpha", "beta", "gamma", "alpha_arcmin", "beta_arcmin", "gamma_arcmin", "eps_deg"});
    double* d[] = {&g.d_alpha, &g.d_beta, &g.d_gamma};
    const char* names[] = {"alpha", "beta", "gamma"};
    for (int k = 0; k < 3; ++k) {
      const std::string am = std::string(names[k]) + "_arcmin";
      init.require(!(init.has(names[k]) && init.has(am.c_str())), names[k], "is given twice (rad and arcmin)");
      *d[k] = init.has(am.c_str()) ? init.required(am.c_str()) * kArcmin : init.number(names[k], 0);
    }
    if (auto e = init.number("eps_deg")) {
      init.require(*e > 0 && *e < 180, "eps_deg", "must be in (0, 180) (the gyros' angle to the frame, deg)");
      g.eps0 = *e * kDeg;
    }
  }
  return g;
}

}  // namespace gyro::case_file_detail
