// Integrators from outside gyrobench under its rules, in the report: their verdicts on every case
// and their work beside gyrobench's own solvers at equal achieved error, from a scores document.
#include "bench_section.hpp"

#include "gyrobench/report/report.hpp"
#include "gyrobench/results/json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace gyro::report {

namespace {

// A CPU time in µs, ms or s, three significant digits.
std::string duration(double us) {
  if (us < 1e3) return fmt::format("{:.3g} µs", us);
  if (us < 1e6) return fmt::format("{:.3g} ms", us / 1e3);
  return fmt::format("{:.3g} s", us / 1e6);
}

std::string times(double ratio) { return ratio < 100 ? fmt::format("{:.3g}×", ratio) : fmt::format("{:.0f}×", ratio); }

std::string environment_value(const ScoresDocument& s, const std::string& key) {
  for (const auto& [k, v] : s.environment)
    if (k == key) return v;
  return "?";
}

struct Scored {
  std::vector<std::string> scored, ours, cases;  // solver ids (in the document's order), case ids
  std::set<std::string> adaptive;                // of ours, those that step (not the exact propagator)
  std::set<std::string> families;                // of the scored ones
};

Scored scored_of(const ScoresDocument& s) {
  Scored o;
  for (const auto& r : s.solvers) {
    const bool ours = r.origin == "built-in";
    (ours ? o.ours : o.scored).push_back(r.id);
    if (ours && r.kind == "adaptive") o.adaptive.insert(r.id);
    if (!ours) o.families.insert(r.family);
  }
  auto add_case = [&](const std::string& c) {
    if (std::find(o.cases.begin(), o.cases.end(), c) == o.cases.end()) o.cases.push_back(c);
  };
  for (const auto& r : s.checks) add_case(r.case_id);
  for (const auto& r : s.work) add_case(r.case_id);
  return o;
}

void verdict_table(Doc& d, const ScoresDocument& s, const Scored& k) {
  std::map<std::string, std::map<std::string, const VerifyRow*>> by;  // solver/check -> case -> row
  std::vector<std::string> keys;
  for (const auto& r : s.checks) {
    const std::string key = r.solver + "\n" + r.check;
    if (!by.count(key)) keys.push_back(key);
    by[key][r.case_id] = &r;
  }
  std::vector<std::string> header = {"solver", "check"};
  header.insert(header.end(), k.cases.begin(), k.cases.end());
  std::vector<std::vector<std::string>> rows;
  std::vector<const VerifyRow*> failed;
  for (const auto& key : keys) {
    const auto& per_case = by[key];
    const VerifyRow& first = *per_case.begin()->second;
    std::vector<std::string> row = {"`" + first.solver + "`", first.check};
    for (const auto& c : k.cases) {
      const auto it = per_case.find(c);
      row.push_back(it == per_case.end() ? "" : std::string(verdict_name(it->second->verdict)));
      if (it != per_case.end() && it->second->verdict == Verdict::fail) failed.push_back(it->second);
    }
    rows.push_back(std::move(row));
  }
  d.table(header, rows);
  if (failed.empty()) {
    d.p("No check failed.");
    return;
  }
  std::vector<std::vector<std::string>> why;
  for (const VerifyRow* r : failed) why.push_back({"`" + r->solver + "`", r->case_id, r->check, r->detail});
  d.p(fmt::format("The {} failed check{}, with the numbers behind each:", failed.size(),
                  failed.size() == 1 ? "" : "s"));
  d.table({"solver", "case", "check", "detail"}, why);
}

// The cheapest of `ids` reaching `target` on one case (only adaptive ones if `adaptive`).
const BenchRow* cheapest_of(const std::map<std::string, std::vector<const BenchRow*>>& by_solver, const Scored& k,
                            double target, bool adaptive) {
  const BenchRow* best = nullptr;
  for (const auto& id : k.ours) {
    if (adaptive && !k.adaptive.count(id)) continue;
    const auto it = by_solver.find(id);
    if (it == by_solver.end()) continue;
    if (const BenchRow* r = cheapest(it->second, target); r && (!best || r->cpu_time_us < best->cpu_time_us)) best = r;
  }
  return best;
}

std::string named(const BenchRow* r) {
  return r ? "`" + r->solver + "` " + duration(r->cpu_time_us) : "none reaches it";
}

void work_table(Doc& d, const ScoresDocument& s, const Scored& k) {
  std::map<std::string, std::map<std::string, std::vector<const BenchRow*>>> by;  // case -> solver -> rungs
  for (const auto& r : s.work) by[r.case_id][r.solver].push_back(&r);
  std::vector<std::string> header = {"case", "target", "gyrobench's cheapest", "its cheapest adaptive"};
  for (const auto& id : k.scored) header.push_back("`" + id + "`");
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : k.cases)
    for (double target : kAccuracyTargets) {
      const BenchRow* best = cheapest_of(by[c], k, target, false);
      const BenchRow* stepper = cheapest_of(by[c], k, target, true);
      std::vector<std::string> row = {c, fmt::format("{:.0e}", target), named(best), named(stepper)};
      for (const auto& id : k.scored) {
        const BenchRow* r = cheapest(by[c][id], target);
        std::string cell = r ? duration(r->cpu_time_us) : "does not reach it";
        if (r && best && stepper)
          cell += " (" + times(r->cpu_time_us / best->cpu_time_us) + " / " +
                  times(r->cpu_time_us / stepper->cpu_time_us) + ")";
        row.push_back(std::move(cell));
      }
      rows.push_back(std::move(row));
    }
  d.table(header, rows);
}

}  // namespace

