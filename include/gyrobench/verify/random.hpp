// Random numbers that are the same on every standard library.  std::mt19937's sequence is fixed
// by the standard, but std::uniform_real_distribution is implementation-defined (libstdc++ and
// libc++ turn the same engine output into different doubles), so seeded manoeuvres, pinned test
// numbers and the committed report would change with the library.  This distribution is fixed:
// 53 random bits from two 32-bit draws (genrand_res53 of Matsumoto and Nishimura's mt19937ar.c),
// scaled to [a, b).
#pragma once

#include <array>
#include <cstdint>

namespace gyro {

// std::mt19937's sequence, word for word, with the state's twist done one word as each is drawn
// instead of all 624 at the first draw.  A seeded manoeuvre draws about 80 words per sample, so
// std::mt19937 twists 7 times the words it uses: 4% of a Monte Carlo sample of r6-schuler
// (perf).  Each word is twisted in the same order, from the same words, as
// std::mersenne_twister_engine's in-place twist, so the outputs are the same bits
// (test_sweep: against std::mt19937 across several state blocks and seeds).
class LazyMt19937 {
 public:
  using result_type = std::uint32_t;
  explicit LazyMt19937(result_type seed = 5489u) {
    mt_[0] = seed;
    for (std::uint32_t i = 1; i < kN; ++i) mt_[i] = 1812433253u * (mt_[i - 1] ^ (mt_[i - 1] >> 30)) + i;
  }
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return 0xffffffffu; }
  result_type operator()() {
    // Word i of the next block: from words i and i + 1 (new already when i + 1 wraps to 0) and
    // i + 397 (new when it wraps past the end), as the whole-block twist takes them.
    const std::uint32_t i = next_;
    const std::uint32_t y = (mt_[i] & 0x80000000u) | (mt_[(i + 1) % kN] & 0x7fffffffu);
    mt_[i] = mt_[(i + kM) % kN] ^ (y >> 1) ^ ((y & 1u) ? 0x9908b0dfu : 0u);
    next_ = i + 1 == kN ? 0 : i + 1;
    std::uint32_t z = mt_[i];
    z ^= z >> 11;
    z ^= (z << 7) & 0x9d2c5680u;
    z ^= (z << 15) & 0xefc60000u;
    z ^= z >> 18;
    return z;
  }

 private:
  static constexpr std::uint32_t kN = 624, kM = 397;
  std::array<std::uint32_t, kN> mt_{};
  std::uint32_t next_ = 0;
};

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
