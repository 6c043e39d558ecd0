#include "bench_section.hpp"

#include "gyrobench/results/json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace gyro::report {

const BenchRow* cheapest(const std::vector<const BenchRow*>& rows, double target) {
  const BenchRow* best = nullptr;
  for (const BenchRow* p : rows)
    if (p->rel_error <= target && (!best || p->cpu_time_us < best->cpu_time_us)) best = p;
  return best;
}

namespace {

std::string us(double t) { return t >= 1e4 ? fmt::format("{:.0f}", t) : fmt::format("{:.3g}", t); }
std::string count(long n) { return std::to_string(n); }

// The benchmark rows by case and solver, in the order of the document.
struct Rows {
  std::map<std::string, std::map<std::string, std::vector<const BenchRow*>>> by;  // case → solver → points
  std::vector<std::string> case_order;
};

Rows rows_of(const BenchDocument& b) {
  Rows r;
  for (const auto& p : b.rows) {
    if (!r.by.count(p.case_id)) r.case_order.push_back(p.case_id);
    r.by[p.case_id][p.solver].push_back(&p);
  }
  return r;
}

void intro(Doc& d, const BenchDocument& b) {
  long reps = 0;
  double worst_cv = 0;
  for (const auto& p : b.rows) {
    reps = std::max(reps, p.repetitions);
    worst_cv = std::max(worst_cv, p.cv);
  }
  d.h(2, "Work against time (benchmarks)");
  std::string ctx;
  for (const auto& [k, v] : b.context)
    if (k == "date" || k == "host_name" || k == "num_cpus" || k == "library_build_type" || k.rfind("gyro_", 0) == 0)
      ctx += k + " = " + v + "; ";
  d.p("From Google Benchmark (benchmarks/work_precision_bench.cpp, the wp/ benchmarks): every case of the "
      "work–precision study "
      "× every solver × every rung of its ladder (adaptive rtol 1e-4..1e-12 with atol = rtol × state scale; fixed step "
      "the order-check dt ladder; expm one rung), timed per solve. Time = median CPU time over " +
      std::to_string(reps) + " repetition(s) (largest coefficient of variation " +
      fmt::format("{:.0f}%", 100 * worst_cv) +
      "); error = relative l-infinity error at 11 output times (n_out = 10: the tolerance, not the output grid, sets "
      "the steps; r2-nutation: against expm on the full "
      "equations; the recorded examples zigzag-20-20 and turning-circle at their own output grids, against expm on "
      "the complex form). Timings are of one run on a shared machine: compare ratios within this page, not across "
      "runs. "
      "Source: " +
      b.source + "; context: " + ctx + "data in work_time.csv.");
}

// work_time.csv: every point; benchmarks.json: the rows in the schema.
void point_files(Report& out, const BenchDocument& b, Rows& r) {
  Table t{"work_time",
          "",
          {"case", "solver", "rung", "parameter", "rel_error", "cpu_time_us", "cv", "repetitions", "rhs_evals",
           "steps_accepted", "steps_rejected"},
          {}};
  for (const auto& c : r.case_order)
    for (const auto& [s, pts] : r.by[c])
      for (const BenchRow* p : pts)
        t.rows.push_back({c, s, p->rung, fmt::format("{:.6e}", p->parameter), fmt::format("{:.6e}", p->rel_error),
                          fmt::format("{:.6g}", p->cpu_time_us), fmt::format("{:.4f}", p->cv), count(p->repetitions),
                          count(p->counters.rhs_evals), count(p->counters.steps_accepted),
                          count(p->counters.steps_rejected)});
  out.files.emplace_back("work_time.csv", csv_table(t));
  out.files.emplace_back("benchmarks.json", bench_document_json(b));
}

// The solvers the time-to-accuracy tables compare, by kind.
struct Kinds {
  const std::vector<std::string>& lti_cases;
  const std::set<std::string>& exact;
  const std::set<std::string>& cvode;
  bool have_cvode;  // a build without CVODE has no row of it, and no comparison
  bool is_cvode(const std::string& s) const { return cvode.count(s) > 0; }
  bool is_exact(const std::string& s) const { return exact.count(s) > 0; }
  bool lti(const std::string& c) const { return std::find(lti_cases.begin(), lti_cases.end(), c) != lti_cases.end(); }
};

// One row of the CVODE comparison; `reach` sorted by time, so the first of each kind is the
// fastest of that kind.
std::vector<std::string> cvode_row(const Kinds& k, const std::string& c, double target,
                                   const std::vector<std::pair<double, const BenchRow*>>& reach) {
  const BenchRow *ours = nullptr, *stepper = nullptr, *cv = nullptr;
  for (const auto& [t, p] : reach) {
    if (k.is_cvode(p->solver) && !cv) cv = p;
    if (!k.is_cvode(p->solver) && !ours) ours = p;
    if (!k.is_cvode(p->solver) && !k.is_exact(p->solver) && !stepper) stepper = p;
  }
  auto cell = [](const BenchRow* p) {
    return p ? p->solver + " (" + p->rung + ") " + us(p->cpu_time_us) + " µs" : std::string("not reached");
  };
  auto ratio = [&](const BenchRow* p) {
    return p && cv ? fmt::format("{:.1f}", cv->cpu_time_us / p->cpu_time_us) : std::string("—");
  };
  return {c, fmt::format("{:.0e}", target), cell(ours), cell(stepper), cell(cv), ratio(ours), ratio(stepper)};
}

struct TimeToAccuracy {
  Table csv{"time_to_accuracy",
            "",
            {"case", "target", "solver", "rung", "rel_error", "cpu_time_us", "rhs_evals", "ratio_to_fastest"},
            {}};
  std::vector<std::vector<std::string>> winners, cvode_rows;
};

// For each case and target: each solver's cheapest rung reaching it, the fastest four, the
// fewest RHS evaluations, the solvers that never reach it; and the CVODE comparison.
TimeToAccuracy time_to_accuracy(Rows& r, const Kinds& k) {
  TimeToAccuracy out;
  for (const auto& c : r.case_order) {
    for (double target : kAccuracyTargets) {
      std::vector<std::pair<double, const BenchRow*>> reach;  // (time, point) per solver
      const BenchRow* by_rhs = nullptr;
      for (const auto& [s, pts] : r.by[c]) {
        if (const BenchRow* p = cheapest(pts, target)) reach.emplace_back(p->cpu_time_us, p);
        for (const BenchRow* p : pts)
          if (p->rel_error <= target && p->counters.rhs_evals > 0 &&
              (!by_rhs || p->counters.rhs_evals < by_rhs->counters.rhs_evals))
            by_rhs = p;
      }
      std::sort(reach.begin(), reach.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for (const auto& [t, p] : reach)
        out.csv.rows.push_back({c, fmt::format("{:.0e}", target), p->solver, p->rung,
                                fmt::format("{:.3e}", p->rel_error), fmt::format("{:.6g}", t),
                                count(p->counters.rhs_evals), fmt::format("{:.3f}", t / reach.front().first)});
      std::string order;
      for (std::size_t i = 0; i < reach.size() && i < 4; ++i)
        order += (i ? ", " : "") + reach[i].second->solver + " " + us(reach[i].first) + " µs";
      if (reach.size() > 4) order += ", …";
      std::string missing;
      for (const auto& [s, pts] : r.by[c])
        if (!cheapest(pts, target)) missing += (missing.empty() ? "" : ", ") + s;
      out.winners.push_back({c, fmt::format("{:.0e}", target), reach.empty() ? "—" : reach.front().second->solver,
                             reach.empty() ? "" : reach.front().second->rung, order,
                             by_rhs ? by_rhs->solver + " (" + count(by_rhs->counters.rhs_evals) + ")" : "—",
                             missing.empty() ? "" : missing});
      if (k.have_cvode && k.lti(c)) out.cvode_rows.push_back(cvode_row(k, c, target, reach));
    }
  }
  return out;
}

// Σ time / Σ accepted steps per solver over the LTI cases: what one step costs.
std::string time_per_step(const BenchDocument& b, const Kinds& k) {
  std::string per_step;
  std::map<std::string, std::pair<double, double>> sums;
  for (const auto& p : b.rows)
    if (p.counters.steps_accepted > 0 && k.lti(p.case_id)) {
      sums[p.solver].first += p.cpu_time_us;
      sums[p.solver].second += static_cast<double>(p.counters.steps_accepted);
    }
  for (const auto& [solver, ts] : sums)
    per_step += (per_step.empty() ? "" : ", ") + solver + " " + fmt::format("{:.2f}", ts.first / ts.second) + " µs";
  return per_step;
}

// One figure per case: every solver's error against its time, in ladder order.
void work_time_figures(Report& out, Rows& r) {
  Doc& d = out.doc;
  d.h(3, "Error against time");
  for (const auto& c : r.case_order) {
    Figure f{"work-time",
             c + ": error against CPU time per solve",
             "median CPU time per solve [us]",
             "rel linf error",
             true,
             true,
             {}};
    for (const auto& [s, pts] : r.by[c]) {
      Series se;
      se.label = s;
      se.points = true;
      // In ladder order (loosest rtol or largest dt first), so the line follows the ladder.
      std::vector<const BenchRow*> sorted = pts;
      std::sort(sorted.begin(), sorted.end(), [](auto* x, auto* y) { return x->parameter > y->parameter; });
      for (const BenchRow* p : sorted) {
        se.x.push_back(p->cpu_time_us);
        se.y.push_back(std::max(p->rel_error, 1e-17));  // exact zeros drawn below double rounding
      }
      f.series.push_back(std::move(se));
    }
    const std::string stem = c + "-work-time";
    for (const auto& planned : out.figures)
      if (planned.stem == stem) throw ReportInputError("figure '" + stem + "' is given twice");
    out.figures.push_back({stem, std::move(f)});
    d.image("figures/" + stem + ".png", c + ": relative error against median CPU time per solve, every solver over "
                                            "its ladder, points in ladder order (lower left is better).");
  }
}

}  // namespace

// Per case and target: the exact propagator's time against the cheapest other solver reaching the
// target, the ratio measured in the same run.
void exact_against_cheapest(Doc& d, Rows& r, const Kinds& k) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : r.case_order)
    for (double target : kAccuracyTargets) {
      const BenchRow *exact = nullptr, *other = nullptr;
      for (const auto& [s, pts] : r.by[c]) {
        const BenchRow* p = cheapest(pts, target);
        if (!p) continue;
        const BenchRow*& slot = k.is_exact(s) ? exact : other;
        if (!slot || p->cpu_time_us < slot->cpu_time_us) slot = p;
      }
      if (!exact || !other) continue;
      rows.push_back({c, fmt::format("{:.0e}", target), us(exact->cpu_time_us) + " µs",
                      other->solver + " (" + other->rung + ") " + us(other->cpu_time_us) + " µs",
                      fmt::format("{:.2f}", exact->cpu_time_us / other->cpu_time_us)});
    }
  if (rows.empty()) return;
  d.h(3, "The exact propagator against the cheapest other solver");
  d.p("Each case the exact propagator solves, at each target: its median CPU time per solve against the cheapest "
      "rung of any other solver reaching the target, and their ratio (below 1: expm is the cheaper). The recorded "
      "examples zigzag-20-20 and turning-circle are solved at their own output grids.");
  d.table({"case", "target", "expm", "cheapest other solver", "ratio"}, rows);
}

