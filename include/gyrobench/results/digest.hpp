// A digest of bytes, to tell whether stored data is what was written: FNV-1a with 64 bits
// (Fowler, Noll, Vo; the parameters of draft-eastlake-fnv).  Each step h -> (h ^ byte) * prime is
// a bijection of h, so any one changed byte changes the digest; a cut or grown text is caught by
// the lengths stored beside it.  Not a cryptographic hash: it detects accidents (a torn write, a
// flipped bit, a file of another run), not an adversary.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace gyro {

class Fnv1a64 {
 public:
  void add(std::string_view bytes) {
    for (const char c : bytes) h_ = (h_ ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  }
  std::uint64_t value() const { return h_; }
  // "fnv1a64:" and 16 hex digits: the form stored in files.
  std::string text() const {
    char buf[32];
    std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  std::uint64_t h_ = 14695981039346656037ULL;
};

inline std::string digest_of(std::string_view bytes) {
  Fnv1a64 h;
  h.add(bytes);
  return h.text();
}

}  // namespace gyro
