// The lines of a log, its clock and its numbers (rules.hpp).
#include "rules.hpp"

#include <charconv>
#include <cstring>

namespace gyro::tracks::detail {

namespace {
constexpr std::size_t kBlock = std::size_t{1} << 20;  // a read of 1 MiB: few system calls, bounded memory
}

LineSource::LineSource(std::string_view text, std::string name)
    : name_(std::move(name)), text_(text), whole_(text), eof_(true) {}

LineSource::LineSource(const std::filesystem::path& file, std::uintmax_t max_bytes, const std::string& cap_setting)
    : name_(file.string()),
      file_(std::make_unique<InputFile>(file, "track", max_bytes,
                                        cap_setting.empty() ? std::string() : cap_setting + " raises it")),
      buf_(kBlock),
      max_bytes_(max_bytes),
      cap_setting_(cap_setting) {}

std::string LineSource::digest() const { return file_ ? file_->digest() : words_digest_of(whole_); }

bool LineSource::refill() {
  if (eof_) return false;
  const std::size_t n = file_->read_some(buf_.data(), buf_.size());
  if (n == 0) {
    eof_ = true;
    return false;
  }
  text_ = std::string_view(buf_.data(), n);
  return true;
}

bool LineSource::next(std::string_view& line) {
  carry_.clear();
  for (;;) {
    // An empty view may have no data at all (memchr's pointer must not be null).
    if (const void* nl = text_.empty() ? nullptr : std::memchr(text_.data(), '\n', text_.size())) {
      const std::size_t n = static_cast<std::size_t>(static_cast<const char*>(nl) - text_.data());
      if (carry_.empty()) {
        line = text_.substr(0, n);
      } else {
        carry_.append(text_.data(), n);
        line = carry_;
      }
      text_.remove_prefix(n + 1);
      break;
    }
    if (!text_.empty()) {
      if (carry_.size() + text_.size() > kMaxLine)
        throw TrackError(
            fmt::format("{}:{}: a line longer than {} MiB (no newline in its first {} bytes): not a text "
                        "log, or not one of lines",
                        name_, line_no_ + 1, kMaxLine >> 20, kMaxLine));
      carry_.append(text_.data(), text_.size());
    }
    text_ = {};
    if (!refill()) {
      if (carry_.empty()) return false;
      line = carry_;
      break;
    }
  }
  ++line_no_;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return true;
}

std::string LineSource::rest() {
  std::string out(text_);
  text_ = {};
  while (refill()) {
    out.append(text_.data(), text_.size());
    text_ = {};
  }
  return out;
}

std::string first_line_problem(std::string_view line, bool sentences) {
  if (line.starts_with("\xFF\xFE") || line.starts_with("\xFE\xFF"))
    return "the file is UTF-16 text (its byte-order mark is that of Excel's \"Unicode text\"); save it as UTF-8 "
           "(Excel: \"CSV UTF-8\")";
  // A receiver's log may open with binary noise (a power-up's bytes, a binary protocol's
  // frames), NULs and CRs among them: there only CRs that end sentences say how lines end.
  if (sentences)
    return line.find("\r$") != std::string_view::npos || line.find("\r!") != std::string_view::npos
               ? "the sentences end in CR alone, so the file reads as one line; end them in CR LF (NMEA 0183) or LF"
               : std::string();
  if (line.find('\0') != std::string_view::npos)
    return "the first line has NUL bytes: UTF-16 or UTF-32 text without a byte-order mark, or not text; save it as "
           "UTF-8";
  if (const auto cr = line.find('\r'); cr != std::string_view::npos && cr + 1 < line.size())
    return "the lines end in CR alone (classic Mac OS), so the file reads as one line; end them in LF or CR LF";
  return {};
}

long days_from_civil(long y, unsigned m, unsigned d) {
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const auto yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m > 2 ? m - 3 : m + 9) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long>(doe) - 719468;
}

std::optional<long> civil_date(long y, long m, long d) {
  static constexpr long kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (m < 1 || m > 12 || d < 1) return std::nullopt;
  const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  if (d > kDays[m - 1] + (m == 2 && leap ? 1 : 0)) return std::nullopt;
  return days_from_civil(y, static_cast<unsigned>(m), static_cast<unsigned>(d));
}

