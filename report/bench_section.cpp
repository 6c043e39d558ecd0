#include "bench_section.hpp"

#include "gyrobench/results/json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace gyro::report {

namespace {

// The target errors of the time-to-accuracy table.
constexpr double kAccuracyTargets[] = {1e-6, 1e-10};

// The cheapest rung (least median CPU time) of one solver reaching `target`.
const BenchRow* cheapest(const std::vector<const BenchRow*>& pts, double target) {
  const BenchRow* best = nullptr;
  for (const BenchRow* p : pts)
    if (p->rel_error <= target && (!best || p->cpu_time_us < best->cpu_time_us)) best = p;
  return best;
}

std::string us(double t) { return t >= 1e4 ? fmt::format("{:.0f}", t) : fmt::format("{:.3g}", t); }
std::string count(long n) { return std::to_string(n); }

}  // namespace

void add_bench_section(Report& out, const BenchDocument& b, const std::vector<std::string>& lti_cases,
                       const std::set<std::string>& exact, const std::set<std::string>& cvode) {
  Doc& d = out.doc;
  auto is_cvode = [&](const std::string& s) { return cvode.count(s) > 0; };
  auto is_exact = [&](const std::string& s) { return exact.count(s) > 0; };
  // The comparison needs the peer: a build without CVODE has no row of it, and no comparison.
  const bool have_cvode =
      std::any_of(b.rows.begin(), b.rows.end(), [&](const BenchRow& r) { return is_cvode(r.solver); });
  // case → solver → points
  std::map<std::string, std::map<std::string, std::vector<const BenchRow*>>> by;
  std::vector<std::string> case_order;
  for (const auto& p : b.rows) {
    if (!by.count(p.case_id)) case_order.push_back(p.case_id);
    by[p.case_id][p.solver].push_back(&p);
  }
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
      "equations). Timings are of one run on a shared machine: compare ratios within this page, not across runs. "
      "Source: " +
      b.source + "; context: " + ctx + "data in work_time.csv.");

  // ---- CSV of every point --------------------------------------------------------------------
  {
    Table t{"work_time",
            "",
            {"case", "solver", "rung", "parameter", "rel_error", "cpu_time_us", "cv", "repetitions", "rhs_evals",
             "steps_accepted", "steps_rejected"},
            {}};
    for (const auto& c : case_order)
      for (const auto& [s, pts] : by[c])
        for (const BenchRow* p : pts)
          t.rows.push_back({c, s, p->rung, fmt::format("{:.6e}", p->parameter), fmt::format("{:.6e}", p->rel_error),
                            fmt::format("{:.6g}", p->cpu_time_us), fmt::format("{:.4f}", p->cv), count(p->repetitions),
                            count(p->counters.rhs_evals), count(p->counters.steps_accepted),
                            count(p->counters.steps_rejected)});
    out.files.emplace_back("work_time.csv", csv_table(t));
    out.files.emplace_back("benchmarks.json", bench_document_json(b));
  }

  // ---- time to accuracy --------------------------------------------------------------------
  Table tcsv{"time_to_accuracy",
             "",
             {"case", "target", "solver", "rung", "rel_error", "cpu_time_us", "rhs_evals", "ratio_to_fastest"},
             {}};
  std::vector<std::vector<std::string>> winners;
  std::vector<std::vector<std::string>> cvode_rows;
  for (const auto& c : case_order) {
    for (double target : kAccuracyTargets) {
      std::vector<std::pair<double, const BenchRow*>> reach;  // (time, point) per solver
      const BenchRow* by_rhs = nullptr;
      for (const auto& [s, pts] : by[c]) {
        if (const BenchRow* p = cheapest(pts, target)) reach.emplace_back(p->cpu_time_us, p);
        for (const BenchRow* p : pts)
          if (p->rel_error <= target && p->counters.rhs_evals > 0 &&
              (!by_rhs || p->counters.rhs_evals < by_rhs->counters.rhs_evals))
            by_rhs = p;
      }
      std::sort(reach.begin(), reach.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for (const auto& [t, p] : reach)
        tcsv.rows.push_back({c, fmt::format("{:.0e}", target), p->solver, p->rung, fmt::format("{:.3e}", p->rel_error),
                             fmt::format("{:.6g}", t), count(p->counters.rhs_evals),
                             fmt::format("{:.3f}", t / reach.front().first)});
      std::string order;
      for (std::size_t i = 0; i < reach.size() && i < 4; ++i)
        order += (i ? ", " : "") + reach[i].second->solver + " " + us(reach[i].first) + " µs";
      if (reach.size() > 4) order += ", …";
      std::string missing;
      for (const auto& [s, pts] : by[c])
        if (!cheapest(pts, target)) missing += (missing.empty() ? "" : ", ") + s;
      winners.push_back({c, fmt::format("{:.0e}", target), reach.empty() ? "—" : reach.front().second->solver,
                         reach.empty() ? "" : reach.front().second->rung, order,
                         by_rhs ? by_rhs->solver + " (" + count(by_rhs->counters.rhs_evals) + ")" : "—",
                         missing.empty() ? "" : missing});
      if (have_cvode && std::find(lti_cases.begin(), lti_cases.end(), c) != lti_cases.end()) {
        // reach is sorted by time: the first of each kind is the fastest of that kind.
        const BenchRow *ours = nullptr, *stepper = nullptr, *cv = nullptr;
        for (const auto& [t, p] : reach) {
          if (is_cvode(p->solver) && !cv) cv = p;
          if (!is_cvode(p->solver) && !ours) ours = p;
          if (!is_cvode(p->solver) && !is_exact(p->solver) && !stepper) stepper = p;
        }
        auto cell = [](const BenchRow* p) {
          return p ? p->solver + " (" + p->rung + ") " + us(p->cpu_time_us) + " µs" : std::string("not reached");
        };
        auto ratio = [&](const BenchRow* p) {
          return p && cv ? fmt::format("{:.1f}", cv->cpu_time_us / p->cpu_time_us) : std::string("—");
        };
        cvode_rows.push_back(
            {c, fmt::format("{:.0e}", target), cell(ours), cell(stepper), cell(cv), ratio(ours), ratio(stepper)});
      }
    }
  }
  out.files.emplace_back("time_to_accuracy.csv", csv_table(tcsv));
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
    for (const auto& p : b.rows)
      if (p.counters.steps_accepted > 0 &&
          std::find(lti_cases.begin(), lti_cases.end(), p.case_id) != lti_cases.end()) {
        sums[p.solver].first += p.cpu_time_us;
        sums[p.solver].second += static_cast<double>(p.counters.steps_accepted);
      }
    for (const auto& [solver, ts] : sums)
      per_step += (per_step.empty() ? "" : ", ") + solver + " " + fmt::format("{:.2f}", ts.first / ts.second) + " µs";
  }
  if (!cvode_rows.empty()) {
    d.h(3, "gyrobench against CVODE on the LTI cases");
    d.p("The cases the exact propagator solves: the fastest gyrobench solver, and the fastest of its stepping "
        "solvers (expm left out), against the faster of cvode_adams and cvode_bdf, each at its cheapest rung reaching "
        "the target (ratio = CVODE time / gyrobench time; the target for the best solver is >= 10). CPU time "
        "per accepted step over all rungs of these cases: " +
        per_step + ".");
    d.table({"case", "target", "fastest gyrobench solver", "fastest stepping solver", "fastest CVODE", "ratio (best)",
             "ratio (stepping)"},
            cvode_rows);
  }

  // ---- figures -------------------------------------------------------------------------------
  d.h(3, "Error against time");
  for (const auto& c : case_order) {
    Figure f{"work-time",
             c + ": error against CPU time per solve",
             "median CPU time per solve [us]",
             "rel linf error",
             true,
             true,
             {}};
    for (const auto& [s, pts] : by[c]) {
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

}  // namespace gyro::report
