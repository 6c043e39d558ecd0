// Google Benchmark's --benchmark_out JSON, read into the results schema (BenchDocument).
//
// Google Benchmark writes undefined statistics as bare NaN, -nan or Infinity, which is not JSON;
// outside strings those words are read as null (a non-finite number), then judged by field: a
// time must be finite and positive, a rung whose error is not finite is left out (its solve did
// not reach an error), a CV that is not finite is 0 (one repetition has no spread).
#include "gyrobench/results/json.hpp"

#include "read_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace gyro {

namespace {

using json = nlohmann::ordered_json;

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The text with every bare NaN / nan / -nan / Infinity / -Infinity / inf / -inf outside strings
// replaced by null.  Strings are copied as they are (escapes included); nlohmann validates them.
std::string bare_non_finite_to_null(std::string_view t) {
  static const std::string_view words[] = {"-Infinity", "Infinity", "-nan", "-NaN", "NaN", "nan", "-inf", "inf"};
  std::string out;
  out.reserve(t.size());
  bool in_string = false;
  for (std::size_t i = 0; i < t.size();) {
    const char c = t[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < t.size())
        out += t[++i];
      else if (c == '"')
        in_string = false;
      ++i;
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += c;
      ++i;
      continue;
    }
    bool replaced = false;
    if (i == 0 || !word_char(t[i - 1]))
      for (std::string_view w : words)
        if (t.substr(i, w.size()) == w && (i + w.size() == t.size() || !word_char(t[i + w.size()]))) {
          // An infinity becomes the string "Infinity" (num reads it back), so a message can say
          // "inf", not "nan"; a NaN becomes null.
          const bool infinite = w.find("nf") != std::string_view::npos;
          out += !infinite ? "null" : (w[0] == '-' ? "\"-Infinity\"" : "\"Infinity\"");
          i += w.size();
          replaced = true;
          break;
        }
    if (!replaced) out += t[i++];
  }
  return out;
}

// A member as a string or number, `fallback` when absent; null (a bare NaN) is NaN, the string
// "Infinity" (a bare one) infinite.
std::string str(const json& e, const char* key, std::string fallback = {}) {
  const auto it = e.find(key);
  return it != e.end() && it->is_string() ? it->get<std::string>() : fallback;
}
double num(const json& e, const char* key, double fallback) {
  const auto it = e.find(key);
  if (it == e.end()) return fallback;
  if (it->is_null()) return NAN;
  if (it->is_string() && (*it == "Infinity" || *it == "-Infinity")) return *it == "Infinity" ? INFINITY : -INFINITY;
  return it->is_number() ? it->get<double>() : fallback;
}

// `s` for a one-line message: printable ASCII kept, other bytes as \xNN, at most 200 characters.
std::string printable(std::string_view s) {
  std::string o;
  for (char c : s.substr(0, 200)) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      o += c;
    } else {
      static const char hex[] = "0123456789abcdef";
      o += "\\x";
      o += hex[u >> 4];
      o += hex[u & 15];
    }
  }
  return s.size() > 200 ? o + "..." : o;
}

