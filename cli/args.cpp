#include "args.hpp"

#include <charconv>
#include <cmath>

namespace gyro::cli {

double parse_number(std::string_view text, std::string_view what) {
  double v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  auto [p, ec] = std::from_chars(b, e, v);
  if (text.empty() || ec != std::errc() || p != e || !std::isfinite(v))
    throw UsageError(std::string(what) + ": '" + printable(text) + "' is not a finite number");
  return v;
}

long parse_integer(std::string_view text, std::string_view what, long lo, long hi) {
  const double v = parse_number(text, what);
  if (v != std::floor(v)) throw UsageError(std::string(what) + ": '" + printable(text) + "' is not a whole number");
  if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)))
    throw UsageError(std::string(what) + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" +
                     printable(text) + "'");
  return static_cast<long>(v);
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

std::string_view Args::option(std::string_view opt) {
  for (const auto& seen : seen_)
    if (seen == opt) throw UsageError("option " + printable(opt) + " is given twice");
  seen_.emplace_back(opt);
  return value(opt);
}

bool is_help(std::string_view a) { return a == "--help" || a == "-h" || a == "help"; }

}  // namespace gyro::cli
