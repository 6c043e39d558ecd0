// What the Merkin cases share: the choice of ellipsoid.
#pragma once

#include "gyrobench/verify/case.hpp"

#include "gyrobench/models/ellipsoid.hpp"

#include <string>

namespace gyro {

// Merkin's own figure of the Earth by default (a = 6378.4 km, 1/296.3), WGS84 on request.
inline ParamSpec ellipsoid_param() {
  return {"wgs84", 0.0, "",
          "1: the WGS84 ellipsoid (a = 6378137 m, 1/298.257223563) instead of Merkin's "
          "a = 6378.4 km, 1/296.3",
          Domain::flag};
}

inline merkin::Ellipsoid case_ellipsoid(const ParamMap& v) {
  const auto it = v.find("wgs84");
  return it != v.end() && it->second == 1 ? merkin::wgs84() : merkin::merkin_ellipsoid();
}

}  // namespace gyro
