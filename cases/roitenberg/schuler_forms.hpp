// Roitenberg (1943) §6: the forms (6.5)-(6.13) that (6.3) is turned into, each checked by its
// residual along (6.3) at random states and inputs.
#pragma once

#include "gyrobench/results/records.hpp"

#include <vector>

namespace gyro::rcases {

// (6.5), (6.7), (6.9), (6.11) (one residual claim); (6.10) and (6.13) as read, each an erratum (a
// dot misplaced).  `samples` random points from `seed`.
std::vector<ClaimRecord> schuler_form_claims(unsigned seed, int samples);

}  // namespace gyro::rcases
