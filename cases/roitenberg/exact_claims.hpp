// The printed statements behind the exact cases of Roitenberg §3–§5, checked against the model:
// misprints (with the corrected form), algebraic claims, and verbatim formulas.
#pragma once

#include "gyrobench/verify/case.hpp"

namespace gyro::rcases {

std::vector<ClaimRecord> claims_fixed_base(const ParamMap& v);
std::vector<ClaimRecord> claims_straight_run(const ParamMap& v);
std::vector<ClaimRecord> claims_rolling(const ParamMap& v);
std::vector<ClaimRecord> claims_acceleration(const ParamMap& v);
std::vector<ClaimRecord> claims_circulation(const ParamMap& v);
std::vector<ClaimRecord> claims_resonance(const ParamMap& v);

}  // namespace gyro::rcases