void add_scores_section(Report& out, const ScoresDocument& scores, int level) {
  const Scored k = scored_of(scores);
  std::string families;
  for (const auto& f : k.families) families += (families.empty() ? "" : ", ") + f;
  Doc& d = out.doc;
  d.h(level, scores_section_title(scores));
  d.p(fmt::format(
      "{} integrators ({}) judged by the Python module's verify_solver under the rules every built-in solver is judged "
      "by (docs/verification-rules.md), on every case a solver is judged on; then timed beside gyrobench's solvers in "
      "the same run (benchmarks/python/score_scipy.py). Python {}, NumPy {}, on {}.",
      families.empty() ? "No" : families, k.scored.size(), environment_value(scores, "python"),
      environment_value(scores, "numpy"), environment_value(scores, "host")));
  d.h(level + 1, "Verdicts");
  verdict_table(d, scores, k);
  d.h(level + 1, "Work at equal achieved error");
  d.p("For each case and target, each solver's cheapest rung of the rtol ladder (" +
      environment_value(scores, "rtol_ladder") +
      ") whose relative l∞ error reaches the target: its median CPU time per solve over up to " +
      environment_value(scores, "repetitions") +
      " repetitions, and in parentheses its ratios to the cheapest of gyrobench's solvers reaching the same target "
      "(the exact propagator where it applies) and to the cheapest of its adaptive ones, each pair measured in the "
      "same "
      "run. Every rung: scores_work.csv; every check: scores_checks.csv; the document: scores.json.");
  work_table(d, scores, k);
  Table checks{"scores_checks", "checks", {"solver", "case", "check", "verdict", "measured", "detail"}, {}};
  for (const auto& r : scores.checks)
    checks.rows.push_back({r.solver, r.case_id, r.check, std::string(verdict_id(r.verdict)),
                           r.measured ? fmt::format("{:.6e}", *r.measured) : "", r.detail});
  Table work{"scores_work",
             "work",
             {"case", "solver", "rung", "rel_error", "cpu_time_us", "cv", "rhs_evals", "steps_accepted"},
             {}};
  for (const auto& r : scores.work)
    work.rows.push_back({r.case_id, r.solver, r.rung, fmt::format("{:.6e}", r.rel_error),
                         fmt::format("{:.3f}", r.cpu_time_us), fmt::format("{:.3f}", r.cv),
                         std::to_string(r.counters.rhs_evals), std::to_string(r.counters.steps_accepted)});
  out.files.emplace_back("scores_checks.csv", csv_table(checks));
  out.files.emplace_back("scores_work.csv", csv_table(work));
  out.files.emplace_back("scores.json", scores_document_json(scores));
}

std::string scores_section_title(const ScoresDocument& scores) {
  std::set<std::string> families;
  for (const auto& r : scores.solvers)
    if (r.origin != "built-in") families.insert(r.family.substr(0, r.family.find(' ')));
  std::string f;
  for (const auto& x : families) f += (f.empty() ? "" : ", ") + x;
  return (f.empty() ? std::string("Integrators from outside") : f) + " under the same rules";
}

}  // namespace gyro::report