// The runs timed in pairs against their limit (benchmarks/expm_limit.hpp).
void limit_table(Doc& d, const BenchDocument& b) {
  std::vector<std::vector<std::string>> rows;
  for (const LimitRow& l : b.limits) {
    const std::string range = l.ratio_min && l.ratio_max ? fmt::format("{:.2f}–{:.2f} ({} repetitions)", *l.ratio_min,
                                                                       *l.ratio_max, l.repetitions)
                                                         : std::string("one repetition");
    rows.push_back({l.name, us(l.cpu_time_us), us(l.limit_us), fmt::format("{:.2f}", l.ratio), range});
  }
  d.h(3, "Against the limit");
  d.p("Each benchmark beside its limit, timed in pairs in the same iterations. For the exact propagator "
      "(benchmarks/expm_limit.hpp) the limit is each segment's coefficients built and read as two complex "
      "equations, the closed-form step for every step length the propagator takes on it, and one bare product per "
      "step it takes (to each output and to each segment's end): x ← Φx + c, or, where the segment's inputs ramp or "
      "rotate, x ← Φx + Γz, z ← Ψz (the inputs' generators z carried). It does less than any solve (no time line "
      "walked, nothing looked up per step). BM_expm_solve/N: r3-fixed-base at N outputs; rec/: the recorded "
      "examples as study times them; track/expm: 10⁶ one-second samples; mc/sample: one Monte Carlo sample of "
      "r6-schuler (case built, solved, its error), against its propagation's limit alone. For a sweep "
      "(benchmarks/bench_sweep_command.cpp) the time is the whole command `gyrobench sweep ballistic-grid --points "
      "N` on two threads and the limit half the same command's time on one (both cores, nothing serial): the "
      "ratio is the reciprocal of the parallel efficiency. Each ratio is, in each repetition, the median over its "
      "iterations of the paired ratios; the table gives their median over the repetitions and its range.");
  d.table({"benchmark", "time (µs)", "limit (µs)", "ratio to the limit", "its range"}, rows);
}

