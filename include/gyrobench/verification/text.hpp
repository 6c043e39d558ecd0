// printf-style formatting into a std::string, for the one-line details of checks and claims.
// Declared with the printf format attribute so that -Wformat checks every call.
#pragma once

#include <string>

namespace gyro {

std::string format(const char* f, ...) __attribute__((format(printf, 1, 2)));

}  // namespace gyro
