// libFuzzer target: the command line's number parsers and validators (cli/args.cpp, CLI11).
// The input is split at NUL bytes into an argument vector.  Properties checked (abort on
// violation, which the fuzzer reports as a crash):
//   * parse_number accepts only finite numbers, parse_integer only whole numbers in range;
//   * every message is one printable line (printable() escapes everything else);
//   * the CLI11 validators built on them let only such values through a parse, and every
//     refusal is one printable line.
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
    if (data[i] == 0)
      words.emplace_back();
    else
      words.back() += static_cast<char>(data[i]);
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
  // The words as a command line of options with the validators gyrobench's commands use
  // (CLI11): parsed whole or refused with a CLI11 error; a value that passed is in range.
  CLI::App app("fuzz");
  double x = 0;
  long n = 1;
  std::string text;
  app.add_option("--x", x)->check(finite_number());
  app.add_option("--n", n)->check(whole_number(1, 10'000'000));
  app.add_option("--text", text);
  std::vector<const char*> argv = {"fuzz"};
  for (auto& w : words) argv.push_back(w.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    require(std::isfinite(x) && n >= 1 && n <= 10'000'000);
  } catch (const CLI::ParseError& e) {
    require(one_printable_line(printable(e.what())));
  }
  return 0;
}
