// Tracks in GPX 1.1 (Topografix, https://www.topografix.com/GPX/1/1/; 1.0 reads the same):
// gpx/trk/trkseg/trkpt with lat, lon (degrees, WGS84) and time (ISO 8601), parsed by pugixml
// (Debian libpugixml-dev).  The log holds positions, the model velocities: each interval between
// consecutive points becomes one sample at its midpoint in time, its speed the geodesic distance
// on WGS84 over the interval's duration and its course the geodesic's azimuth at its midpoint,
// both from GeographicLib (Karney 2013, "Algorithms for geodesics", J. Geodesy 87: accurate to
// 15 nm), the latitude the geodesic's midpoint's.  The trkpts of every trkseg and trk are one
// sequence in document order, a new trkseg a break (reception lost: the interval across it is no
// sample); a point at the previous one's time is dropped (counted); a trkseg without times, a
// route and a waypoint are skipped (counted).
#include "positions.hpp"
#include "rules.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <new>

namespace gyro::tracks::detail {

namespace {

// An element's name without its namespace prefix (gpx:trkpt is trkpt).
std::string_view local(const pugi::xml_node& n) {
  const std::string_view s = n.name();
  const auto c = s.rfind(':');
  return c == std::string_view::npos ? s : s.substr(c + 1);
}

// The line of a byte offset, counted on from the last one asked (offsets come in document order).
class Lines {
 public:
  explicit Lines(const std::string& text) : text_(text) {}
  std::size_t at(std::ptrdiff_t offset) {
    if (offset < 0) return 0;
    const auto o = std::min(static_cast<std::size_t>(offset), text_.size());
    if (o < pos_) pos_ = 0, line_ = 1;
    for (; pos_ < o; ++pos_) line_ += text_[pos_] == '\n';
    return line_;
  }

