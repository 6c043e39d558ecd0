// Case files, the reading: TOML (toml++) into a CaseFileSpec, a track read by track.cpp
// (data: no solver is linked here, so the fuzz target reads files without the integrators).
// Every key is looked up in a table of the keys that level allows, so a typo is an error naming
// the key, where it is and the nearest valid key.
#include "gyrobench/casefile/case_file.hpp"

#include "reader.hpp"

#include "gyrobench/models/constants.hpp"
#include "gyrobench/models/manoeuvre.hpp"
#include "gyrobench/models/roitenberg_closed_forms.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

namespace gyro {

namespace fs = std::filesystem;
using roitenberg::State4;
using roitenberg::VerticalParams;

namespace {

using namespace case_file_detail;

const std::vector<std::string> kInstrumentKeys = {"model",         "s", "damping_time_min", "k", "r", "free_period_min",
                                                  "schuler_tuned", "g"};

// Roitenberg's vertical (2.12) from its parameters or from the designer's quantities.
VerticalParams instrument(const toml::table& root, const std::string& name) {
  const Reader in(*table_at(root, "instrument", name, true), name, "[instrument]", kInstrumentKeys);
  if (auto m = in.text("model"))
    in.require(*m == "roitenberg-vertical", "model", "must be \"roitenberg-vertical\" or \"gyroframe\"");
  VerticalParams p;
  p.g = in.number("g", constants::roitenberg_g);
  in.require(p.g > 0, "g", "must be > 0 (m/s^2)");
  in.require(!(in.has("s") && in.has("damping_time_min")), "damping_time_min",
             "and s give the damping twice: give one");
  if (auto t = in.number("damping_time_min")) {
    in.require(*t > 0, "damping_time_min", "must be > 0 (tau_s = 2 pi/s, minutes)");
    p.s = 2 * std::numbers::pi / (*t * 60);
  } else {
    p.s = in.required("s");
    in.require(p.s >= 0, "s", "must be >= 0 (the radial correction S/2H, 1/s)");
  }
  p.k = in.required("k");
  in.require(p.k > 0, "k", "must be > 0 (the pendulosity lP/2H, 1/s)");
  const int given = in.has("r") + in.has("free_period_min") + in.boolean("schuler_tuned").value_or(false);
  in.require(given == 1, in.has("r") ? "r" : "free_period_min",
             "needs exactly one of r, free_period_min and schuler_tuned = true");
  return p;
}

// r from whichever of r, free_period_min and schuler_tuned the file gives (needs k, g and R).
double stiffness(const toml::table& root, const std::string& name, const VerticalParams& p) {
  const Reader in(*table_at(root, "instrument", name, true), name, "[instrument]", kInstrumentKeys);
  if (auto r = in.number("r")) {
    in.require(*r > 0, "r", "must be > 0 (the spring stiffness over 2H, 1/s)");
    return *r;
  }
  if (auto T = in.number("free_period_min")) {
    in.require(*T > 0, "free_period_min", "must be > 0 (the undamped free period 2 pi/sqrt(kr), minutes)");
    const double root_kr = 2 * std::numbers::pi / (*T * 60);
    return root_kr * root_kr / p.k;
  }
  // Schuler tuning: kr = g/R, the free period 2 pi sqrt(R/g) = 84.4 min.
  in.require(std::isfinite(p.R), "schuler_tuned", "needs a finite Earth radius ([earth] radius_m)");
  return p.g / p.R / p.k;
}

std::vector<ManoeuvreSegment> segments(const toml::node& n, const std::string& name, const Reader& parent) {
  const toml::array* arr = n.as_array();
  if (!arr || arr->empty())
    parent.require(false, "segment", "must be a non-empty array of tables ([[manoeuvre.segment]])");
  std::vector<ManoeuvreSegment> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::table* t = (*arr)[i].as_table();
    if (!t) parent.require(false, "segment", "must hold tables ([[manoeuvre.segment]])");
    const Reader s(*t, name, fmt::format("[[manoeuvre.segment]] {}", i + 1),
                   {"duration_s", "turn_rate", "turn_rate_deg_s", "accel", "roll_period_s", "roll_amp", "speed_jump"});
    ManoeuvreSegment seg;
    const bool last = i + 1 == arr->size();
    if (auto d = s.number("duration_s")) {
      s.require(*d >= kMinSpanS, "duration_s",
                fmt::format("must be at least {:g} s (the time line's resolution), got {}", kMinSpanS, *d));
      seg.duration = *d;
    } else {
      s.require(last, "duration_s", "is needed on every segment but the last (which runs to the end)");
    }
    s.require(!(s.has("turn_rate") && s.has("turn_rate_deg_s")), "turn_rate", "and turn_rate_deg_s: give one");
    seg.turn_rate = s.has("turn_rate") ? s.required("turn_rate") : s.number("turn_rate_deg_s", 0) * kDeg;
    seg.accel = s.number("accel", 0);
    seg.speed_jump = s.number("speed_jump", 0);  // at the segment's start: γ jumps by −kΔv/g
    if (auto T = s.number("roll_period_s")) {
      s.require(*T > 0, "roll_period_s", "must be > 0 (the orbital period 2 pi/m, s)");
      seg.roll_freq = 2 * std::numbers::pi / *T;
      s.require(std::isfinite(seg.roll_freq), "roll_period_s",
                fmt::format("= {:g} s gives a roll frequency 2 pi / T that is not a finite number", *T));
      seg.roll_amp = s.required("roll_amp");
    } else {
      s.require(!s.has("roll_amp"), "roll_amp", "needs roll_period_s");
    }
    out.push_back(seg);
  }
  return out;
}

}  // namespace

