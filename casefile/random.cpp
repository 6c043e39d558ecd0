// Case files, the [random_manoeuvre] table: a distribution of segment manoeuvres that a design
// sweep (gyrobench sweep case --samples M) draws from, and the draw itself.  Each range is a
// number (fixed) or [lo, hi] (uniform); the keys and their checks are in
// docs/benchmarks-and-sweeps.md ("Design sweeps").
#include "reader.hpp"

#include "gyrobench/verify/random.hpp"

#include <cmath>
#include <random>

namespace gyro {

namespace case_file_detail {

namespace {

// `key` as a number (lo = hi) or a [lo, hi] array; nullopt when absent.
std::optional<UniformRange> range(const Reader& in, const char* key) {
  const toml::node* n = in.node(key);
  if (!n) return std::nullopt;
  if (n->is_number()) {
    const double x = in.required(key);
    return UniformRange{x, x};
  }
  const toml::array* a = n->as_array();
  in.require(a && a->size() == 2 && (*a)[0].is_number() && (*a)[1].is_number(), key,
             "must be a number or [lo, hi] (two numbers)");
  auto value = [](const toml::node& e) {
    return e.is_integer() ? static_cast<double>(e.as_integer()->get()) : e.as_floating_point()->get();
  };
  const UniformRange r{value((*a)[0]), value((*a)[1])};
  in.require(std::isfinite(r.lo) && std::isfinite(r.hi), key, "must be finite");
  in.require(r.lo <= r.hi, key, "must be [lo, hi] with lo <= hi");
  return r;
}

}  // namespace

RandomManoeuvreSpec parse_random_manoeuvre(const toml::table& root, const std::string& name) {
  const Reader in(*table_at(root, "random_manoeuvre", name, true), name, "[random_manoeuvre]",
                  {"segments", "duration_s", "turn_rate", "turn_rate_deg_s", "straight_share", "speed", "course_deg"});
  RandomManoeuvreSpec r;
  const double n = in.required("segments");
  in.require(n >= 1 && n <= 10000 && n == std::floor(n), "segments", "must be a whole number from 1 to 10000");
  r.segments = static_cast<int>(n);
  if (auto d = range(in, "duration_s")) r.duration = *d;
  in.require(r.duration.lo >= kMinSpanS, "duration_s",
             fmt::format("must be [lo, hi] with lo at least {:g} s (the time line's resolution), got lo = {}",
                         kMinSpanS, r.duration.lo));
  in.require(!(in.has("turn_rate") && in.has("turn_rate_deg_s")), "turn_rate", "and turn_rate_deg_s: give one");
  if (auto w = range(in, "turn_rate")) r.turn_rate = *w;
  if (auto w = range(in, "turn_rate_deg_s")) r.turn_rate = {w->lo * kDeg, w->hi * kDeg};
  r.straight_share = in.number("straight_share", 0);
  in.require(r.straight_share >= 0 && r.straight_share <= 1, "straight_share",
             "must be from 0 to 1 (the probability of a straight segment)");
  r.speed = range(in, "speed").value_or(UniformRange{});
  in.require(r.speed.lo >= 0, "speed", "must be >= 0 (m/s, the speed along the track)");
  if (auto c = range(in, "course_deg")) r.course = {c->lo * kDeg, c->hi * kDeg};
  return r;
}

}  // namespace case_file_detail

std::shared_ptr<const SegmentManoeuvre> draw_manoeuvre(const RandomManoeuvreSpec& r, long draw) {
  if (draw < 0 || draw > 0xfffffffeL) throw CaseInputError("a manoeuvre's draw number must be from 0 to 2^32 - 2");
  LazyMt19937 rng(static_cast<LazyMt19937::result_type>(draw + 1));  // std::mt19937's words
  const PortableUniform duration(r.duration.lo, r.duration.hi), turn(r.turn_rate.lo, r.turn_rate.hi),
      speed(r.speed.lo, r.speed.hi), course(r.course.lo, r.course.hi), u(0, 1);
  const double v0 = speed(rng), psi0 = course(rng);
  double v = v0;
  std::vector<ManoeuvreSegment> segs(static_cast<std::size_t>(r.segments));
  for (std::size_t i = 0; i < segs.size(); ++i) {
    ManoeuvreSegment& s = segs[i];
    const bool last = i + 1 == segs.size();
    const double d = duration(rng);  // drawn for the last too: the stream does not depend on `last`
    const bool straight = u(rng) < r.straight_share;
    const double w = turn(rng), target = speed(rng);
    s.duration = last ? INFINITY : d;
    s.turn_rate = straight ? 0.0 : w;
    // The last segment runs on at its start speed (it has no end to reach a speed at).
    s.accel = last ? 0.0 : (target - v) / d;
    if (!last) v = target;
  }
  return std::make_shared<const SegmentManoeuvre>(0.0, v0, psi0, std::move(segs));
}

}  // namespace gyro