 private:
  const std::string& text_;
  std::size_t pos_ = 0, line_ = 1;
};

// pugixml's allocations counted against what the file's cap leaves once the text is held: its
// copy of the text and its nodes (about five times the text of a GPX of trkpts) are held with
// the text, so the cap bounds the whole.  A parse over it gets no memory (pugixml's
// status_out_of_memory) and says so.  The functions are pugixml's, set once for the process;
// a thread with no budget (none is parsing) allocates as malloc does.
struct ParseBudget {
  std::size_t left;
  bool over = false;
};
thread_local ParseBudget* t_budget = nullptr;

void* budget_allocate(std::size_t n) {
  if (ParseBudget* b = t_budget) {
    if (n > b->left) {
      b->over = true;
      return nullptr;
    }
    b->left -= n;
  }
  return std::malloc(n);
}

void budget_deallocate(void* p) { std::free(p); }

class BudgetScope {
 public:
  explicit BudgetScope(ParseBudget* b) {
    static std::once_flag once;
    std::call_once(once, [] { pugi::set_memory_management_functions(budget_allocate, budget_deallocate); });
    t_budget = b;
  }
  ~BudgetScope() { t_budget = nullptr; }
  BudgetScope(const BudgetScope&) = delete;
  BudgetScope& operator=(const BudgetScope&) = delete;
};

// Whether any of a <trkseg>'s points has a <time>.
bool timed(const pugi::xml_node& seg) {
  for (const pugi::xml_node pt : seg.children())
    if (local(pt) == "trkpt")
      for (const pugi::xml_node c : pt.children())
        if (local(c) == "time") return true;
  return false;
}

}  // namespace

void read_gpx(LineSource& in, const Options&, Rules& rules, Summary& sum) {
  const std::string text = in.rest();
  const std::uintmax_t cap = in.max_bytes();
  ParseBudget budget{cap > text.size() ? static_cast<std::size_t>(std::min<std::uintmax_t>(cap - text.size(), SIZE_MAX))
                                       : std::size_t{0}};
  pugi::xml_document doc;
  pugi::xml_parse_result res;
  {
    const BudgetScope scope(&budget);
    res = doc.load_buffer(text.data(), text.size());
  }
  Lines lines(text);
  sum.lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) +
              (text.empty() || text.back() == '\n' ? 0 : 1);
  if (res.status == pugi::status_out_of_memory) {
    if (!budget.over) throw std::bad_alloc();  // the machine's memory, not the cap (track.cpp says which file)
    rules.fail(0, fmt::format("its parse would hold more than the track's cap of {:g} MiB: {:.3g} MiB of text and its "
                              "XML nodes, for a GPX about five times the text{}",
                              static_cast<double>(cap) / (1 << 20), static_cast<double>(text.size()) / (1 << 20),
                              in.cap_setting().empty() ? std::string() : " (" + in.cap_setting() + " raises the cap)"));
  }
  if (!res) rules.fail(lines.at(res.offset), fmt::format("not well-formed XML: {}", res.description()));
  const pugi::xml_node root = doc.document_element();
  if (local(root) != "gpx")
    rules.fail(lines.at(root.offset_debug()), fmt::format("the root element is <{}>, not <gpx>", shown(root.name())));
  rules.set_clock([](double t) { return iso_utc(t); });
  PositionIntervals iv(rules, sum);
  IsoTimes iso_times;
  for (const pugi::xml_node trk : root.children()) {
    if (local(trk) == "rte" || local(trk) == "wpt")
      ++sum.skipped[fmt::format("<{}> (planned, not recorded)", local(trk))];
    if (local(trk) != "trk") continue;
    for (const pugi::xml_node seg : trk.children()) {
      if (local(seg) != "trkseg") continue;
      if (!timed(seg)) {  // a segment without times (drawn, or exported as a route): no velocities in it
        ++sum.skipped["<trkseg> without times"];
        continue;
      }
      iv.segment();
      for (const pugi::xml_node pt : seg.children()) {
        if (local(pt) != "trkpt") continue;
        const std::size_t line = lines.at(pt.offset_debug());
        const auto lat = decimal(pt.attribute("lat").value()), lon = decimal(pt.attribute("lon").value());
        if (!lat || !lon || std::abs(*lat) > 90 || std::abs(*lon) > 180)
          rules.fail(line, fmt::format("<trkpt> needs lat in [-90, 90] and lon in [-180, 180] (degrees): lat='{}' "
                                       "lon='{}'",
                                       shown(pt.attribute("lat").value()), shown(pt.attribute("lon").value())));
        pugi::xml_node time;
        for (const pugi::xml_node c : pt.children())
          if (local(c) == "time") time = c;
        if (!time)
          rules.fail(line,
                     "<trkpt> has no <time>, though other points of its <trkseg> have (a velocity needs the times "
                     "of the positions)");
        const auto t = iso_times.at(time.text().get());
        if (!t) rules.fail(line, fmt::format("<time>{}</time> is not an ISO 8601 time", shown(time.text().get())));
        iv.point(*lat, *lon, *t, line);
      }
    }
  }
  const std::size_t points = iv.points();
  if (iv.first_sample()) sum.clock_start = iso_utc(*iv.first_sample());
  if (points < 3) {
    // Routes and waypoints are planned positions, not recorded ones: said when they are all there is.
    std::size_t planned = 0;
    for (const pugi::xml_node n : root.children())
      if (local(n) == "wpt") {
        ++planned;
      } else if (local(n) == "rte") {
        for (const pugi::xml_node p : n.children()) planned += local(p) == "rtept";
      }
    rules.fail(
        0, fmt::format("{} <trkpt> with a time; a track of velocities needs at least three (two intervals){}", points,
                       planned ? fmt::format("; its {} <rtept> and <wpt> are not read (a route's and "
                                             "waypoints' positions are planned, not recorded)",
                                             planned)
                               : std::string()));
  }
  rules.set_clock({});
}

}  // namespace gyro::tracks::detail