namespace {

CaseFileSpec parse_spec(std::string_view text, const std::string& name, const fs::path& base);

}  // namespace

CaseFileSpec parse_case_spec(std::string_view text, const std::string& name, const fs::path& base) {
  try {
    return parse_spec(text, name, base);
  } catch (const CaseFileError& e) {
    throw CaseFileError(one_line(e.what()));
  }
}

namespace {

// Roitenberg's vertical: the instrument, the Earth, the manoeuvre and the initial state into
// `out`; returns what the manoeuvre is, for the case's reference line.
// The instrument and the Earth it runs on: (2.12)'s s, k, r, g, R, U, phi.
VerticalParams instrument_on_earth(const toml::table& root, const std::string& name) {
  VerticalParams p = instrument(root, name);
  double radius = constants::roitenberg_R;
  bool speed_term = true;
  p.U = constants::roitenberg_U;
  p.phi = 0;
  if (const toml::table* e = table_at(root, "earth", name, false)) {
    const Reader earth(*e, name, "[earth]", {"latitude_deg", "rate", "radius_m", "speed_term"});
    const double lat = earth.number("latitude_deg", 0);
    earth.require(std::abs(lat) <= 90, "latitude_deg", "must be in [-90, 90]");
    p.phi = lat * kDeg;
    p.U = earth.number("rate", constants::roitenberg_U);
    earth.require(p.U >= 0, "rate", "must be >= 0 (the Earth rate U, rad/s)");
    radius = earth.number("radius_m", constants::roitenberg_R);
    earth.require(radius > 0, "radius_m", "must be > 0 (m)");
    speed_term = earth.boolean("speed_term").value_or(true);
  }
  p.R = radius;
  p.r = stiffness(root, name, p);  // Schuler tuning takes the radius even without the speed term
  // Without the speed term −v/R of (2.12), as §5 drops it.
  if (!speed_term) p.R = std::numeric_limits<double>::infinity();
  return p;
}

// Settled on a straight run at m's start speed and course: the equilibrium (3.7), (3.8).
State4 settled_start(const VerticalParams& p, const SegmentManoeuvre& m) {
  const InputSample in0 = m.at(m.t0());
  return roitenberg::speed_deviation(p, in0.psi, in0.v);
}

// [initial] for the instrument p on the manoeuvre m: the given angles, or settled on m's start
// (`settled` says which).
State4 initial_state(const toml::table& root, const std::string& name, const VerticalParams& p,
                     const SegmentManoeuvre& m, bool& settled);

// The keys of [manoeuvre] that only a recorded track has.
constexpr const char* kTrackKeys[] = {"track_max_mib", "track_format",      "hold_course_below_speed", "max_gap_s",
                                      "gaps",          "track_time_source", "track_vtg_epoch"};

bool latitude_given(const toml::table& root) {
  const toml::node* e = root.get("earth");
  return e && e->is_table() && e->as_table()->contains("latitude_deg");
}

std::string vertical_part(const toml::table& root, const std::string& name, const fs::path& base, CaseFileSpec& out,
                          const Reader& top) {
  VerticalParams p = instrument_on_earth(root, name);
  // ---- the manoeuvre -------------------------------------------------------------------------
  const Reader man(*table_at(root, "manoeuvre", name, true), name, "[manoeuvre]",
                   {"speed", "course_deg", "segment", "track", "track_max_mib", "track_format",
                    "hold_course_below_speed", "max_gap_s", "gaps", "track_time_source", "track_vtg_epoch"});
  std::shared_ptr<const SegmentManoeuvre> m;
  std::string manoeuvre_text;
  if (man.text("track")) {
    man.require(!man.has("segment") && !man.has("speed") && !man.has("course_deg"), "track",
                "gives the whole manoeuvre: no segment, speed or course_deg beside it");
    TrackPart part = read_track_part(root, man, name, base, !latitude_given(root), out);
    m = std::move(part.m);
    manoeuvre_text = std::move(part.text);
    if (part.start_latitude) p.phi = *part.start_latitude;  // the settled start's and the report's latitude
  } else {
    for (const char* k : kTrackKeys)
      man.require(!man.has(k), k, "is a key of a recorded track; this manoeuvre has none");
    top.require(!top.has("track"), "track", "maps a recorded track's columns; this manoeuvre has no track");
    const toml::node* segs = man.node("segment");
    std::vector<ManoeuvreSegment> list =
        segs ? segments(*segs, name, man) : std::vector<ManoeuvreSegment>{ManoeuvreSegment{}};
    const std::size_t n = list.size();
    m = std::make_shared<const SegmentManoeuvre>(0.0, man.number("speed", 0), man.number("course_deg", 0) * kDeg,
                                                 std::move(list));
    manoeuvre_text = fmt::format("{} segment(s)", n);
  }
  out.instrument = p;
  out.manoeuvre = m;
  out.x0 = initial_state(root, name, p, *m, out.settled);
  if (table_at(root, "random_manoeuvre", name, false)) out.random_manoeuvre = parse_random_manoeuvre(root, name);
  return manoeuvre_text;
}

State4 initial_state(const toml::table& root, const std::string& name, const VerticalParams& p,
                     const SegmentManoeuvre& m, bool& settled) {
  State4 x0{};
  settled = false;
  if (const toml::table* i = table_at(root, "initial", name, false)) {
    const Reader init(
        *i, name, "[initial]",
        {"alpha", "beta", "gamma", "delta", "alpha_arcmin", "beta_arcmin", "gamma_arcmin", "delta_arcmin", "settled"});
    const char* names[] = {"alpha", "beta", "gamma", "delta"};
    settled = init.boolean("settled").value_or(false);
    if (settled) {
      for (const char* k : names)
        init.require(!init.has(k) && !init.has((std::string(k) + "_arcmin").c_str()), "settled",
                     "gives the whole initial state: no alpha ... delta beside it");
      x0 = settled_start(p, m);
    }
    for (int k = 0; k < 4 && !settled; ++k) {
      const std::string am = std::string(names[k]) + "_arcmin";
      init.require(!(init.has(names[k]) && init.has(am.c_str())), names[k], "is given twice (rad and arcmin)");
      x0[static_cast<std::size_t>(k)] =
          init.has(am.c_str()) ? init.required(am.c_str()) * kArcmin : init.number(names[k], 0);
    }
  }
  return x0;
}

// Speed along the track (Roitenberg's v) is a magnitude: a segment or a jump that takes it below
// 0 before t_end describes no ship.
void check_speed(const SegmentManoeuvre& m, double t_end, const std::string& name) {
  for (std::size_t i = 0; i < m.segments().size() && m.segment_start(i) < t_end; ++i) {
    const ManoeuvreSegment& sg = m.segments()[i];
    const double end = std::min(t_end, m.segment_start(i) + sg.duration);
    const double v0 = m.speed_at_start(i), dv = sg.accel * (end - m.segment_start(i)), v1 = v0 + dv;
    // Rounding's -1e-17 at a segment's end is a speed of 0 (the manoeuvre clamps it), not a ship going astern.
    const double rounding = 8 * std::numeric_limits<double>::epsilon() * (std::abs(v0) + std::abs(dv));
    if (v0 < 0 || v1 < -rounding)
      throw CaseFileError(
          fmt::format("{}: segment {}: the speed becomes negative (v = {:.6g} m/s at its start, {:.6g} at {:.6g} s): "
                      "the speed along the track must stay >= 0",
                      name, i + 1, v0, v1, end));
  }
}

CaseFileSpec parse_spec(std::string_view text, const std::string& name, const fs::path& base) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    if (const std::string log = track_instead(text, name); !log.empty()) throw CaseFileError(log);
    const auto& r = e.source();
    std::string what(e.description());
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw CaseFileError(fmt::format("{}:{}:{}: {}", name, r.begin.line, r.begin.column, what));
  }
  check_float_range(root, text, name);
  const Reader top(
      root, name, "the file",
      {"id", "title", "instrument", "earth", "manoeuvre", "track", "random_manoeuvre", "initial", "output", "solvers"});
  CaseFileSpec out;
  out.inputs.push_back({name, digest_of(text)});
  // Ishlinsky's gyroframe or Roitenberg's vertical: [instrument] model says which.
  std::string manoeuvre_text;
  const toml::node* model = table_at(root, "instrument", name, true)->get("model");
  if (model && model->value<std::string>() == std::optional<std::string>("gyroframe")) {
    top.require(!top.has("random_manoeuvre"), "random_manoeuvre",
                "draws manoeuvres for Roitenberg's vertical; the gyroframe moves smoothly ([manoeuvre])");
    top.require(!top.has("track"), "track", "maps a recorded track's columns; the gyroframe moves smoothly");
    out.gyroframe = parse_gyroframe(root, name);
  } else
    manoeuvre_text = vertical_part(root, name, base, out, top);
  const Reader o(*table_at(root, "output", name, true), name, "[output]", {"t_end_s", "intervals"});
  const double t0 = out.manoeuvre ? out.manoeuvre->t0() : 0.0, t_end = o.required("t_end_s");
  o.require(t_end > t0, "t_end_s", fmt::format("must be after the manoeuvre's start ({} s)", t0));
  if (out.manoeuvre) check_speed(*out.manoeuvre, t_end, name);
  const double intervals = o.number("intervals", 200);
  o.require(intervals >= 1 && intervals <= 1e5 && intervals == std::floor(intervals), "intervals",
            "must be a whole number from 1 to 100000");
  o.require((t_end - t0) / intervals >= kMinSpanS, "t_end_s",
            fmt::format("= {} s gives {} intervals of {:.3g} s from the start at {} s; the outputs must be at least "
                        "{:g} s apart (a later t_end_s or fewer intervals)",
                        t_end, intervals, (t_end - t0) / intervals, t0, kMinSpanS));
  if (const toml::node* s = root.get("solvers")) {
    const toml::array* a = s->as_array();
    if (!a) top.require(false, "solvers", "must be an array of solver ids");
    top.require(!a->empty(), "solvers",
                "is empty: name at least one solver, or leave the key out for every solver that applies");
    for (const auto& e : *a) {
      if (!e.is_string()) top.require(false, "solvers", "must be an array of solver ids (strings)");
      const std::string id = e.value<std::string>().value();
      top.require(std::find(out.solvers.begin(), out.solvers.end(), id) == out.solvers.end(), "solvers",
                  "lists '" + one_line(id) + "' twice");
      out.solvers.push_back(id);
    }
  }
  // ---- the case --------------------------------------------------------------------------------
  CaseInfo info;
  info.id = top.text("id").value_or(fs::path(name).stem().string());
  {
    bool ok = !info.id.empty() && info.id.size() <= 64 && info.id[0] != '-';
    for (char ch : info.id) ok = ok && ((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '-');
    top.require(ok, "id", "must be 1 to 64 of a-z, 0-9 and - (not first), as a case id (give id = \"...\")");
  }
  info.title = top.text("title").value_or("a case file's instrument and manoeuvre");
  info.paper = "case file";
  info.section = name;
  if (out.gyroframe) {
    info.equations =
        merkin_1963({cite::eq(5, 1), cite::eq(5, out.gyroframe->frame.moments == merkin::Moments::merkin ? 3 : 4)});
    info.kind = CaseKind::invariant;
    info.system = "a case file's gyro-horizon-compass on the ellipsoid (Merkin (1963) §5)";
    // The reference's text: the case's (gyroframe.cpp), which names its solvers.
  } else {
    info.equations = roitenberg_1943({cite::eq(2, 12)});
    info.kind = CaseKind::exact;
    info.system = "a case file's four-gyro vertical: the precession equations (2.12)";
    info.reference = "the exact propagator (expm) on the piecewise-LTI form of (2.12) for " + manoeuvre_text +
                     "; expm is not judged against itself";
  }
  out.info = info;
  out.t_end = t_end;
  out.intervals = static_cast<int>(intervals);
  return out;
}

}  // namespace

