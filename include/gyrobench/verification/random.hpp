// Random numbers that are the same on every standard library.  std::mt19937's sequence is fixed
// by the standard, but std::uniform_real_distribution is implementation-defined (libstdc++ and
// libc++ turn the same engine output into different doubles), so seeded manoeuvres, pinned test
// numbers and the committed report would change with the library.  This distribution is fixed:
// 53 random bits from two 32-bit draws (genrand_res53 of Matsumoto and Nishimura's mt19937ar.c),
// scaled to [a, b).
#pragma once

#include <cstdint>

namespace gyro {

class PortableUniform {
 public:
  PortableUniform(double a, double b) : a_(a), b_(b) {}
  // G: a 32-bit engine (std::mt19937).
  template <class G>
  double operator()(G& g) const {
    const std::uint32_t hi = static_cast<std::uint32_t>(g()) >> 5, lo = static_cast<std::uint32_t>(g()) >> 6;
    const double u = (static_cast<double>(hi) * 67108864.0 + static_cast<double>(lo)) * (1.0 / 9007199254740992.0);
    return a_ + (b_ - a_) * u;
  }

 private:
  double a_, b_;
};

}  // namespace gyro
