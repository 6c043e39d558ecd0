// libFuzzer target: the command line's number and option parsers (cli/args.cpp).
// The input is split at NUL bytes into an argument vector.  Properties checked (abort on
// violation, which the fuzzer reports as a crash):
//   * parse_number accepts only finite numbers, parse_integer only whole numbers in range;
//   * every message is one printable line (printable() escapes everything else);
//   * Args::option refuses a repeated option instead of keeping the last.
#include "cli/args.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

bool one_printable_line(const std::string& s) {
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gyro::cli;
  std::vector<std::string> words(1);
  // At most 16 words: a command line is short, and each refused word costs a throw.
  for (size_t i = 0; i < size && words.size() <= 16; ++i) {
    if (data[i] == 0) words.emplace_back();
    else words.back() += static_cast<char>(data[i]);
  }
  for (const auto& w : words) {
    require(one_printable_line(printable(w)));
    try {
      const double x = parse_number(w, "--x");
      require(std::isfinite(x));
    } catch (const UsageError& e) {
      require(one_printable_line(e.what()));
    }
    try {
      const long n = parse_integer(w, "--n", 1, 10'000'000);
      require(n >= 1 && n <= 10'000'000);
    } catch (const UsageError& e) {
      require(one_printable_line(e.what()));
    }
  }
  // The words as argv: options taken once each.
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  Args args(static_cast<int>(argv.size()), argv.data(), 0);
  std::vector<std::string> seen;
  try {
    while (!args.done()) {
      const std::string a(args.next());
      if (a.rfind("--", 0) == 0 && !args.done()) {
        bool repeat = false;
        for (const auto& s : seen) repeat |= s == a;
        bool threw = false;
        try {
          (void)args.option(a);
        } catch (const UsageError& e) {
          require(one_printable_line(e.what()));
          threw = true;
        }
        require(threw == repeat);  // a repeated option is refused, a first one taken
        if (threw) break;
        seen.push_back(a);
      }
    }
  } catch (const UsageError& e) {
    require(one_printable_line(e.what()));
  }
  return 0;
}