std::string number_text(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

double to_us(double t, const std::string& unit, const std::string& name) {
  if (unit == "ns") return t * 1e-3;
  if (unit == "us") return t;
  if (unit == "ms") return t * 1e3;
  if (unit == "s") return t * 1e6;
  throw ResultsError(name + ": unknown time unit '" + printable(unit) + "'");
}

// The parts of a benchmark name become file names, figure labels and table cells: only the
// characters gyrobench's own ids and rungs use ("rtol=1e-04", "dt=0.1", "cvode_bdf").
bool plain_name(const std::string& s) {
  if (s.empty() || !std::isalnum(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '=' && c != '+' && c != '-')
      return false;
  return s.size() <= 64;
}

// wp/<case>/<solver>/<rung> → its three parts; false for another benchmark.  A wp/ name whose
// parts are not plain names is an error.
bool split_name(const std::string& run_name, BenchRow& r, const std::string& name) {
  if (run_name.rfind("wp/", 0) != 0) return false;
  const std::size_t a = 3, b = run_name.find('/', a), e = b == std::string::npos ? b : run_name.find('/', b + 1);
  if (e == std::string::npos) return false;
  r.case_id = run_name.substr(a, b - a);
  r.solver = run_name.substr(b + 1, e - b - 1);
  r.rung = run_name.substr(e + 1);
  if (!plain_name(r.case_id) || !plain_name(r.solver) || !plain_name(r.rung))
    throw ResultsError(name + ": the benchmark '" + printable(run_name) +
                       "' has a case, solver or rung that is not a plain name (letters, digits, _ . = + -)");
  return true;
}

// A counter Google Benchmark stores as a double: whole and in range before it becomes a long
// (a huge value was undefined behaviour in the conversion, found by fuzz_bench).
// A counter gyro_benchmarks writes on every wp/ run must be there: a run without it is not
// gyrobench's (or was written under another vocabulary: "steps" for steps_accepted, say).
long count(const json& e, const char* key, double lo, double hi, const std::string& name, const std::string& run) {
  if (!e.contains(key))
    throw ResultsError(name + ": " + printable(run) + " has no counter '" + key +
                       "' (gyro_benchmarks writes it on every wp/ run)");
  const double x = num(e, key, lo);
  if (!(x >= lo && x <= hi && x == std::floor(x)))
    throw ResultsError(name + ": " + printable(run) + " has " + key + " " + number_text(x) +
                       ", not a whole number from " + number_text(lo) + " to " + number_text(hi));
  return static_cast<long>(x);
}

// The context goes into the page as text: control characters become spaces.
std::string clean(std::string t) {
  for (char& c : t)
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  return t;
}

std::vector<std::pair<std::string, std::string>> context_of(const json& doc) {
  std::vector<std::pair<std::string, std::string>> context;
  for (const auto& [k, v] : doc["context"].items())
    if (v.is_string())
      context.emplace_back(clean(k), clean(v.get<std::string>()));
    else if (v.is_number())
      context.emplace_back(clean(k), number_text(v.get<double>()));
  return context;
}

// Per run: Google Benchmark's median and CV aggregates when it computed them, else the median
// and CV of the individual repetitions (a file written without --benchmark_report_aggregates_only
// has both; one written without repetitions has a single run).
struct Runs {
  BenchRow row;
  bool have_row = false;
  std::optional<double> median, cv;
  std::vector<double> times;
};

// A run's counters: the rung (parameter), the error it reached and the work of one solve.
void read_counters(const json& e, BenchRow& p, const std::string& name, const std::string& run) {
  if (!e.contains("parameter") || !e.contains("rel_error"))
    throw ResultsError(name + ": " + printable(run) +
                       " has no counter 'parameter' or 'rel_error' (gyro_benchmarks writes both on every wp/ run)");
  p.parameter = num(e, "parameter", 0);
  if (!std::isfinite(p.parameter)) throw ResultsError(name + ": " + printable(run) + " has a non-finite parameter");
  p.rel_error = num(e, "rel_error", NAN);
  if (p.rel_error < 0)  // NaN (a failed solve's) is kept out of the tables below, not refused
    throw ResultsError(name + ": " + printable(run) + " has rel_error " + nlohmann::json(p.rel_error).dump() +
                       "; a relative error is >= 0 (or NaN for a failed solve)");
  p.counters.rhs_evals = count(e, "rhs_evals", 0, 1e15, name, run);
  p.counters.jacobian_evals = count(e, "jacobian_evals", 0, 1e15, name, run);
  p.counters.steps_accepted = count(e, "steps_accepted", 0, 1e15, name, run);
  p.counters.steps_rejected = count(e, "steps_rejected", 0, 1e15, name, run);
  p.counters.matrix_exponentials = count(e, "matrix_exponentials", 0, 1e15, name, run);
  p.repetitions = e.contains("repetitions") ? count(e, "repetitions", 1, 1e6, name, run) : 1;
}

// The runs timed against a limit, by run: the row, whether it is the median aggregate, and the
// min and max aggregates' ratio_to_limit where the run has them.
struct LimitRuns {
  std::map<std::string, std::pair<LimitRow, bool>> rows;
  std::map<std::string, std::pair<std::optional<double>, std::optional<double>>> range;
};

// A run timed against its limit (counters limit_us and ratio_to_limit): its median aggregate, or
// its first repetition when there are no aggregates; its min and max aggregates give the ratio's
// range.  The name without Google Benchmark's suffixes ("/iterations:30/manual_time").
void read_limit(const json& e, const std::string& run, LimitRuns& limits, const std::string& name) {
  const std::string type = str(e, "run_type", "iteration"), agg = str(e, "aggregate_name");
  const bool median = type == "aggregate";
  if (median && (agg == "min" || agg == "max")) {
    const double v = num(e, "ratio_to_limit", NAN);
    if (!(std::isfinite(v) && v > 0))
      throw ResultsError(name + ": " + printable(run) + " has a " + agg + " ratio_to_limit that is not positive");
    (agg == "min" ? limits.range[run].first : limits.range[run].second) = v;
    return;
  }
  if (median && agg != "median") return;
  LimitRow r;
  r.name = run.substr(0, run.find("/iterations:"));
  if (r.name.empty() || r.name.size() > 80 ||
      r.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_/.=+-") !=
          std::string::npos)
    throw ResultsError(name + ": the benchmark '" + printable(run) + "' has a name that is not plain");
  const double t = num(e, "real_time", NAN);  // the solve's own time (manual time)
  r.limit_us = num(e, "limit_us", NAN);
  r.ratio = num(e, "ratio_to_limit", NAN);
  if (!(std::isfinite(t) && t > 0 && std::isfinite(r.limit_us) && r.limit_us > 0 && std::isfinite(r.ratio) &&
        r.ratio > 0))
    throw ResultsError(name + ": " + printable(run) + " has a time, limit_us or ratio_to_limit that is not positive");
  r.cpu_time_us = to_us(t, str(e, "time_unit", "ns"), name);
  if (median && e.contains("repetitions")) r.repetitions = static_cast<int>(count(e, "repetitions", 1, 1e6, name, run));
  auto it = limits.rows.find(run);
  if (it == limits.rows.end() || (median && !it->second.second)) limits.rows[run] = {r, median};
}

// One entry of "benchmarks" into its run: a repetition's time, or the median or CV aggregate.
void read_entry(const json& e, std::map<std::string, Runs>& by_run, LimitRuns& limits, const std::string& name) {
  BenchRow p;
  const std::string run = str(e, "run_name", str(e, "name"));
  if (!split_name(run, p, name)) {
    if (e.contains("ratio_to_limit") && !e.contains("error_occurred")) read_limit(e, run, limits, name);
    return;
  }
  if (e.contains("error_occurred")) return;  // skipped: the solver does not apply
  const std::string type = str(e, "run_type", "iteration"), agg = str(e, "aggregate_name");
  const double raw = num(e, "cpu_time", NAN);
  // The times used (a repetition, or the median) are finite and positive; the other
  // aggregates (stddev 0, CV NaN with one repetition) are not times.
  if ((type != "aggregate" || agg == "median") && !(std::isfinite(raw) && raw > 0))
    throw ResultsError(name + ": " + printable(run) + " has cpu_time " + number_text(raw) +
                       ", not a positive finite time");
  Runs& r = by_run[run];
  if (type == "aggregate") {
    // The CV aggregate is a ratio, written with the time unit but not scaled by it.
    if (agg == "cv") r.cv = num(e, "cpu_time", 0);
    if (agg != "median") return;
    r.median = to_us(raw, str(e, "time_unit", "ns"), name);
  } else {
    r.times.push_back(to_us(raw, str(e, "time_unit", "ns"), name));
  }
  read_counters(e, p, name, run);
  r.row = p;
  r.have_row = true;
}

// A run's row: its median time and CV, from the aggregates or from the repetitions.
BenchRow row_of(const Runs& r) {
  BenchRow p = r.row;
  if (r.median) {
    p.cpu_time_us = *r.median;
    p.cv = r.cv && std::isfinite(*r.cv) ? *r.cv : 0;
  } else if (!r.times.empty()) {
    std::vector<double> t = r.times;
    std::sort(t.begin(), t.end());
    const std::size_t n = t.size();
    p.cpu_time_us = n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
    double mean = 0, var = 0;
    for (double x : t) mean += x / static_cast<double>(n);
    for (double x : t) var += (x - mean) * (x - mean) / static_cast<double>(n > 1 ? n - 1 : 1);
    p.cv = mean > 0 ? std::sqrt(var) / mean : 0;
    p.repetitions = static_cast<long>(n);
  }
  return p;
}

}  // namespace

BenchDocument parse_google_benchmark(std::string_view text, const std::string& name) {
  json doc;
  try {
    doc = json::parse(bare_non_finite_to_null(text));
  } catch (const json::exception& e) {
    throw ResultsError(name + " is not JSON: " + untagged(e));
  }
  const auto benches = doc.is_object() ? doc.find("benchmarks") : doc.end();
  if (!doc.is_object() || benches == doc.end() || !benches->is_array() || !doc.contains("context") ||
      !doc["context"].is_object())
    throw ResultsError(name + " is not Google Benchmark's JSON (--benchmark_out)");
  BenchDocument b;
  b.source = name;
  b.context = context_of(doc);
  std::map<std::string, Runs> by_run;
  LimitRuns limits;
  for (const json& e : *benches)
    if (e.is_object()) read_entry(e, by_run, limits, name);
  for (auto& [run, l] : limits.rows) {
    LimitRow& r = l.first;
    if (auto it = limits.range.find(run); it != limits.range.end() && l.second && r.repetitions > 1) {
      r.ratio_min = it->second.first;
      r.ratio_max = it->second.second;
      if (r.ratio_min && r.ratio_max && !(*r.ratio_min <= r.ratio && r.ratio <= *r.ratio_max))
        throw ResultsError(name + ": " + printable(run) + " has a median ratio_to_limit outside its min and max");
    }
    b.limits.push_back(std::move(r));
  }
  for (const auto& [run, r] : by_run) {
    if (!r.have_row) continue;
    BenchRow p = row_of(r);
    if (std::isfinite(p.rel_error) && p.cpu_time_us > 0) b.rows.push_back(std::move(p));
  }
  if (b.rows.empty())
    throw ResultsError(name + " holds no wp/ benchmark (run gyro_benchmarks with --benchmark_filter='^wp/')");
  return b;
}

BenchDocument read_google_benchmark(const std::string& path) {
  return parse_google_benchmark(read_results_file(path), path);
}

}  // namespace gyro
