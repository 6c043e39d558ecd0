// The battery's expectations and its run: every integrator through verify's rules on a few
// cases chosen for what they exercise, each verdict compared with the one the rules must give.
#include "battery.hpp"

#ifdef GYRO_BATTERY_ARKODE
#include "arkode.hpp"
#endif

#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/parallel.hpp"
#include "gyrobench/verify/reference_solvers.hpp"
#include "gyrobench/verify/verify.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <set>
#include <thread>

namespace gyro::battery {

namespace {

// The libraries' integrators: Boost.Odeint's steppers as a user wraps them, and ARKODE's tables
// (the order rule for a fixed step, the accuracy rule for an adaptive one shows a defective one).
void add_libraries(std::vector<Integrator>& honest, std::vector<Integrator>& wrong, std::vector<Integrator>& found) {
  for (Listed& e : odeint_stepper_solvers()) {
    if (e.finding.empty())
      honest.push_back({std::move(e.solver), Role::honest, {}, {}});
    else
      found.push_back({std::move(e.solver), Role::finding, {}, std::move(e.finding)});
  }
#ifdef GYRO_BATTERY_ARKODE
  std::vector<ArkodeEntry> arkode = arkode_erk_integrators();
  for (ArkodeEntry& e : arkode_dirk_integrators()) arkode.push_back(std::move(e));
  for (ArkodeEntry& e : arkode) {
    if (!e.finding.empty()) {
      found.push_back({std::move(e.solver), Role::finding, {}, std::move(e.finding)});
    } else if (!e.defective) {
      honest.push_back({std::move(e.solver), Role::honest, {}, {}});
    } else {
      const bool fixed = e.solver.kind == SolverKind::fixed_step;
      // Required where the rules can resolve the loss: two orders or more, or a fixed step whose
      // order falls to 6 or below (the order rule's ladder has three rungs above rounding there).
      // One order lost by a pair moves its error by about h x rate, inside the spread of honest
      // pairs (ARK4(3)6 under the reuse leaves 0.4 of the bound, honest pairs up to 0.55), and an
      // order-8 method's ladder reaches rounding before 7 and 8 part: recorded, counted as missed.
      const bool required = e.order - e.reused_order >= 2 || (fixed && e.reused_order <= 6);
      wrong.push_back({std::move(e.solver),
                       Role::wrong,
                       {{fixed ? "order" : "accuracy", fixed ? kOrderCases : kAdaptiveFlawCases,
                         fixed ? "observed order" : "rel linf", true, required}},
                       {}});
    }
  }
#endif
}

// Whether a row of the flaw's integrator shows the flaw: its check failed on one of the flaw's
// cases, for the flaw's reason.
bool shows_flaw(const Flaw& f, const BatteryRow& r) {
  return r.check == f.check && r.got == Verdict::fail && std::find(f.on.begin(), f.on.end(), r.case_id) != f.on.end() &&
         r.detail.find(f.reason) != std::string::npos;
}

bool shows_somewhere(const Flaw& f, const std::vector<BatteryRow>& rows) {
  return std::any_of(rows.begin(), rows.end(), [&](const BatteryRow& r) { return shows_flaw(f, r); });
}

bool allowed(const BatteryRow& r) {
  if (r.expected == "pass") return r.got == Verdict::pass || r.got == Verdict::not_applicable;
  if (r.expected == "fail") return r.got == Verdict::fail && r.detail.find(r.reason) != std::string::npos;
  return true;
}

// The calibration in numbers: honest configurations and their libraries, the false failures,
// the defects caught and missed, the findings — what the report and the note quote.  rows[i]
// are integrators[i]'s.
void add_calibration(BatteryDocument& doc, const std::vector<Integrator>& integrators,
                     const std::vector<std::vector<BatteryRow>>& rows, const std::vector<std::string>& added_ids) {
  struct Tally {
    std::set<std::string> honest, false_fail, wrong, caught, findings;
  };
  std::map<std::string, Tally> by_library;  // by the solver's family: a library, or the battery's own
  Tally all;
  for (std::size_t i = 0; i < integrators.size(); ++i) {
    const Integrator& g = integrators[i];
    Tally& t = by_library[g.solver.family];
    for (const BatteryRow& r : rows[i]) {
      if (r.role == "honest") {
        for (Tally* x : {&t, &all}) x->honest.insert(r.solver);
        if (r.got == Verdict::fail)
          for (Tally* x : {&t, &all}) x->false_fail.insert(r.solver);
      } else if (r.role == "wrong") {
        for (Tally* x : {&t, &all}) x->wrong.insert(r.solver);
      } else {
        for (Tally* x : {&t, &all}) x->findings.insert(r.solver);
      }
    }
    for (const Flaw& f : g.flaws)
      if (shows_somewhere(f, rows[i]))
        for (Tally* x : {&t, &all}) x->caught.insert(g.solver.id);
  }
  const auto missed = [](const Tally& t) {
    std::string m;
    for (const auto& w : t.wrong)
      if (!t.caught.count(w)) m += (m.empty() ? "" : ", ") + w;
    return m;
  };
  doc.environment.emplace_back("honest configurations", std::to_string(all.honest.size()) + " in " +
                                                            std::to_string(by_library.size()) + " families");
  doc.environment.emplace_back("false failures", std::to_string(all.false_fail.size()));
  doc.environment.emplace_back("defects caught",
                               std::to_string(all.caught.size()) + " of " + std::to_string(all.wrong.size()));
  doc.environment.emplace_back("defects missed", missed(all).empty() ? "none" : missed(all));
  doc.environment.emplace_back("findings", std::to_string(all.findings.size()));
  for (const auto& [family, t] : by_library) {
    std::string v;
    if (!t.honest.empty())
      v = std::to_string(t.honest.size()) + " honest, " + std::to_string(t.false_fail.size()) + " false failures";
    if (!t.wrong.empty())
      v += (v.empty() ? "" : "; ") + std::to_string(t.caught.size()) + " of " + std::to_string(t.wrong.size()) +
           " defects caught" + (missed(t).empty() ? "" : " (missed: " + missed(t) + ")");
    if (!t.findings.empty()) v += "; " + std::to_string(t.findings.size()) + " findings";
    doc.environment.emplace_back("family " + family, v);
  }
  // A case beyond the five (a user's case file, a recorded voyage, another built-in case): no defect
  // is required to show there, so what it adds is the honest configurations judged on it and the
  // defects that fail a check there anyway.
  for (const auto& id : added_ids) {
    std::set<std::string> honest, false_fail, failing;
    for (const BatteryRow& r : doc.rows) {
      if (r.case_id != id) continue;
      if (r.role == "honest") honest.insert(r.solver);
      if (r.role == "honest" && r.got == Verdict::fail) false_fail.insert(r.solver);
      if (r.role == "wrong" && r.got == Verdict::fail) failing.insert(r.solver);
    }
    doc.environment.emplace_back("beyond the five: " + id,
                                 std::to_string(honest.size()) + " honest, " + std::to_string(false_fail.size()) +
                                     " false failures; " + std::to_string(failing.size()) + " of " +
                                     std::to_string(all.wrong.size()) + " defects fail there");
  }
}

}  // namespace

std::vector<Integrator> battery_integrators() {
  std::vector<Integrator> honest, wrong, found;
  for (auto* list : {+[] { return honest_fixed_step_solvers(); }, +[] { return honest_adaptive_solvers(); }})
    for (Solver& s : list()) honest.push_back({std::move(s), Role::honest, {}, {}});
  honest.push_back({reference_solver(ReferenceKind::exact), Role::honest, {}, {}});  // the exact rule's honest solver
  wrong = wrong_integrators();
  add_libraries(honest, wrong, found);
  std::sort(found.begin(), found.end(),
            [](const Integrator& a, const Integrator& b) { return a.solver.id < b.solver.id; });
  std::vector<Integrator> all = std::move(honest);
  for (auto* part : {&wrong, &found})
    for (Integrator& g : *part) all.push_back(std::move(g));
  return all;
}

void register_battery() {
  for (Integrator& g : battery_integrators())
    if (!find_builtin(g.solver.id)) register_solver(std::move(g.solver));
}

BatteryDocument run_battery(int threads, const std::vector<std::filesystem::path>& case_files,
                            const std::vector<std::string>& more_cases) {
  std::vector<std::unique_ptr<CaseRun>> runs;
  std::vector<std::string> case_ids = kCases, added_ids;
  for (const auto& id : kCases) {
    const Case* c = find_case(id);
    if (!c) throw std::runtime_error("the battery's case " + id + " is not registered");
    runs.push_back(build_case(*c));
  }
  // Built-in cases beyond the five: judged as a case file is (honest integrators must pass).
  for (const auto& id : more_cases) {
    if (std::find(case_ids.begin(), case_ids.end(), id) != case_ids.end()) continue;
    const Case* c = find_case(id);
    if (!c) throw CaseInputError("no built-in case '" + id + "'");
    if (c->info().kind == CaseKind::asymptotic) continue;  // judged by its claims only
    case_ids.push_back(id);
    added_ids.push_back(id);
    runs.push_back(build_case(*c));
  }
  for (const auto& f : case_files) {
    const LoadedCase loaded = load_case_file(f);
    const std::string id = loaded.c->info().id;
    if (std::find(case_ids.begin(), case_ids.end(), id) != case_ids.end())
      throw CaseFileError(f.string() + ": the case id '" + id + "' is the battery's already");
    case_ids.push_back(id);
    added_ids.push_back(id);
    runs.push_back(build_case(*loaded.c));
  }
  struct Job {
    std::size_t integrator, case_index;
  };
  const std::vector<Integrator> integrators = battery_integrators();
  std::vector<Job> jobs;
  for (std::size_t g = 0; g < integrators.size(); ++g)
    for (std::size_t k = 0; k < case_ids.size(); ++k) jobs.push_back({g, k});
  std::vector<std::vector<VerifyRow>> got(jobs.size());
  parallel_for(jobs.size(), threads, "battery", [&](std::size_t i) {
    got[i] =
        verify_solver(case_ids[jobs[i].case_index], *runs[jobs[i].case_index], integrators[jobs[i].integrator].solver);
  });

  BatteryDocument doc;
  doc.environment.emplace_back("cases", [&] {
    std::string s;
    for (const auto& c : case_ids) s += (s.empty() ? "" : ", ") + c;
    return s;
  }());
  std::vector<std::vector<BatteryRow>> rows(integrators.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Integrator& g = integrators[jobs[i].integrator];
    for (const VerifyRow& v : got[i]) {
      BatteryRow r;
      r.solver = g.solver.id;
      r.role = g.role == Role::honest ? "honest" : g.role == Role::wrong ? "wrong" : "finding";
      r.what = g.solver.description;
      r.case_id = v.case_id;
      r.check = v.check;
      r.got = v.verdict;
      r.detail = v.detail;
      if (g.role == Role::finding) {
        r.expected = "any";
        r.reason = g.finding;
      } else if (g.role == Role::honest) {
        r.expected = "pass";
      } else {
        const auto f = std::find_if(g.flaws.begin(), g.flaws.end(), [&](const Flaw& x) { return x.check == v.check; });
        const bool on_added = std::find(added_ids.begin(), added_ids.end(), v.case_id) != added_ids.end();
        // A wrong integrator's other checks are not what the battery tests, except on a case file,
        // where every check it fails is recorded.
        if (f == g.flaws.end() && !on_added) continue;
        if (f == g.flaws.end()) {
          r.expected = "any";
          r.correct = true;
          rows[jobs[i].integrator].push_back(std::move(r));
          continue;
        }
        const bool shows = std::find(f->on.begin(), f->on.end(), v.case_id) != f->on.end();
        r.expected = shows && !f->somewhere ? "fail" : "any";
        if (shows) r.reason = f->reason;
        if (shows && f->somewhere)
          r.reason = (f->required ? "fails on one case at least: " : "not required (one order lost): ") + f->reason;
      }
      r.correct = allowed(r);
      rows[jobs[i].integrator].push_back(std::move(r));
    }
  }
  for (std::size_t g = 0; g < integrators.size(); ++g) {
    std::vector<BatteryRow>& own = rows[g];
    // A defect judged somewhere must fail on one of its cases at least.
    for (const Flaw& f : integrators[g].flaws) {
      if (!f.somewhere || !f.required || shows_somewhere(f, own)) continue;
      for (auto& r : own)
        if (r.check == f.check && !r.reason.empty()) {
          r.correct = false;
          r.detail += " (the defect fails this check on no case of the battery: missed)";
        }
    }
    // An honest integrator must pass each of its checks somewhere: "not measurable" on every case
    // would be a rule that never judged it.
    for (auto& r : own) {
      if (r.role != "honest" || r.got != Verdict::not_applicable) continue;
      const bool passes = std::any_of(
          own.begin(), own.end(), [&](const BatteryRow& o) { return o.check == r.check && o.got == Verdict::pass; });
      if (!passes) {
        r.correct = false;
        r.detail += " (and not measurable on every case of the battery: the rule never judged it)";
      }
    }
  }
  for (const auto& own : rows) doc.rows.insert(doc.rows.end(), own.begin(), own.end());
  add_calibration(doc, integrators, rows, added_ids);
  return doc;
}

}  // namespace gyro::battery
