// The papers' statements gyrobench does not measure, with the reason for each (unmeasured_claims.cpp).
#pragma once

#include "gyrobench/verification/case.hpp"

#include <string>
#include <vector>

namespace gyro {

// A claim's status when it is listed with its reason instead of measured.
inline constexpr ClaimStatus kNotMeasured = ClaimStatus::not_measured;

// The case's unmeasured statements, as claims of status kNotMeasured (reason in `detail`).
std::vector<ClaimResult> unmeasured_claims(const std::string& case_id);

}  // namespace gyro