std::string iso_utc(double unix_s) {
  const double day_s = std::floor(unix_s / 86400);
  long z = static_cast<long>(day_s) + 719468;
  const long era = (z >= 0 ? z : z - 146096) / 146097;
  const auto doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  const unsigned d = doy - (153 * mp + 2) / 5 + 1, m = mp < 10 ? mp + 3 : mp - 9;
  const long y = static_cast<long>(yoe) + era * 400 + (m <= 2);
  const double sod = unix_s - day_s * 86400;
  const auto us = static_cast<long long>(std::llround(sod * 1e6));
  const long long whole = us / 1000000, frac = us % 1000000;
  std::string out =
      fmt::format("{:04d}-{:02d}-{:02d}T{:02d}:{:02d}:{:02d}", y, m, d, whole / 3600, whole / 60 % 60, whole % 60);
  if (frac) {
    std::string f = fmt::format(".{:06d}", frac);
    while (f.back() == '0') f.pop_back();
    out += f;
  }
  return out + "Z";
}

namespace {

// `n` digits at s[i], as a number; advances i.
std::optional<int> digits(std::string_view s, std::size_t& i, int n) {
  int v = 0;
  for (int k = 0; k < n; ++k, ++i) {
    if (i >= s.size() || s[i] < '0' || s[i] > '9') return std::nullopt;
    v = v * 10 + (s[i] - '0');
  }
  return v;
}

}  // namespace

std::optional<double> parse_iso8601(std::string_view s, bool* leap_second) {
  std::size_t i = 0;
  const auto y = digits(s, i, 4);
  if (!y || i >= s.size() || s[i++] != '-') return std::nullopt;
  const auto mo = digits(s, i, 2);
  if (!mo || i >= s.size() || s[i++] != '-') return std::nullopt;
  const auto d = digits(s, i, 2);
  if (!d || i >= s.size() || (s[i] != 'T' && s[i] != 't' && s[i] != ' ')) return std::nullopt;
  ++i;
  const auto h = digits(s, i, 2);
  if (!h || i >= s.size() || s[i++] != ':') return std::nullopt;
  const auto mi = digits(s, i, 2);
  if (!mi || i >= s.size() || s[i++] != ':') return std::nullopt;
  const auto se = digits(s, i, 2);
  if (!se) return std::nullopt;
  double frac = 0;
  if (i < s.size() && (s[i] == '.' || s[i] == ',')) {
    // The fraction read as one decimal number ("0.25"), correctly rounded, not summed digit by digit.
    std::string f = "0.";
    for (++i; i < s.size() && s[i] >= '0' && s[i] <= '9' && f.size() < 24; ++i) f += s[i];
    if (f.size() == 2 || (i < s.size() && s[i] >= '0' && s[i] <= '9')) return std::nullopt;
    std::from_chars(f.data(), f.data() + f.size(), frac);
  }
  const auto days = civil_date(*y, *mo, *d);
  if (!days || *h > 23 || *mi > 59 || *se > 60) return std::nullopt;
  double zone = 0;
  if (i < s.size() && (s[i] == 'Z' || s[i] == 'z')) {
    ++i;
  } else if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
    // ±hh:mm, ±hhmm or ±hh (ISO 8601 allows the hours alone).
    const int sign = s[i++] == '+' ? 1 : -1;
    const auto zh = digits(s, i, 2);
    if (!zh) return std::nullopt;
    std::optional<int> zm = 0;
    if (i < s.size()) {
      if (s[i] == ':') ++i;
      zm = digits(s, i, 2);
    }
    if (!zm || *zh > 23 || *zm > 59) return std::nullopt;
    zone = sign * (*zh * 3600.0 + *zm * 60.0);
  }
  if (i != s.size()) return std::nullopt;
  if (leap_second) *leap_second = *se == 60;
  return static_cast<double>(*days) * 86400 + *h * 3600.0 + *mi * 60.0 + *se + frac - zone;
}

std::optional<double> IsoTimes::at(std::string_view text) {
  bool leap = false;
  const auto u = parse_iso8601(text, &leap);
  if (!u) return std::nullopt;
  const double second = std::floor(*u);  // a leap second's: the Unix time at which it ends
  if (leap && (leap_ends_.empty() || leap_ends_.back() != second)) leap_ends_.push_back(second);
  double later = 0;
  for (const double end : leap_ends_) later += leap ? (end < second ? 1 : 0) : (end <= *u ? 1 : 0);
  return *u + later;
}

std::optional<double> decimal(std::string_view c) {
  if (c.empty()) return std::nullopt;
  const char* b = c.data() + (c.size() > 1 && c[0] == '+' ? 1 : 0);
  double x = 0;
  const auto [p, ec] = std::from_chars(b, c.data() + c.size(), x);
  if (ec != std::errc() || p != c.data() + c.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

std::string shown(std::string_view s) { return one_line(s.substr(0, 40)); }

}  // namespace gyro::tracks::detail
