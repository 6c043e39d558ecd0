// Tracks in NMEA 0183 (NMEA 0183 v4.11; the sentence formats as in the standard's RMC, VTG, GGA,
// GNS, GLL and ZDA): the velocity over ground from RMC (SOG in knots, COG true) and VTG (COG
// true, SOG in knots or else km/h), the time from RMC, GGA, GNS, GLL and ZDA (one of them the
// log's clock, nmea_clock.hpp), the date from RMC and ZDA, the latitude from RMC, GGA, GNS and
// GLL.  Any talker (GP, GN, GL, GA, II, IN, ...); the checksum, the XOR of the bytes between
// '$' and '*', is verified.  A sentence with a bad or no checksum, no fix (status V, mode N, GGA
// quality 0), a mode that is not a measurement (E estimated, M manual, S simulator), an empty or
// malformed field it needs, or a velocity before the first time is dropped and counted by
// reason; another sentence is skipped and counted by type.  One sample per epoch, streamed: the
// reader holds one line and one pending sample, whatever the log's length.
#include "nmea_clock.hpp"
#include "nmea_sentence.hpp"
#include "positions.hpp"
#include "rules.hpp"

namespace gyro::tracks::detail {

namespace {

// One more of `key`, without building a string when the key is there (most lines).
void count(std::map<std::string, std::size_t, std::less<>>& m, std::string_view key) {
  const auto it = m.find(key);
  if (it != m.end())
    ++it->second;
  else
    m.emplace(std::string(key), 1);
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

// A mode indicator (NMEA 2.3 and later) that is not a measurement: E estimated (dead
// reckoning), M manual input, S simulator.  N (no fix) is counted as no fix.
bool not_measured(std::string_view mode) { return mode == "E" || mode == "M" || mode == "S"; }

constexpr const char* kNotMeasured = "not measured (mode E, M or S)";
constexpr const char* kNoFix = "no fix (status V or mode N)";

class NmeaReader {
 public:
  NmeaReader(const Options& o, Rules& rules, Summary& sum)
      : o_(o), rules_(rules), sum_(sum), choice_(o.time_source), intervals_(rules, sum) {}
  void line(std::string_view l, std::size_t no);
  void finish();
  const Clock& clock() const { return clock_; }

 private:
  void drop(std::string_view why) { count(sum_.dropped, why); }
  bool on_time(TimeSentence s, std::string_view tod_text, std::optional<long> date, std::size_t no);
  void velocity(double speed, double course, bool own_fix, std::size_t no);
  void flush();
  void close_epoch();
  void from_positions();
  void update_position();
  void rmc(std::size_t no);
  void vtg(std::size_t no);
  void zda(std::size_t no);
  std::string dropped_text() const {
    std::string s;
    for (const auto& [k, v] : sum_.dropped) s += fmt::format("{}{} {}", s.empty() ? "; dropped: " : ", ", v, k);
    return s;
  }
  const Options& o_;
  Rules& rules_;
  Summary& sum_;
  Clock clock_;
  ClockChoice choice_;
  Fields f_;
  double now_ = 0;  // the current epoch's time on the clock
  bool epoch_started_ = false;
  bool have_velocity_ = false, pending_own_fix_ = false;
  bool vtg_since_time_ = false, vtg_between_ = false;  // a VTG since the last time; one between two epochs
  std::optional<RawSample> vtg_next_;                  // vtg_opens_epoch: a VTG for the next epoch
  RawSample pending_{};
  Position pos_;
  double lat_ = kNaN, lon_ = kNaN;  // the pending sample's position
  bool pos_final_ = false;          // it is final: a later epoch's position came before the flush
  // A log of positions: the intervals between its epochs' positions, and the first epochs held.
  static constexpr std::size_t kEarlyEpochs = 10;
  struct Early {
    double lat, lon, t;  // degrees, s
    std::size_t line;
  };
  PositionIntervals intervals_;
  std::array<Early, kEarlyEpochs> early_{};
  std::size_t n_early_ = 0, line_no_ = 0;
  bool any_velocity_ = false, from_positions_ = false;
  std::optional<double> first_;
};

void NmeaReader::finish() {
  close_epoch();
  flush();
  if (!any_velocity_ && !from_positions_ && n_early_ >= 3) from_positions();  // a short log of positions
  if (from_positions_) first_ = intervals_.first_sample();
  if (!clock_.started || !first_)
    rules_.fail(0, "no usable sentence (a velocity from RMC or VTG, with a time from RMC, GGA, GNS, GLL or ZDA" +
                       std::string(o_.time_source ? fmt::format("; the clock is {}'s, as {} says",
                                                                time_sentence_id(*o_.time_source), o_.names.time_source)
                                                  : "") +
                       ")" + dropped_text());
  sum_.clock_start =
      clock_.base ? clock_.text(*first_) : clock_.text(*first_) + " (a time of day: the log has no date)";
  sum_.time_source = time_sentence_id(*choice_.chosen());
  sum_.late_dates = clock_.late_dates;
  sum_.vtg_opens_epoch = o_.vtg_opens_epoch;
  choice_.finish(sum_);
}

// A time from a sentence of kind `s`.  The clock's sentence starts a new epoch when its time
// moves; another's is compared with the epoch's time and gives the date if the clock has none.
bool NmeaReader::on_time(TimeSentence s, std::string_view tod_text, std::optional<long> date, std::size_t no) {
  const auto tod = time_of_day(tod_text);
  if (!tod) {
    drop(tod_text.empty() ? "empty field" : "malformed field");
    return false;
  }
  // A VTG followed by a time of a new epoch lay between two epochs: which one it belongs to the
  // log cannot say (a receiver may send it last in its epoch or first).
  if (vtg_since_time_ && clock_.started && std::abs(tod_difference(*tod, clock_.last_tod)) > kEpochTolerance)
    vtg_between_ = true;
  vtg_since_time_ = false;
  const auto before = choice_.chosen();
  if (!choice_.is_clock(s)) {
    // A time of another epoch (the next one's, its clock sentence lost or still to come): the
    // pending sample keeps the position it has, not this sentence's.
    if (have_velocity_ && !pos_final_ && std::abs(tod_difference(*tod, clock_.last_tod)) > kEpochTolerance) {
      update_position();
      pos_final_ = true;
    }
    choice_.other(s, *tod, sum_);
    if (date) clock_.learn_date(*tod, *date);
    return true;
  }
  if (before && before != choice_.chosen() && !first_) {
    // A better clock before the first sample (a ZDA, then the GGA of its epoch): it starts anew.
    if (have_velocity_) drop("before the first time");
    have_velocity_ = false;
    const auto base = clock_.base;
    clock_ = Clock{};
    clock_.base = base;
    epoch_started_ = false;
  }
  auto t = clock_.at(*tod, date);
  if (!t && have_velocity_ && clock_.last - clock_.refused < kClockStep) {
    have_velocity_ = false;  // the epoch the clock stepped back from
    drop("an epoch the clock then stepped back from");
    clock_.step_back();
    t = clock_.last;
  }
  if (!t)
    rules_.fail(no, fmt::format("time {} goes back before the previous epoch's {} (a log is in time order)",
                                clock_.text(clock_.refused), clock_.text(clock_.last)));
  if (*t != now_ || !epoch_started_) {
    close_epoch();
    flush();
    choice_.epoch(clock_.last_tod, sum_);
    epoch_started_ = true;
    now_ = *t;
    if (vtg_next_) velocity(vtg_next_->speed, vtg_next_->course, false, vtg_next_->line), vtg_next_.reset();
  }
  now_ = *t;
  return true;
}

// A velocity for the current epoch.  An RMC's is its own fix's: a VTG in the same epoch does not
// replace it (a VTG that opens the next epoch before its RMC would give this one the next
// epoch's velocity).
void NmeaReader::velocity(double speed, double course, bool own_fix, std::size_t no) {
  if (!clock_.started) return drop("before the first time");
  if (from_positions_) return drop("a velocity in a log read by its positions");
  if (have_velocity_ && pending_own_fix_ && !own_fix) return;
  pending_.t = now_;
  pending_.speed = speed;
  pending_.course = course;
  pending_.line = no;
  have_velocity_ = true;
  pending_own_fix_ = own_fix;
}

// The epoch ending: a log with positions and no velocity (GGA, GLL or GNS alone) is read by its
// positions, as a GPX is: known after kEarlyEpochs epochs with a position and no velocity, which
// are held until then (a log whose velocities start later is read by them).
void NmeaReader::close_epoch() {
  if (have_velocity_) {
    any_velocity_ = true;
    n_early_ = 0;
  }
  if (have_velocity_ || any_velocity_ || !epoch_started_ || !pos_.fresh) return;
  update_position();
  if (std::isnan(lat_)) return;
  const Early e{lat_ / kDegree, lon_ / kDegree, now_, line_no_};
  if (from_positions_) return intervals_.point(e.lat, e.lon, e.t, e.line);
  early_[n_early_++] = e;
  if (n_early_ == early_.size()) from_positions();
}

void NmeaReader::from_positions() {
  from_positions_ = true;
  sum_.velocities_from_positions = true;
  for (std::size_t i = 0; i < n_early_; ++i)
    intervals_.point(early_[i].lat, early_[i].lon, early_[i].t, early_[i].line);
  n_early_ = 0;
}

void NmeaReader::update_position() {
  if (!pos_.fresh) return;
  pos_.fresh = false;
  const auto la = angle(pos_.lat, pos_.ns, false), lo = angle(pos_.lon, pos_.ew, true);
  if (la && lo) lat_ = *la, lon_ = *lo;
}

void NmeaReader::flush() {
  if (!have_velocity_) return;
  if (!pos_final_) update_position();
  pos_final_ = false;
  pending_.latitude = lat_;
  pending_.longitude = lon_;
  if (!first_) first_ = pending_.t;
  if (std::isnan(pending_.course)) ++sum_.course_not_given;
  if (!pending_own_fix_) ++sum_.vtg_velocities, sum_.vtg_between_epochs += vtg_between_ ? 1 : 0;
  vtg_between_ = false;
  have_velocity_ = false;
  rules_.add(pending_);
}

// RMC: time, status, lat, N/S, lon, E/W, SOG (kn), COG (true), date ddmmyy, var, E/W, mode.  An
// empty COG is a receiver's "no course" (it blanks it at rest): the course is held.
void NmeaReader::rmc(std::size_t no) {
  if (f_[2] != "A" || f_[12] == "N") return drop(kNoFix);  // status A: valid; V (or anything else): not
  if (not_measured(f_[12])) return drop(kNotMeasured);
  const std::string_view d = f_[9];
  if (f_[1].empty() || f_[2].empty() || f_[7].empty() || d.empty()) return drop("empty field");
  const auto sog = num(f_[7]);
  const auto cog = f_[8].empty() ? std::optional<double>(kNaN) : num(f_[8]);
  if (!sog || !cog || !(*sog >= 0) || d.size() != 6 || d.find_first_not_of("0123456789") != std::string_view::npos)
    return drop("malformed field");
  const long yy = (d[4] - '0') * 10 + d[5] - '0';
  const auto date =
      civil_date(yy < 80 ? 2000 + yy : 1900 + yy, (d[2] - '0') * 10 + d[3] - '0', (d[0] - '0') * 10 + d[1] - '0');
  if (!date) return drop("malformed field");
  if (!on_time(TimeSentence::rmc, f_[1], date, no)) return;
  pos_.set(f_[3], f_[4], f_[5], f_[6]);
  velocity(*sog * kKnot, *cog * kDegree, choice_.chosen() == TimeSentence::rmc, no);
}

// VTG: COG true, T, COG magnetic, M, SOG (kn), N, SOG (km/h), K, mode.
void NmeaReader::vtg(std::size_t no) {
  if (f_[9] == "N") return drop(kNoFix);
  if (not_measured(f_[9])) return drop(kNotMeasured);
  const bool kn = !f_[5].empty();
  if (!kn && f_[7].empty()) return drop("empty field");
  const auto sog = num(kn ? f_[5] : f_[7]);
  const auto cog = f_[1].empty() ? std::optional<double>(kNaN) : num(f_[1]);
  if (!sog || !cog || !(*sog >= 0)) return drop("malformed field");
  const double v = *sog * (kn ? kKnot : kKmh), c = *cog * kDegree;
  vtg_since_time_ = true;
  if (!o_.vtg_opens_epoch) return velocity(v, c, false, no);
  vtg_next_ = RawSample{};
  vtg_next_->speed = v, vtg_next_->course = c, vtg_next_->line = no;
}

// ZDA: time, day, month, year, zone hours, zone minutes (the time is UTC).  A ZDA with the time
// alone (instruments that send the time of day, not the date) is a time of day.
void NmeaReader::zda(std::size_t no) {
  if (f_[1].empty()) return drop("empty field");
  std::optional<long> date;
  if (!f_[2].empty() || !f_[3].empty() || !f_[4].empty()) {
    const auto dd = num(f_[2]), mm = num(f_[3]), yyyy = num(f_[4]);
    // In range before the casts (a day of 1e123 is no long); civil_date then checks the month's length.
    if (!dd || !mm || !yyyy || !(*yyyy >= 1980 && *yyyy <= 9999) || !(*dd >= 1 && *dd <= 31) ||
        !(*mm >= 1 && *mm <= 12) || *dd != std::floor(*dd) || *mm != std::floor(*mm) || *yyyy != std::floor(*yyyy))
      return drop("malformed field");
    date = civil_date(static_cast<long>(*yyyy), static_cast<long>(*mm), static_cast<long>(*dd));
    if (!date) return drop("malformed field");
  }
  on_time(TimeSentence::zda, f_[1], date, no);
}

void NmeaReader::line(std::string_view l, std::size_t no) {
  line_no_ = no;
  if (!l.empty() && l[0] == '#') {  // a comment, as gpsd's logs open with their receiver's description
    count(sum_.skipped, "comment (#)");
    return;
  }
  const Frame fr = frame(l);
  if (fr.start == std::string_view::npos) {
    if (l.find_first_not_of(" \t\r") != std::string_view::npos) count(sum_.skipped, "not a sentence");
    return;
  }
  if (fr.star == std::string_view::npos) {
    if (l[fr.start] == '!') return count(sum_.skipped, "encapsulated (!)");
    return drop("no checksum");
  }
  std::size_t start = fr.start, restart = 0;
  unsigned x = split(l.substr(start + 1, fr.star - start - 1), f_, restart);
  if (restart) {  // a later '$' or '!' (a doubled "$$", binary noise): the sentence starts at the last
    const std::size_t later = start + restart;
    const Frame again = frame(l.substr(later));
    if (again.start != 0) {  // no address after it: not a sentence after all
      count(sum_.skipped, "not a sentence");
      return;
    }
    start = later;
    x = split(l.substr(start + 1, fr.star - start - 1), f_, restart);
  }
  if (l[start] == '!') {  // encapsulated (AIS): not the ship's own velocity
    count(sum_.skipped, "encapsulated (!)");
    return;
  }
  if (static_cast<unsigned>(hex(l[fr.star + 1]) * 16 + hex(l[fr.star + 2])) != x) return drop("bad checksum");
  const std::string_view addr = f_[0];
  const std::string_view type = addr.size() == 5 && addr[0] != 'P' ? addr.substr(2) : std::string_view();
  if (type == "RMC") {
    rmc(no);
  } else if (type == "VTG") {
    vtg(no);
  } else if (type == "GGA") {
    // GGA: time, lat, N/S, lon, E/W, quality (0 no fix; 6 estimated, 7 manual, 8 simulator), ...
    if (f_[6] == "0") return drop(kNoFix);
    if (f_[6] == "6" || f_[6] == "7" || f_[6] == "8") return drop(kNotMeasured);
    if (f_[1].empty()) return drop("empty field");
    if (on_time(TimeSentence::gga, f_[1], std::nullopt, no)) pos_.set(f_[2], f_[3], f_[4], f_[5]);
  } else if (type == "GNS") {
    // GNS: time, lat, N/S, lon, E/W, mode (one letter a constellation: all N is no fix), ...
    const std::string_view mode = f_[6];
    if (mode.empty() || mode.find_first_not_of('N') == std::string_view::npos) return drop(kNoFix);
    if (mode.find_first_not_of("EMS") == std::string_view::npos) return drop(kNotMeasured);
    if (f_[1].empty()) return drop("empty field");
    if (on_time(TimeSentence::gns, f_[1], std::nullopt, no)) pos_.set(f_[2], f_[3], f_[4], f_[5]);
  } else if (type == "GLL") {
    // GLL: lat, N/S, lon, E/W, time, status, mode.
    if (f_[6] != "A" || f_[7] == "N") return drop(kNoFix);  // status A: valid (Magellan writes N,V: not)
    if (not_measured(f_[7])) return drop(kNotMeasured);
    if (f_[5].empty()) return drop("empty field");
    if (on_time(TimeSentence::gll, f_[5], std::nullopt, no)) pos_.set(f_[1], f_[2], f_[3], f_[4]);
  } else if (type == "ZDA") {
    zda(no);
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
