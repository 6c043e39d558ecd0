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

// The systems Merkin's cases are of (CaseInfo::system).
inline constexpr const char* kSystemEllipsoid =
    "a point moving on the ellipsoidal Earth: its kinematics (2.3)-(2.10) and gravity (1.3)-(1.6), (4.1)-(4.2)";
inline constexpr const char* kSystemIshlinsky =
    "Ishlinsky's gyroframe (the gyro-horizon-compass) with his moments (5.4)";
inline constexpr const char* kSystemMerkin =
    "the gyro-horizon-compass on the ellipsoid with Merkin's moments (5.1)-(5.3)";
// The system m1-deflection's gyrocompass claims are about (ClaimRecord::system): no case
// integrates it, its equilibrium is the statement.
inline constexpr const char* kSystemGyrocompass =
    "the pendulous gyrocompass of Schuler's period, the paper's comparison (its equations derived here by Resal's "
    "theorem)";

}  // namespace gyro