void add_bench_section(Report& out, const BenchDocument& b, const std::vector<std::string>& lti_cases,
                       const std::set<std::string>& exact, const std::set<std::string>& cvode) {
  Doc& d = out.doc;
  Kinds k{lti_cases, exact, cvode, false};
  k.have_cvode = std::any_of(b.rows.begin(), b.rows.end(), [&](const BenchRow& r) { return k.is_cvode(r.solver); });
  Rows r = rows_of(b);
  intro(d, b);
  point_files(out, b, r);
  TimeToAccuracy t = time_to_accuracy(r, k);
  out.files.emplace_back("time_to_accuracy.csv", csv_table(t.csv));
  d.h(3, "Time to accuracy");
  d.p("For each target error, each solver's cheapest rung that reaches it (least median CPU time); the fastest four "
      "in order, the fewest RHS evaluations (expm needs none and is left out of that column), and the solvers whose "
      "ladder never reaches the target. All rows per solver in time_to_accuracy.csv.");
  d.table({"case", "target", "fastest", "its rung", "fastest four (median CPU time per solve)", "fewest RHS evals",
           "not reached by"},
          t.winners);
  if (!t.cvode_rows.empty()) {
    d.h(3, "gyrobench against CVODE on the LTI cases");
    d.p("The cases the exact propagator solves: the fastest gyrobench solver, and the fastest of its stepping "
        "solvers (expm left out), against the faster of cvode_adams and cvode_bdf, each at its cheapest rung reaching "
        "the target (ratio = CVODE time / gyrobench time; the target for the best solver is >= 10). CPU time "
        "per accepted step over all rungs of these cases: " +
        time_per_step(b, k) + ".");
    d.table({"case", "target", "fastest gyrobench solver", "fastest stepping solver", "fastest CVODE", "ratio (best)",
             "ratio (stepping)"},
            t.cvode_rows);
  }
  exact_against_cheapest(d, r, k);
  if (!b.limits.empty()) limit_table(d, b);
  work_time_figures(out, r);
}

}  // namespace gyro::report
