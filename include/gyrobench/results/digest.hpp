// A digest of bytes, to tell whether stored data is what was written: FNV-1a with 64 bits
// (Fowler, Noll, Vo; the parameters of draft-eastlake-fnv).  Each step h -> (h ^ byte) * prime is
// a bijection of h, so any one changed byte changes the digest; a cut or grown text is caught by
// the lengths stored beside it.  Not a cryptographic hash: it detects accidents (a torn write, a
// flipped bit, a file of another run), not an adversary.
#pragma once

#include <cstddef>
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

// FNV-1a over 64-bit little-endian words, the last bytes under a word one by one at the end:
// the same guarantee (each step (h ^ w) * prime is a bijection of h, so any changed word changes
// the digest) at an eighth of the multiplications, for the files a user gives (a track of
// gigabytes).  Bytes may come in pieces of any size; "fnv1a64w:" and 16 hex digits.
class Fnv1a64Words {
 public:
  void add(std::string_view bytes) {
    std::size_t i = 0;
    while (n_ > 0 && n_ < 8 && i < bytes.size()) tail_[n_++] = bytes[i++];
    if (n_ == 8) word(tail_), n_ = 0;
    for (; i + 8 <= bytes.size(); i += 8) word(bytes.data() + i);
    while (i < bytes.size()) tail_[n_++] = bytes[i++];
  }
  std::string text() const {
    std::uint64_t h = h_;
    for (std::size_t i = 0; i < n_; ++i) h = (h ^ static_cast<unsigned char>(tail_[i])) * 1099511628211ULL;
    char buf[32];
    std::snprintf(buf, sizeof buf, "fnv1a64w:%016llx", static_cast<unsigned long long>(h));
    return buf;
  }

 private:
  void word(const char* p) {
    std::uint64_t w = 0;
    for (int k = 7; k >= 0; --k) w = (w << 8) | static_cast<unsigned char>(p[k]);  // little-endian, any host
    h_ = (h_ ^ w) * 1099511628211ULL;
  }
  std::uint64_t h_ = 14695981039346656037ULL;
  char tail_[8] = {};
  std::size_t n_ = 0;
};

inline std::string words_digest_of(std::string_view bytes) {
  Fnv1a64Words h;
  h.add(bytes);
  return h.text();
}

inline std::string digest_of(std::string_view bytes) {
  Fnv1a64 h;
  h.add(bytes);
  return h.text();
}

}  // namespace gyro
