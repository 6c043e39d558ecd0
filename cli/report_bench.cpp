#include "report_bench.hpp"

#include "args.hpp"
#include "output.hpp"
#include "plot.hpp"

#include "gyrobench/verification/json_reader.hpp"
#include "gyrobench/verification/text.hpp"
#include "gyrobench/verification/work_precision.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace gyro::cli {

namespace fs = std::filesystem;

namespace {

double to_us(double t, const std::string& unit) {
  if (unit == "ns") return t * 1e-3;
  if (unit == "us") return t;
  if (unit == "ms") return t * 1e3;
  if (unit == "s") return t * 1e6;
  throw UsageError("benchmark file: unknown time unit '" + printable(unit) + "'");
}

// The parts of a benchmark name become file names, figure labels and table cells: only the
// characters gyrobench's own ids and rungs use ("rtol=1e-04", "dt=0.1", "cvode_bdf").
bool plain_name(const std::string& s) {
  if (s.empty() || !std::isalnum(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '=' && c != '+' && c != '-') return false;
  return s.size() <= 64;
}

// wp/<case>/<solver>/<rung> → its three parts; false for another benchmark.  UsageError for a
// wp/ name whose parts are not plain names.
bool split_name(const std::string& run_name, std::string& c, std::string& s, std::string& r, const std::string& file) {
  if (run_name.rfind("wp/", 0) != 0) return false;
  const std::size_t a = 3, b = run_name.find('/', a), e = b == std::string::npos ? b : run_name.find('/', b + 1);
  if (e == std::string::npos) return false;
  c = run_name.substr(a, b - a);
  s = run_name.substr(b + 1, e - b - 1);
  r = run_name.substr(e + 1);
  if (!plain_name(c) || !plain_name(s) || !plain_name(r))
    throw UsageError("benchmark file " + file + ": the benchmark '" + printable(run_name) +
                     "' has a case, solver or rung that is not a plain name (letters, digits, _ . = + -)");
  return true;
}

// The cheapest rung (least median CPU time) of `solver` on `case_id` reaching `target`.
const BenchPoint* cheapest(const std::vector<const BenchPoint*>& pts, double target) {
  const BenchPoint* best = nullptr;
  for (const BenchPoint* p : pts)
    if (p->rel_error <= target && (!best || p->cpu_us < best->cpu_us)) best = p;
  return best;
}

std::string us(double t) { return t >= 1e4 ? format("%.0f", t) : format("%.3g", t); }

// By the registry, not by name: the peer library of the comparison, and the exact solvers
// (left out of "stepping"); a solver this build does not have is neither.
bool is_cvode(const std::string& s) {
  const SolverInfo* i = find_solver(s);
  return i && i->family == "SUNDIALS CVODE";
}
bool is_exact(const std::string& s) {
  const SolverInfo* i = find_solver(s);
  return i && i->kind == SolverKind::exact;
}

}  // namespace

BenchData read_bench(const fs::path& file) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw UsageError("--bench " + file.string() + " is a folder; give the benchmark JSON file");
  std::ifstream in(file);
  if (!in) throw UsageError("cannot read benchmark file " + file.string());
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw UsageError("cannot read benchmark file " + file.string());
  return parse_bench(ss.str(), file.string());
}