std::string read_case_file_text(const fs::path& file) { return read_file(file, "case file"); }

CaseFileSpec load_case_spec(const fs::path& file) {
  return parse_case_spec(read_case_file_text(file), file.string(), file.parent_path());
}

}  // namespace gyro

namespace gyro {

const std::vector<std::string>& instrument_keys_to_vary() {
  static const std::vector<std::string> keys = {"s", "damping_time_min", "k", "r", "free_period_min"};
  return keys;
}

CaseFileSpec vary_instrument(const CaseFileSpec& base, std::string_view text, const std::string& name,
                             const std::vector<std::pair<std::string, double>>& values) {
  if (base.gyroframe || !base.manoeuvre)
    throw CaseFileError(name + ": only Roitenberg's vertical's instrument can be varied (not the gyroframe's)");
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw CaseFileError(name + ": " + std::string(e.description()));
  }
  toml::table* in = root["instrument"].as_table();
  if (!in) throw CaseFileError(name + ": no [instrument] table");
  for (const auto& [key, v] : values) {
    const auto& keys = instrument_keys_to_vary();
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      throw CaseFileError(
          fmt::format("{}: [instrument] {} cannot be varied (these can: s, damping_time_min, k, r, "
                      "free_period_min)",
                      name, key));
    // The value replaces the file's way of giving the same quantity.
    if (key == "s" || key == "damping_time_min") {
      in->erase("s");
      in->erase("damping_time_min");
    }
    if (key == "r" || key == "free_period_min") {
      in->erase("r");
      in->erase("free_period_min");
      in->erase("schuler_tuned");
    }
    in->insert_or_assign(key, v);
  }
  CaseFileSpec out = base;
  try {
    out.instrument = instrument_on_earth(root, name);
    // Given angles do not depend on the instrument; a settled start is settled for the new one.
    if (base.settled) out.x0 = settled_start(out.instrument, *base.manoeuvre);
  } catch (const CaseFileError& e) {
    throw CaseFileError(one_line(e.what()));
  }
  return out;
}

CaseFileSpec with_manoeuvre(const CaseFileSpec& spec, std::shared_ptr<const SegmentManoeuvre> m) {
  if (spec.gyroframe) throw CaseFileError(spec.info.section + ": the gyroframe's manoeuvre cannot be replaced");
  CaseFileSpec out = spec;
  out.manoeuvre = std::move(m);
  if (out.settled) out.x0 = settled_start(out.instrument, *out.manoeuvre);
  check_speed(*out.manoeuvre, out.t_end, spec.info.section);
  return out;
}

}  // namespace gyro
