#include "text.hpp"

#include <cstdarg>
#include <cstdio>

namespace gyro {

std::string format(const char* f, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

}  // namespace gyro