BenchData parse_bench(const std::string& text, const std::string& file) {
  JsonValue doc;
  try {
    doc = parse_json(text);
  } catch (const JsonError& e) {
    throw UsageError("benchmark file " + file + " is not JSON: " + e.what());
  }
  const JsonValue* benches = doc.find("benchmarks");
  const JsonValue* ctx = doc.find("context");
  if (!benches || benches->type != JsonValue::Type::array || !ctx)
    throw UsageError("benchmark file " + file + " is not Google Benchmark's JSON (--benchmark_out)");
  BenchData b;
  b.source = file;
  // The context goes into the page as text: escaped control characters become spaces.
  auto clean = [](std::string t) {
    for (char& c : t)
      if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    return t;
  };
  for (const auto& [k, v] : ctx->object)
    if (v.type == JsonValue::Type::string) b.context.emplace_back(clean(k), clean(v.string));
    else if (v.type == JsonValue::Type::number) b.context.emplace_back(clean(k), format("%g", v.number));

  // Per run: Google Benchmark's median and CV aggregates when it computed them, else the median
  // and CV of the individual repetitions (a file written without --benchmark_report_aggregates_only
  // has both; one written without repetitions has a single run).
  struct Runs {
    BenchPoint p;
    std::optional<double> median, cv;
    std::vector<double> times;
  };
  std::map<std::string, Runs> by_run;
  for (const JsonValue& e : benches->array) {
    BenchPoint p;
    const std::string run = e.str("run_name", e.str("name"));
    if (!split_name(run, p.case_id, p.solver, p.rung, file)) continue;
    if (e.find("error_occurred")) continue;  // skipped: the solver does not apply
    const std::string type = e.str("run_type", "iteration"), agg = e.str("aggregate_name");
    const double raw = e.num("cpu_time", NAN);
    // The times used (a repetition, or the median) are finite and positive; the other
    // aggregates (stddev 0, CV NaN with one repetition) are not times.
    if ((type != "aggregate" || agg == "median") && !(std::isfinite(raw) && raw > 0))
      throw UsageError("benchmark file " + file + ": " + printable(run) + " has cpu_time " + format("%g", raw) +
                       ", not a positive finite time");
    const double t = to_us(raw, e.str("time_unit", "ns"));
    Runs& r = by_run[run];
    if (type == "aggregate") {
      // The CV aggregate is a ratio, written with the time unit but not scaled by it.
      if (agg == "cv") r.cv = e.num("cpu_time", 0);
      if (agg == "median") r.median = t;
      if (agg != "median") continue;
    } else {
      r.times.push_back(t);
    }
    p.knob = e.num("parameter", 0);
    if (!std::isfinite(p.knob)) throw UsageError("benchmark file " + file + ": " + printable(run) + " has a non-finite parameter");
    p.rel_error = e.num("rel_error", NAN);
    p.rhs_evals = e.num("rhs_evals", 0);
    p.steps = e.num("steps_accepted", 0);
    p.rejected = e.num("steps_rejected", 0);
    // A count: whole and in range before it becomes an int (1e22 was undefined behaviour,
    // found by fuzz_bench).
    const double reps = e.num("repetitions", 1);
    if (!(reps >= 1 && reps <= 1e6 && reps == std::floor(reps)))
      throw UsageError("benchmark file " + file + ": " + printable(run) + " has repetitions " + format("%g", reps) +
                       ", not a whole number from 1 to 1e6");
    p.repetitions = static_cast<int>(reps);
    r.p = p;
  }
  for (auto& [run, r] : by_run) {
    BenchPoint p = r.p;
    if (r.median) {
      p.cpu_us = *r.median;
      p.cv = r.cv.value_or(0);
    } else if (!r.times.empty()) {
      std::vector<double> t = r.times;
      std::sort(t.begin(), t.end());
      const std::size_t n = t.size();
      p.cpu_us = n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
      double mean = 0, var = 0;
      for (double x : t) mean += x / n;
      for (double x : t) var += (x - mean) * (x - mean) / (n > 1 ? n - 1 : 1);
      p.cv = mean > 0 ? std::sqrt(var) / mean : 0;
      p.repetitions = static_cast<int>(n);
    }
    if (!p.case_id.empty() && std::isfinite(p.rel_error) && p.cpu_us > 0) b.points.push_back(p);
  }
  if (b.points.empty())
    throw UsageError("benchmark file " + file + " holds no wp/ benchmark (run gyro_benchmarks with --benchmark_filter='^wp/')");
  return b;
}

