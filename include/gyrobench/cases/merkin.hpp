// Merkin (1963), the Earth's oblateness and the gyro-horizon-compass: the case families, each
// appending its cases to a list (cases/merkin/).  The registry (gyrobench/cases/registry.hpp)
// calls them in its order.
#pragma once

#include "gyrobench/verify/case.hpp"

namespace gyro {

void register_merkin_kinematics_cases(CaseList& out);  // §2-§3, the ship on the ellipsoid (kinematics.cpp)
void register_merkin_gravity_cases(CaseList& out);     // §1, §4, gravity and forces (gravity.cpp)
void register_merkin_gyroframe_cases(CaseList& out);   // §5, Merkin's frame (gyroframe.cpp)
void register_merkin_ishlinsky_cases(CaseList& out);   // §5, Ishlinsky's sphere (ishlinsky.cpp)

}  // namespace gyro
