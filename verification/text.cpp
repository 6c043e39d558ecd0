#include "gyrobench/verification/text.hpp"

#include <cstdarg>
#include <cstdio>
#include <vector>

namespace gyro {

std::string format(const char* f, ...) {
  // Measured first, so a long detail is never cut short.
  va_list ap, copy;
  va_start(ap, f);
  va_copy(copy, ap);
  const int n = std::vsnprintf(nullptr, 0, f, copy);
  va_end(copy);
  std::string out;
  if (n > 0) {
    std::vector<char> buf(static_cast<std::size_t>(n) + 1);
    std::vsnprintf(buf.data(), buf.size(), f, ap);
    out.assign(buf.data(), static_cast<std::size_t>(n));
  }
  va_end(ap);
  return out;
}

}  // namespace gyro