void add_bench_section(Doc& d, const BenchData& b, const fs::path& dir, const std::vector<std::string>& lti_cases) {
  // case → solver → points
  std::map<std::string, std::map<std::string, std::vector<const BenchPoint*>>> by;
  std::vector<std::string> case_order;
  for (const auto& p : b.points) {
    if (!by.count(p.case_id)) case_order.push_back(p.case_id);
    by[p.case_id][p.solver].push_back(&p);
  }
  int reps = 0;
  double worst_cv = 0;
  for (const auto& p : b.points) {
    reps = std::max(reps, p.repetitions);
    worst_cv = std::max(worst_cv, p.cv);
  }

  d.h(2, "Work against time (benchmarks)");
  std::string ctx;
  for (const auto& [k, v] : b.context)
    if (k == "date" || k == "host_name" || k == "num_cpus" || k == "library_build_type" || k.rfind("gyro_", 0) == 0)
      ctx += k + " = " + v + "; ";
  d.p("From Google Benchmark (benchmarks/bench_solve.cpp, the wp/ benchmarks): every case of the work–precision study "
      "× every solver × every rung of its ladder (adaptive rtol 1e-4..1e-12 with atol = rtol × state scale; fixed step "
      "the order-check dt ladder; expm one rung), timed per solve. Time = median CPU time over " + std::to_string(reps) +
      " repetition(s) (largest coefficient of variation " + format("%.0f%%", 100 * worst_cv) +
      "); error = relative l-infinity error at 11 output times (n_out = 10: the tolerance, not the output grid, sets the steps; r2-nutation: against expm on the full "
      "equations). Timings are of one run on a shared machine: compare ratios within this page, not across runs. "
      "Source: " + b.source + "; context: " + ctx + "data in work_time.csv.");

  // ---- CSV of every point --------------------------------------------------------------------
  {
    std::ostringstream o;
    o << "case,solver,rung,knob,rel_error,cpu_us_median,cv,repetitions,rhs_evals,steps,rejected\n";
    for (const auto& c : case_order)
      for (const auto& [s, pts] : by[c])
        for (const BenchPoint* p : pts)
          o << c << ',' << s << ',' << p->rung << ',' << format("%.6e", p->knob) << ',' << format("%.6e", p->rel_error)
            << ',' << format("%.6g", p->cpu_us) << ',' << format("%.4f", p->cv) << ',' << p->repetitions << ','
            << format("%.0f", p->rhs_evals) << ',' << format("%.0f", p->steps) << ',' << format("%.0f", p->rejected) << '\n';
    write_output_file((dir / "work_time.csv").string(), o.str());
  }

  // ---- time to accuracy --------------------------------------------------------------------
  std::ostringstream tcsv;
  tcsv << "case,target,solver,rung,rel_error,cpu_us_median,rhs_evals,ratio_to_fastest\n";
  std::vector<std::vector<std::string>> winners;
  std::vector<std::vector<std::string>> cvode_rows;
  for (const auto& c : case_order) {
    for (double target : kAccuracyTargets) {
      std::vector<std::pair<double, const BenchPoint*>> reach;  // (time, point) per solver
      const BenchPoint* by_rhs = nullptr;
      for (const auto& [s, pts] : by[c]) {
        if (const BenchPoint* p = cheapest(pts, target)) reach.emplace_back(p->cpu_us, p);
        for (const BenchPoint* p : pts)
          if (p->rel_error <= target && p->rhs_evals > 0 && (!by_rhs || p->rhs_evals < by_rhs->rhs_evals)) by_rhs = p;
      }
      std::sort(reach.begin(), reach.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for (const auto& [t, p] : reach)
        tcsv << c << ',' << format("%.0e", target) << ',' << p->solver << ',' << p->rung << ','
             << format("%.3e", p->rel_error) << ',' << format("%.6g", t) << ',' << format("%.0f", p->rhs_evals) << ','
             << format("%.3f", t / reach.front().first) << '\n';
      std::string order;
      for (std::size_t i = 0; i < reach.size() && i < 4; ++i)
        order += (i ? ", " : "") + reach[i].second->solver + " " + us(reach[i].first) + " µs";
      if (reach.size() > 4) order += ", …";
      std::string missing;
      for (const auto& [s, pts] : by[c])
        if (!cheapest(pts, target)) missing += (missing.empty() ? "" : ", ") + s;
      winners.push_back({c, format("%.0e", target), reach.empty() ? "—" : reach.front().second->solver,
                         reach.empty() ? "" : reach.front().second->rung, order,
                         by_rhs ? by_rhs->solver + " (" + format("%.0f", by_rhs->rhs_evals) + ")" : "—",
                         missing.empty() ? "" : missing});
      if (std::find(lti_cases.begin(), lti_cases.end(), c) != lti_cases.end()) {
        // reach is sorted by time: the first of each kind is the fastest of that kind.
        const BenchPoint *ours = nullptr, *stepper = nullptr, *cv = nullptr;
        for (const auto& [t, p] : reach) {
          if (is_cvode(p->solver) && !cv) cv = p;
          if (!is_cvode(p->solver) && !ours) ours = p;
          if (!is_cvode(p->solver) && !is_exact(p->solver) && !stepper) stepper = p;
        }
        auto cell = [](const BenchPoint* p) { return p ? p->solver + " (" + p->rung + ") " + us(p->cpu_us) + " µs" : std::string("not reached"); };
        auto ratio = [&](const BenchPoint* p) { return p && cv ? format("%.1f", cv->cpu_us / p->cpu_us) : std::string("—"); };
        cvode_rows.push_back({c, format("%.0e", target), cell(ours), cell(stepper), cell(cv), ratio(ours), ratio(stepper)});
      }
    }
  }
  {
    write_output_file((dir / "time_to_accuracy.csv").string(), tcsv.str());
  }
  d.h(3, "Time to accuracy");
  d.p("For each target error, each solver's cheapest rung that reaches it (least median CPU time); the fastest four "
      "in order, the fewest RHS evaluations (expm needs none and is left out of that column), and the solvers whose "
      "ladder never reaches the target. All rows per solver in time_to_accuracy.csv.");
  d.table({"case", "target", "fastest", "its rung", "fastest four (median CPU time per solve)", "fewest RHS evals",
           "not reached by"},
          winners);
  // Σ time / Σ accepted steps per solver over the LTI cases: what one step costs.
  std::string per_step;
  {
    std::map<std::string, std::pair<double, double>> sums;
    for (const auto& p : b.points)
      if (p.steps > 0 && std::find(lti_cases.begin(), lti_cases.end(), p.case_id) != lti_cases.end()) {
        sums[p.solver].first += p.cpu_us;
        sums[p.solver].second += p.steps;
      }
    for (const auto& [solver, ts] : sums)
      per_step += (per_step.empty() ? "" : ", ") + solver + " " + format("%.2f", ts.first / ts.second) + " µs";
  }
  if (!cvode_rows.empty()) {
    d.h(3, "gyrobench against CVODE on the LTI cases");
    d.p("The cases the exact propagator solves: the fastest gyrobench solver, and the fastest of its stepping "
        "solvers (expm left out), against the faster of cvode_adams and cvode_bdf, each at its cheapest rung reaching "
        "the target (ratio = CVODE time / gyrobench time; the target for the best solver is >= 10). CPU time "
        "per accepted step over all rungs of these cases: " + per_step + ".");
    d.table({"case", "target", "fastest gyrobench solver", "fastest stepping solver", "fastest CVODE",
             "ratio (best)", "ratio (stepping)"},
            cvode_rows);
  }

  // ---- figures -------------------------------------------------------------------------------
  d.h(3, "Error against time");
  for (const auto& c : case_order) {
    Figure f{"work-time", c + ": error against CPU time per solve", "median CPU time per solve [us]", "rel linf error",
             true, true, {}};
    for (const auto& [s, pts] : by[c]) {
      Series se;
      se.label = s;
      se.points = true;
      // In ladder order (loosest rtol or largest dt first), so the line follows the ladder.
      std::vector<const BenchPoint*> sorted = pts;
      std::sort(sorted.begin(), sorted.end(), [](auto* x, auto* y) { return x->knob > y->knob; });
      for (const BenchPoint* p : sorted) {
        se.x.push_back(p->cpu_us);
        se.y.push_back(std::max(p->rel_error, 1e-17));  // exact zeros drawn below double rounding
      }
      f.series.push_back(std::move(se));
    }
    const std::string stem = c + "-work-time";
    render(f, dir / "figures", stem);
    d.image("figures/" + stem + ".png", c + ": relative error against median CPU time per solve, every solver over "
                                         "its ladder, points in ladder order (lower left is better).");
  }
}

}  // namespace gyro::cli
