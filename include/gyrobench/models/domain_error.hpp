// A closed form or formula of the papers asked outside the domain where it holds (kr < s^2/4 for
// §7's worst case, say): the input's problem (an InputError, exit 2 on the command line).
#pragma once

#include "gyrobench/ode/error.hpp"

namespace gyro::roitenberg {

class ClosedFormDomainError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace gyro::roitenberg
