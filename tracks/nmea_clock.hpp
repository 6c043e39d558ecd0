// An NMEA log's clock (docs/tracks.md, "Epochs and the clock"): which sentence's times are the
// samples' times, the day of each time across midnight, and the epochs in which the log's other
// time-carrying sentences disagree with it.  Private to tracks/ (nmea.cpp).
#pragma once

#include "gyrobench/tracks/track.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace gyro::tracks::detail {

// Times closer than this are one epoch (gpsd's NMEA driver starts a new reporting cycle when the
// time moves by more than 10 ms): a receiver that stamps one epoch's sentences a few
// milliseconds apart (Magellan eXplorist, Ashtech) is not a log whose time goes back.
inline constexpr double kEpochTolerance = 0.010;  // s
// A clock that steps back by less than this (Telit's HE910 steps its clock back 0.30 s at its
// first fix) replaces the epoch it stepped back from: that epoch is dropped, counted.  A time
// going back further is refused: the log is not in time order.
inline constexpr double kClockStep = 1.0;  // s

// a − b for two times of day, the short way round midnight, in [−43200, 43200] (s): what
// std::remainder(a − b, 86400) gives, without its cost (the reader calls it a few times a sentence).
inline double tod_difference(double a, double b) {
  const double d = a - b;
  return d > 43200 ? d - 86400 : d < -43200 ? d + 86400 : d;
}

// The day of each time, counted from the first time's day.  A date fixes the day; a time of day
// alone stays on the current day unless it is half a day before the last one's (midnight
// passed: the next day) or half a day after it (a sentence from before midnight read after a
// date of the new day: the day before).  A date one day behind just after midnight, a receiver
// that rolls its date one sentence late, is taken as the next day.
struct Clock {
  bool started = false;
  long day = 0;                   // day index of the last time
  std::optional<long> base;       // the date of day index 0, days since 1970-01-01
  double last_tod = 0, last = 0;  // the last time of day, and day * 86400 + it
  double refused = 0;             // the time `at` last computed (the one it refused, if it did)
  long refused_day = 0;
  double refused_tod = 0;
  std::size_t late_dates = 0;  // dates taken as the next day (rolled late at midnight)

  // The time on the log's clock of a clock sentence (within kEpochTolerance of the last time:
  // the last time, the same epoch), or nullopt if it goes backwards.
  std::optional<double> at(double tod, std::optional<long> date);
  // Take the refused time as the last: the receiver stepped its clock back.
  void step_back() {
    day = refused_day;
    last_tod = refused_tod;
    last = refused;
  }
  // The day index a time of day has against the last time (the half-day rule).
  long day_of(double tod) const;
  // A date from a sentence that is not the clock's fixes the day of index 0 if none has.
  void learn_date(double tod, long date);
  std::string text(double t) const;
};

// The clock's choice and what the other sentences said: the sentence whose times are the clock
// (the first in TimeSentence's order the log has, or the one the user names), and per other
// sentence the times that differ from the nearest clock time (the epoch's before it or the next
// one's: a sentence may open an epoch before the clock's) by more than kEpochTolerance.  Where a
// sentence comes twice between two clock times, the clock's sentence of an epoch was lost: its
// times between the two clock times are that epoch's, not disagreements.
class ClockChoice {
 public:
  explicit ClockChoice(std::optional<TimeSentence> forced) : forced_(forced) {}
  // Whether a sentence of this kind is the clock's (and, by the rule, makes it so).
  bool is_clock(TimeSentence s);
  std::optional<TimeSentence> chosen() const { return forced_ ? forced_ : chosen_; }
  // A time of day from a sentence that is not the clock's.
  void other(TimeSentence s, double tod, Summary& sum);
  // A new epoch's clock time of day.
  void epoch(double tod, Summary& sum);
  // After the last sentence.
  void finish(Summary& sum);

 private:
  void resolve(std::size_t s, std::optional<double> next, Summary& sum);
  std::optional<TimeSentence> forced_, chosen_;
  std::optional<double> clock_tod_;  // the current epoch's
  // Per TimeSentence, its times since the last clock time, not yet compared (at most 8: a
  // receiver that sends one sentence more often than the clock's is compared as it goes).
  std::array<std::array<double, 8>, 5> waiting_{};
  std::array<std::size_t, 5> n_waiting_{};
};

}  // namespace gyro::tracks::detail
