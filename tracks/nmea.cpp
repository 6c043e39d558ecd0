// Tracks in NMEA 0183 (NMEA 0183 v4.11; the sentence formats as in the standard's RMC, VTG, GGA,
// GLL and ZDA): the velocity over ground from RMC (SOG in knots, COG true) and VTG (COG true, SOG
// in knots or else km/h), the time from RMC, ZDA, GGA and GLL, the date from RMC and ZDA, the
// latitude from RMC, GGA and GLL.  Any talker (GP, GN, GL, GA, II, IN, ...); the checksum, the
// XOR of the bytes between '$' and '*', is verified.  A sentence with a bad or no checksum, no
// fix (status V, mode N, GGA quality 0), an empty or malformed field it needs, or a velocity
// before the first time is dropped and counted by reason; another sentence is skipped and
// counted by type.  One sample per distinct time (the last velocity given for it), streamed:
// the reader holds one line and one pending sample, whatever the log's length.
#include "rules.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>

namespace gyro::tracks::detail {

namespace {

constexpr double kHalfDay = 43200;

// One more of `key`, without building a string when the key is there (most lines).
void count(std::map<std::string, std::size_t, std::less<>>& m, std::string_view key) {
  const auto it = m.find(key);
  if (it != m.end())
    ++it->second;
  else
    m.emplace(std::string(key), 1);
}

struct Fields {
  std::array<std::string_view, 24> f;
  std::size_t n = 0;
  std::string_view operator[](std::size_t i) const { return i < n ? f[i] : std::string_view(); }
};

// The fields of `body` (between '$' and '*') and the XOR of its bytes, in one pass.
unsigned split(std::string_view body, Fields& out) {
  out.n = 0;
  unsigned x = 0;
  std::size_t from = 0;
  const char* p = body.data();
  for (std::size_t i = 0; i < body.size(); ++i) {
    const char c = p[i];
    x ^= static_cast<unsigned char>(c);
    if (c == ',') {
      if (out.n < out.f.size()) out.f[out.n++] = body.substr(from, i - from);
      from = i + 1;
    }
  }
  if (out.n < out.f.size()) out.f[out.n++] = body.substr(from);
  return x;
}

std::optional<double> num(std::string_view s) {
  if (s.empty()) return std::nullopt;
  double x = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// hhmmss or hhmmss.sss as seconds of the day.  The seconds are (ss·10^n + fraction)/10^n, one
// division of two exact integers, so correctly rounded: the double from_chars would give.
std::optional<double> time_of_day(std::string_view s) {
  if (s.size() < 6 || (s.size() > 6 && s[6] != '.') || s.size() > 16) return std::nullopt;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (i != 6 && (s[i] < '0' || s[i] > '9')) return std::nullopt;
  const int h = (s[0] - '0') * 10 + (s[1] - '0'), m = (s[2] - '0') * 10 + (s[3] - '0');
  std::uint64_t num = static_cast<std::uint64_t>((s[4] - '0') * 10 + (s[5] - '0')), den = 1;
  for (std::size_t i = 7; i < s.size(); ++i) num = num * 10 + static_cast<std::uint64_t>(s[i] - '0'), den *= 10;
  const double sec = static_cast<double>(num) / static_cast<double>(den);
  if (h > 23 || m > 59 || !(sec < 61)) return std::nullopt;
  return h * 3600.0 + m * 60.0 + sec;
}

// ddmm.mmm (latitude, hemisphere N or S) or dddmm.mmm (longitude, E or W) as radians.
std::optional<double> angle(std::string_view v, std::string_view hemi, bool lon) {
  const auto x = num(v);
  const char* plus = lon ? "E" : "N";
  const char* minus = lon ? "W" : "S";
  if (!x || !(*x >= 0) || (hemi != plus && hemi != minus)) return std::nullopt;
  const double deg = std::floor(*x / 100), min = *x - 100 * deg;
  if (min >= 60 || deg + min / 60 > (lon ? 180 : 90)) return std::nullopt;
  return (hemi == minus ? -1 : 1) * (deg + min / 60) * kDegree;
}

// The latest position's fields, kept as text and parsed once per sample (not per sentence).
struct Position {
  std::string lat, ns, lon, ew;
  bool fresh = false;
  void set(std::string_view a, std::string_view b, std::string_view c, std::string_view d) {
    if (a.empty() || c.empty()) return;
    lat.assign(a), ns.assign(b), lon.assign(c), ew.assign(d);
    fresh = true;
  }
};

// The log's clock: the day of each time, counted from the first time's day.  A date (RMC, ZDA)
// fixes the day; a time-only sentence (GGA, GLL) stays on the current day unless its time of day
// is half a day before the last one's (midnight passed: the next day) or half a day after it (a
// sentence from before midnight read after a date sentence of the new day: the day before, not
// the next day's same hour).
struct Clock {
  bool started = false;
  long day = 0;                   // day index of the last time
  std::optional<long> base;       // the date of day index 0, days since 1970-01-01
  double last_tod = 0, last = 0;  // the last time of day, and day * 86400 + it
  double refused = 0;             // the time `at` last computed (the one it refused, if it did)

  // The time on the log's clock, or nullopt if it goes backwards.
  std::optional<double> at(double tod, std::optional<long> date) {
    if (!started) {
      started = true;
      if (date) base = *date;
      last_tod = tod;
      return last = tod;
    }
    long d = day;
    if (tod < last_tod - kHalfDay)
      ++d;
    else if (tod > last_tod + kHalfDay)
      --d;
    if (date) {
      if (!base) base = *date - d;
      d = *date - *base;
    }
    const double t = static_cast<double>(d) * 86400 + tod;
    refused = t;
    if (t < last) return std::nullopt;
    day = d;
    last_tod = tod;
    return last = t;
  }
  std::string text(double t) const {
    if (base) return iso_utc(static_cast<double>(*base) * 86400 + t);
    const double day_s = std::floor(t / 86400), tod = t - 86400 * day_s;
    const auto whole = static_cast<long>(tod);
    return fmt::format("{:02d}:{:02d}:{:09.6f}{}", whole / 3600, whole / 60 % 60,
                       tod - static_cast<double>(whole / 60 * 60),
                       day_s != 0 ? fmt::format(" (day +{:g})", day_s) : "");
  }
};

class NmeaReader {
 public:
  NmeaReader(const Options& o, Rules& rules, Summary& sum) : o_(o), rules_(rules), sum_(sum) {}
  void line(std::string_view l, std::size_t no);
  void finish() {
    flush();
    if (!clock_.started || !first_)
      rules_.fail(
          0, "no usable sentence (a velocity from RMC or VTG, with a time from RMC, ZDA, GGA or GLL)" + dropped_text());
    sum_.clock_start =
        clock_.base ? clock_.text(*first_) : clock_.text(*first_) + " (a time of day: the log has no date)";
  }
  const Clock& clock() const { return clock_; }

 private:
  void drop(std::string_view why) { count(sum_.dropped, why); }
  bool on_time(std::string_view tod_text, std::optional<long> date, std::size_t no);
  void velocity(double speed, double course, std::size_t no);
  void flush();
  std::string dropped_text() const {
    std::string s;
    for (const auto& [k, v] : sum_.dropped) s += fmt::format("{}{} {}", s.empty() ? "; dropped: " : ", ", v, k);
    return s;
  }
  const Options& o_;
  Rules& rules_;
  Summary& sum_;
  Clock clock_;
  Fields f_;
  double now_ = 0;  // the current time on the clock
  bool have_velocity_ = false;
  RawSample pending_{};
  Position pos_;
  double lat_ = kNaN, lon_ = kNaN;
  std::optional<double> first_;
};

bool NmeaReader::on_time(std::string_view tod_text, std::optional<long> date, std::size_t no) {
  const auto tod = time_of_day(tod_text);
  if (!tod) {
    drop(tod_text.empty() ? "empty field" : "malformed field");
    return false;
  }
  const auto t = clock_.at(*tod, date);
  if (!t)
    rules_.fail(no, fmt::format("time {} goes back before the previous sentence's {} (a log is in time order)",
                                clock_.text(clock_.refused), clock_.text(clock_.last)));
  if (*t != now_) flush();
  now_ = *t;
  return true;
}

void NmeaReader::velocity(double speed, double course, std::size_t no) {
  pending_.t = now_;
  pending_.speed = speed;
  pending_.course = course;
  pending_.line = no;
  have_velocity_ = true;
}

void NmeaReader::flush() {
  if (!have_velocity_) return;
  if (pos_.fresh) {
    pos_.fresh = false;
    const auto la = angle(pos_.lat, pos_.ns, false), lo = angle(pos_.lon, pos_.ew, true);
    if (la && lo) lat_ = *la, lon_ = *lo;
  }
  pending_.latitude = lat_;
  pending_.longitude = lon_;
  if (!first_) first_ = pending_.t;
  have_velocity_ = false;
  rules_.add(pending_);
}

void NmeaReader::line(std::string_view l, std::size_t no) {
  std::size_t start = l.find_first_of("$!");
  if (start == std::string_view::npos) {
    if (l.find_first_not_of(" \t") != std::string_view::npos) count(sum_.skipped, "not a sentence");
    return;
  }
  if (l[start] == '!') {  // encapsulated (AIS): not the ship's own velocity
    count(sum_.skipped, "encapsulated (!)");
    return;
  }
  // A doubled '$' opens the sentence at the last one (ST's Teseo LIV4F writes "$$GNRMC"; gpsd
  // reads it so): the checksum covers what follows it.
  while (start + 1 < l.size() && l[start + 1] == '$') ++start;
  const std::size_t star = l.find('*', start);
  if (star == std::string_view::npos) return drop("no checksum");
  const unsigned x = split(l.substr(start + 1, star - start - 1), f_);
  const int h1 = star + 1 < l.size() ? hex(l[star + 1]) : -1, h2 = star + 2 < l.size() ? hex(l[star + 2]) : -1;
  // After the checksum only blanks, and the CRs of a line ended CR CR LF (Telit's PLS83-W): the
  // line source takes one CR off, the other is still there.
  if (h1 < 0 || h2 < 0 || l.find_first_not_of(" \t\r", star + 3) != std::string_view::npos) return drop("no checksum");
  if (static_cast<unsigned>(h1 * 16 + h2) != x) return drop("bad checksum");
  const std::string_view addr = f_[0];
  const std::string_view type = addr.size() == 5 && addr[0] != 'P' ? addr.substr(2) : std::string_view();
  if (type == "RMC") {
    // RMC: time, status, lat, N/S, lon, E/W, SOG (kn), COG (true), date ddmmyy, var, E/W, mode.
    if (f_[2] == "V" || f_[12] == "N") return drop("no fix (status V or mode N)");
    const std::string_view d = f_[9];
    if (f_[1].empty() || f_[2].empty() || f_[7].empty() || d.empty()) return drop("empty field");
    const auto sog = num(f_[7]);
    const auto cog = f_[8].empty() ? std::optional<double>(kNaN) : num(f_[8]);
    if (!sog || !cog || !(*sog >= 0) || d.size() != 6 || d.find_first_not_of("0123456789") != std::string_view::npos)
      return drop("malformed field");
    const unsigned day = static_cast<unsigned>((d[0] - '0') * 10 + d[1] - '0'),
                   mon = static_cast<unsigned>((d[2] - '0') * 10 + d[3] - '0');
    const long yy = (d[4] - '0') * 10 + d[5] - '0';
    if (day < 1 || day > 31 || mon < 1 || mon > 12) return drop("malformed field");
    // A course is meaningless at rest: an empty COG is held below the hold speed, else dropped.
    if (std::isnan(*cog) && !(*sog * kKnot < o_.hold_course_below_speed)) return drop("empty field");
    if (!on_time(f_[1], days_from_civil(yy < 80 ? 2000 + yy : 1900 + yy, mon, day), no)) return;
    pos_.set(f_[3], f_[4], f_[5], f_[6]);
    velocity(*sog * kKnot, *cog * kDegree, no);
  } else if (type == "VTG") {
    // VTG: COG true, T, COG magnetic, M, SOG (kn), N, SOG (km/h), K, mode.
    if (f_[9] == "N") return drop("no fix (status V or mode N)");
    const bool kn = !f_[5].empty();
    if (!kn && f_[7].empty()) return drop("empty field");
    const auto sog = num(kn ? f_[5] : f_[7]);
    const auto cog = f_[1].empty() ? std::optional<double>(kNaN) : num(f_[1]);
    if (!sog || !cog || !(*sog >= 0)) return drop("malformed field");
    const double v = *sog * (kn ? kKnot : kKmh);
    if (std::isnan(*cog) && !(v < o_.hold_course_below_speed)) return drop("empty field");
    if (!clock_.started) return drop("before the first time");
    velocity(v, *cog * kDegree, no);
  } else if (type == "GGA") {
    // GGA: time, lat, N/S, lon, E/W, quality (0: no fix), ...
    if (f_[6] == "0") return drop("no fix (status V or mode N)");
    if (f_[1].empty()) return drop("empty field");
    if (!on_time(f_[1], std::nullopt, no)) return;
    pos_.set(f_[2], f_[3], f_[4], f_[5]);
  } else if (type == "GLL") {
    // GLL: lat, N/S, lon, E/W, time, status, mode.
    if (f_[6] == "V" || f_[7] == "N") return drop("no fix (status V or mode N)");
    if (f_[5].empty()) return drop("empty field");
    if (!on_time(f_[5], std::nullopt, no)) return;
    pos_.set(f_[1], f_[2], f_[3], f_[4]);
  } else if (type == "ZDA") {
    // ZDA: time, day, month, year, zone hours, zone minutes (the time is UTC).
    if (f_[1].empty() || f_[2].empty() || f_[3].empty() || f_[4].empty()) return drop("empty field");
    const auto dd = num(f_[2]), mm = num(f_[3]), yyyy = num(f_[4]);
    if (!dd || !mm || !yyyy || *dd < 1 || *dd > 31 || *mm < 1 || *mm > 12 || *yyyy < 1980 || *yyyy > 9999 ||
        *dd != std::floor(*dd) || *mm != std::floor(*mm) || *yyyy != std::floor(*yyyy))
      return drop("malformed field");
    on_time(f_[1], days_from_civil(static_cast<long>(*yyyy), static_cast<unsigned>(*mm), static_cast<unsigned>(*dd)),
            no);
  } else if (type == "HDT" && f_[1].empty()) {
    drop("empty field");  // a heading sensor with nothing to say
  } else {
    count(sum_.skipped, type.empty() ? addr.substr(0, 8) : type);
  }
}

}  // namespace

void read_nmea(LineSource& in, const Options& o, Rules& rules, Summary& sum) {
  NmeaReader r(o, rules, sum);
  rules.set_clock([&r](double t) { return r.clock().text(t); });
  std::string_view line;
  while (in.next(line)) {
    if (in.line_no() == 1)
      if (const std::string why = first_line_problem(line, true); !why.empty()) rules.fail(1, why);
    r.line(line, in.line_no());
  }
  r.finish();
  rules.set_clock({});
}

}  // namespace gyro::tracks::detail
