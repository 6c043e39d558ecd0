// What the fast circulation's two files share (fast_circulation.cpp, the case and its
// approximations; fast_circulation_reversal.cpp, its maxima and the motion after a reversal).
#pragma once

#include "case_common.hpp"

#include <vector>

namespace gyro::rcases {

// (5.20)–(5.34) are for s = 0, with U and v/R dropped (§5).
VerticalParams fast_circ_params(const ParamMap& v);
// Where the deviations are largest in a circulation, and the free motion after a fast reversal.
std::vector<ClaimRecord> reversal_claims(const ParamMap& v);

}  // namespace gyro::rcases
