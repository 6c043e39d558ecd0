// libFuzzer target: the --bench reader (Google Benchmark JSON, cli/report_bench.cpp, on the JSON
// reader of verification/json_reader.cpp).  Properties checked (abort on violation):
//   * the reader either refuses the input with a one-line UsageError or returns points whose
//     case, solver and rung are plain names (they become file names and gnuplot labels) and
//     whose times are finite and positive;
//   * every string the JSON reader returns is valid UTF-8 (raw control characters refused;
//     escaped ones decode as they are), and the context the --bench reader keeps has none.
#include "cli/args.hpp"
#include "cli/report_bench.hpp"
#include "gyrobench/verification/json_reader.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

bool plain(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '=' || c == '+' || c == '-')) return false;
  return true;
}

bool valid_utf8(const std::string& s, bool allow_control) {
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    if (b < 0x20 && !allow_control) return false;
    if (b < 0x80) { ++i; continue; }
    const int len = b >= 0xF0 ? 4 : b >= 0xE0 ? 3 : b >= 0xC2 ? 2 : 0;
    if (len == 0 || i + static_cast<std::size_t>(len) > s.size()) return false;
    unsigned cp = b & (len == 2 ? 0x1F : len == 3 ? 0x0F : 0x07);
    for (int k = 1; k < len; ++k) {
      const auto c = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((c & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (c & 0x3F);
    }
    const unsigned lo = len == 2 ? 0x80 : len == 3 ? 0x800 : 0x10000;
    if (cp < lo || cp > 0x10FFFF || (cp >= 0xD800 && cp < 0xE000)) return false;
    i += static_cast<std::size_t>(len);
  }
  return true;
}

void check_strings(const gyro::JsonValue& v) {
  using T = gyro::JsonValue::Type;
  if (v.type == T::string) require(valid_utf8(v.string, true));
  for (const auto& e : v.array) check_strings(e);
  for (const auto& m : v.object) {
    require(valid_utf8(m.first, true));
    check_strings(m.second);
  }
}

bool one_line(const char* s) {
  for (; *s; ++s)
    if (*s == '\n' || *s == '\r') return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check_strings(gyro::parse_json(text));
  } catch (const gyro::JsonError& e) {
    require(one_line(e.what()));
  }
  try {
    const gyro::cli::BenchData b = gyro::cli::parse_bench(text, "fuzz.json");
    require(!b.points.empty());
    for (const auto& p : b.points) {
      require(plain(p.case_id) && plain(p.solver) && plain(p.rung));
      require(std::isfinite(p.cpu_us) && p.cpu_us > 0 && std::isfinite(p.rel_error));
    }
    for (const auto& [k, v] : b.context) require(valid_utf8(k, false) && valid_utf8(v, false));
  } catch (const gyro::cli::UsageError& e) {
    require(one_line(e.what()));
  }
  return 0;
}
