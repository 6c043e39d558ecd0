#include "args.hpp"

#include <charconv>
#include <cmath>

namespace gyro::cli {

double parse_number(std::string_view text, std::string_view what) {
  double v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec == std::errc::result_out_of_range && p == e)
    throw UsageError(std::string(what) + ": '" + printable(text) +
                     "' is outside double's range (it would round to 0 or to infinity)");
  if (text.empty() || ec != std::errc() || p != e || !std::isfinite(v))
    throw UsageError(std::string(what) + ": '" + printable(text) + "' is not a finite number");
  return v;
}

long parse_integer(std::string_view text, std::string_view what, long lo, long hi) {
  long v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  auto [p, ec] = std::from_chars(b, e, v);
  if (text.empty() || ec != std::errc() || p != e) {
    // Say why: a number that is not whole, or not a number at all.
    double x = 0;
    auto [q, ec2] = std::from_chars(b, e, x);
    const bool number = !text.empty() && ec2 == std::errc() && q == e && std::isfinite(x);
    if (ec == std::errc::result_out_of_range)
      throw UsageError(std::string(what) + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                       "], got '" + printable(text) + "'");
    throw UsageError(std::string(what) + ": '" + printable(text) + "' is not a whole number" +
                     (number && x == std::floor(x) ? " in decimal digits" : ""));
  }
  if (v < lo || v > hi)
    throw UsageError(std::string(what) + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" +
                     printable(text) + "'");
  return v;
}

std::string printable(std::string_view s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (std::size_t i = 0; i < s.size() && i < 200; ++i) {
    const auto u = static_cast<unsigned char>(s[i]);
    if (u >= 0x20 && u < 0x7f) {
      out += s[i];
    } else {
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    }
  }
  return s.size() > 200 ? out + "..." : out;
}

// A validator returns the error text (CLI11 prefixes the option's name), empty when valid.
CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        try {
          (void)parse_number(s, "");
        } catch (const UsageError& e) {
          return std::string(e.what()).substr(2);  // without the empty name's ": "
        }
        return {};
      },
      "");
}

CLI::Validator whole_number(long lo, long hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        try {
          (void)parse_integer(s, "", lo, hi);
        } catch (const UsageError& e) {
          const std::string m = e.what();
          return m.rfind(": ", 0) == 0 ? m.substr(2) : m.substr(1);  // " must be in ..." → "must be in ..."
        }
        return {};
      },
      "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

CLI::Validator path_name() {
  return CLI::Validator(
      [](std::string& s) -> std::string { return s.empty() ? "an empty name names no file or folder" : std::string(); },
      "");
}

}  // namespace gyro::cli
