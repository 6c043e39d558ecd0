// libFuzzer target: the --bench reader (Google Benchmark's JSON into the results schema,
// results/google_benchmark.cpp, on nlohmann-json with bare NaN/Infinity read as null).
// Properties checked (abort on violation):
//   * the reader either refuses the input with a one-line ResultsError or returns rows whose
//     case, solver and rung are plain names (they become file names and gnuplot labels), whose
//     times are finite and positive and whose errors are finite;
//   * every string it returns is valid UTF-8, and the context it keeps has no control character;
//   * what it returns is written in the schema and read back to the same rows.
#include "gyrobench/results/json.hpp"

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
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '=' || c == '+' || c == '-'))
      return false;
  return true;
}

// A benchmark's name: plain parts separated by '/'.
bool plain_path(const std::string& s) {
  if (s.empty() || s.size() > 80) return false;
  for (char c : s)
    if (c != '/' && !plain(std::string(1, c))) return false;
  return true;
}

bool valid_utf8(const std::string& s, bool allow_control) {
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    if (b < 0x20 && !allow_control) return false;
    if (b < 0x80) {
      ++i;
      continue;
    }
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

bool one_line(const char* s) {
  for (; *s; ++s)
    if (*s == '\n' || *s == '\r') return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const gyro::BenchDocument b = gyro::parse_google_benchmark(text, "fuzz.json");
    require(!b.rows.empty());
    for (const auto& p : b.rows) {
      require(plain(p.case_id) && plain(p.solver) && plain(p.rung));
      require(std::isfinite(p.cpu_time_us) && p.cpu_time_us > 0 && std::isfinite(p.rel_error));
      require(p.repetitions >= 1 && p.counters.rhs_evals >= 0);
    }
    for (const auto& [k, v] : b.context) require(valid_utf8(k, false) && valid_utf8(v, false));
    for (const auto& l : b.limits)
      require(plain_path(l.name) && l.cpu_time_us > 0 && l.limit_us > 0 && l.ratio > 0 && std::isfinite(l.ratio));
    const gyro::BenchDocument back = gyro::parse_bench_document(gyro::bench_document_json(b), "back");
    require(back.rows.size() == b.rows.size() && back.context.size() == b.context.size() &&
            back.limits.size() == b.limits.size());
    for (std::size_t i = 0; i < b.rows.size(); ++i)
      require(back.rows[i].cpu_time_us == b.rows[i].cpu_time_us && back.rows[i].rung == b.rows[i].rung);
  } catch (const gyro::ResultsError& e) {
    require(one_line(e.what()));
  }
  return 0;
}
