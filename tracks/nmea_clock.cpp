// An NMEA log's clock (nmea_clock.hpp).
#include "nmea_clock.hpp"

#include "rules.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace gyro::tracks {

namespace {
constexpr std::array<const char*, 5> kNames = {"RMC", "GGA", "GNS", "GLL", "ZDA"};
}

std::optional<TimeSentence> parse_time_sentence(std::string_view text) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (text == kNames[i]) return static_cast<TimeSentence>(i);
  return std::nullopt;
}

const char* time_sentence_id(TimeSentence s) { return kNames[static_cast<std::size_t>(s)]; }

}  // namespace gyro::tracks

namespace gyro::tracks::detail {

namespace {
constexpr double kHalfDay = 43200;
}

long Clock::day_of(double tod) const {
  if (!started) return 0;
  if (tod < last_tod - kHalfDay) return day + 1;
  if (tod > last_tod + kHalfDay) return day - 1;
  return day;
}

void Clock::learn_date(double tod, long date) {
  if (started && !base) base = date - day_of(tod);
}

std::optional<double> Clock::at(double tod, std::optional<long> date) {
  if (!started) {
    started = true;
    if (date) base = *date;
    last_tod = tod;
    return last = tod;
  }
  const long by_time = day_of(tod);
  long d = by_time;
  if (date) {
    if (!base) base = *date - d;
    d = *date - *base;
    // Midnight passed by the time of day, the date still the old day's: a date rolled late.
    if (by_time == day + 1 && d == day) {
      d = by_time;
      ++late_dates;
    }
  }
  const double t = static_cast<double>(d) * 86400 + tod;
  refused = t;
  refused_day = d;
  refused_tod = tod;
  if (std::abs(t - last) <= kEpochTolerance) return last;
  if (t < last) return std::nullopt;
  day = d;
  last_tod = tod;
  return last = t;
}

std::string Clock::text(double t) const {
  if (base) return iso_utc(static_cast<double>(*base) * 86400 + t);
  const double day_s = std::floor(t / 86400), tod = t - 86400 * day_s;
  const auto whole = static_cast<long>(tod);
  return fmt::format("{:02d}:{:02d}:{:09.6f}{}", whole / 3600, whole / 60 % 60,
                     tod - static_cast<double>(whole / 60 * 60), day_s != 0 ? fmt::format(" (day +{:g})", day_s) : "");
}

bool ClockChoice::is_clock(TimeSentence s) {
  if (forced_) return s == *forced_;
  if (!chosen_ || s < *chosen_) chosen_ = s;
  return s == *chosen_;
}

void ClockChoice::resolve(std::size_t s, std::optional<double> next, Summary& sum) {
  // An epoch without its clock sentence: this sentence came twice since the last clock time.  (A
  // single one between two clock times may be a skewed clock, as a chartplotter's GLL a second
  // after its ZDA: counted.)
  const bool lost_clock = n_waiting_[s] > 1 && next && clock_tod_;
  for (std::size_t k = 0; k < n_waiting_[s]; ++k) {
    const double tod = waiting_[s][k];
    const auto gap = [tod](std::optional<double> c) {
      return c ? tod_difference(tod, *c) : std::numeric_limits<double>::infinity();
    };
    const double before = gap(clock_tod_), after = gap(next);
    const double d = std::min(std::abs(before), std::abs(after));
    if (!std::isfinite(d) || d <= kEpochTolerance || (lost_clock && before > 0 && after < 0)) continue;
    const std::string_view name = time_sentence_id(static_cast<TimeSentence>(s));
    auto it = sum.clock_disagreements.find(name);
    if (it == sum.clock_disagreements.end())
      it = sum.clock_disagreements.emplace(std::string(name), Summary::Disagreement{}).first;
    ++it->second.sentences;
    it->second.largest_s = std::max(it->second.largest_s, d);
  }
  n_waiting_[s] = 0;
}

void ClockChoice::other(TimeSentence s, double tod, Summary& sum) {
  const auto i = static_cast<std::size_t>(s);
  if (n_waiting_[i] == waiting_[i].size()) resolve(i, std::nullopt, sum);
  waiting_[i][n_waiting_[i]++] = tod;
}

void ClockChoice::epoch(double tod, Summary& sum) {
  for (std::size_t s = 0; s < waiting_.size(); ++s)
    if (n_waiting_[s]) resolve(s, tod, sum);
  clock_tod_ = tod;
}

void ClockChoice::finish(Summary& sum) {
  for (std::size_t s = 0; s < waiting_.size(); ++s) resolve(s, std::nullopt, sum);
}

}  // namespace gyro::tracks::detail
