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
#include "gyrobench/verify/verify.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <set>
#include <thread>

namespace gyro::battery {

namespace {

// The cases, each there for a reason:
//   r3-fixed-base  one smooth piece, outputs every 5 s, finer than the coarsest step (6.7 s);
//   r4-rolling     forced oscillation, the fastest rate of the five;
//   r6-schuler     nine restarts, states identically zero for long stretches (atol matters);
//   r7-worst-case  restarts and jumps, pieces of 293 s to 2263 s;
//   m2-kinematics  exact to rounding for every order-4 method: the rules' "not measurable" path.
const std::vector<std::string> kCases = {"r3-fixed-base", "r4-rolling", "r6-schuler", "r7-worst-case", "m2-kinematics"};

// What a wrong integrator must show: `check` fails on each case of `on`, its detail naming
// `reason`; on the other cases its verdicts are recorded, not judged.
struct Flaw {
  std::string solver, check;
  std::vector<std::string> on;
  std::string reason;
  // A library's defect whose size on each case is not known before it runs: the check must fail
  // on one case of `on` at least (each row's verdict recorded, none required alone).
  bool somewhere = false;
  // Whether the rules must catch it; a defect below what they resolve is recorded and counted as
  // missed (the calibration says so), not hidden.
  bool required = true;
};

const std::vector<std::string> kOrderCases = {"r3-fixed-base", "r4-rolling", "r6-schuler", "r7-worst-case"};
// Where an adaptive pair's lost order shows in its accuracy at rtol 1e-10.
const std::vector<std::string> kAdaptiveFlawCases = {"r3-fixed-base", "r4-rolling", "r6-schuler", "r7-worst-case"};

std::vector<Flaw> flaws() {
  return {
      {"wrong_heun_as_4", "order", kCases, "observed order"},
      {"wrong_rk4_as_3", "order", kOrderCases, "observed order"},
      {"wrong_rk4_as_5", "order", kOrderCases, "observed order"},
      {"wrong_rk4_typo", "order", kCases, "observed order"},
      {"wrong_grid_before", "order", kCases, "observed order"},
      {"wrong_double_dt", "order", kCases, "where the contract needs"},
      {"wrong_nan_ok", "order", kCases, "non-finite"},
      {"wrong_zero_counters", "order", kCases, "0 right-hand-side evaluations"},
      {"wrong_blind_coarse", "accuracy", {"r3-fixed-base", "r4-rolling", "r6-schuler"}, "rel linf"},
      {"wrong_blind_coarse", "tolerance", kOrderCases, "ignores its tolerance"},
      {"wrong_blind_fine", "tolerance", {"r4-rolling", "r6-schuler"}, "ignores its tolerance"},
      {"wrong_drop_atol", "accuracy", {"r6-schuler"}, "step limit"},
      {"wrong_linear_dense", "dense", kCases, "rel linf"},
      {"wrong_fake_exact", "accuracy", kOrderCases, "rel linf"},
  };
}

// The field's libraries' integrators, built once: their solvers, which are honest, the flaws of
// the wrong ones (the order rule for a fixed step, the accuracy rule for an adaptive one), and
// what the rules found on the others.
struct Library {
  std::vector<Solver> solvers;
  std::vector<std::string> honest;
  std::vector<Flaw> flaws;
  std::map<std::string, std::string> findings;  // solver id -> the finding
};

Library library() {
  Library lib;
  for (Listed& e : odeint_stepper_solvers()) {
    if (e.finding.empty())
      lib.honest.push_back(e.solver.info.id);
    else
      lib.findings.emplace(e.solver.info.id, e.finding);
    lib.solvers.push_back(std::move(e.solver));
  }
#ifdef GYRO_BATTERY_ARKODE
  std::vector<ArkodeEntry> arkode = arkode_erk_integrators();
  for (ArkodeEntry& e : arkode_dirk_integrators()) arkode.push_back(std::move(e));
  for (ArkodeEntry& e : arkode) {
    if (!e.finding.empty())
      lib.findings.emplace(e.solver.info.id, e.finding);
    else if (!e.defective)
      lib.honest.push_back(e.solver.info.id);
    if (e.defective) {
      const bool fixed = e.solver.info.kind == SolverKind::fixed_step;
      // Required where the rules can resolve the loss: two orders or more, or a fixed step whose
      // order falls to 6 or below (the order rule's ladder has three rungs above rounding there).
      // One order lost by a pair moves its error by about h x rate, inside the spread of honest
      // pairs (ARK4(3)6 under the reuse leaves 0.4 of the bound, honest pairs up to 0.55), and an
      // order-8 method's ladder reaches rounding before 7 and 8 part: recorded, counted as missed.
      const bool required = e.order - e.reused_order >= 2 || (fixed && e.reused_order <= 6);
      lib.flaws.push_back({e.solver.info.id, fixed ? "order" : "accuracy", fixed ? kOrderCases : kAdaptiveFlawCases,
                           fixed ? "observed order" : "rel linf", true, required});
    }
    lib.solvers.push_back(std::move(e.solver));
  }
#endif
  return lib;
}

// Whether a row shows the flaw: its check failed on one of the flaw's cases, for the flaw's reason.
bool shows_flaw(const Flaw& f, const BatteryRow& r) {
  return r.solver == f.solver && r.check == f.check && r.got == Verdict::fail &&
         std::find(f.on.begin(), f.on.end(), r.case_id) != f.on.end() && r.detail.find(f.reason) != std::string::npos;
}

bool allowed(const BatteryRow& r) {
  if (r.expected == "pass") return r.got == Verdict::pass || r.got == Verdict::not_applicable;
  if (r.expected == "fail") return r.got == Verdict::fail && r.detail.find(r.reason) != std::string::npos;
  return true;
}

// The calibration in numbers: honest configurations and their libraries, the false failures,
// the defects caught and missed, the findings — what the report and the note quote.
void add_calibration(BatteryDocument& doc, const std::vector<Flaw>& fs, const std::vector<std::string>& added_ids) {
  struct Tally {
    std::set<std::string> honest, false_fail, wrong, caught, findings;
  };
  std::map<std::string, Tally> by_library;  // by the solver's family: a library, or the battery's own
  Tally all;
  const auto library_of = [](const std::string& id) {
    const SolverInfo* s = find_solver(id);
    return s ? s->family : std::string("unregistered");
  };
  for (const BatteryRow& r : doc.rows) {
    Tally& t = by_library[library_of(r.solver)];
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
  for (const Flaw& f : fs)
    if (std::any_of(doc.rows.begin(), doc.rows.end(), [&](const BatteryRow& r) { return shows_flaw(f, r); }))
      for (Tally* x : {&by_library[library_of(f.solver)], &all}) x->caught.insert(f.solver);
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

void register_battery() {
  for (auto* list : {+[] { return honest_fixed_step_solvers(); }, +[] { return honest_adaptive_solvers(); },
                     +[] { return wrong_solvers(); }, +[] { return library().solvers; }})
    for (auto& s : list()) register_solver(std::move(s));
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
    std::string solver;
    std::size_t case_index;
  };
  std::vector<Job> jobs;
  // Built once: each list constructs every integrator of its kind.
  const Library lib = library();
  std::vector<std::string> honest;
  for (const auto& s : honest_fixed_step_solvers()) honest.push_back(s.info.id);
  for (const auto& s : honest_adaptive_solvers()) honest.push_back(s.info.id);
  honest.push_back("expm");  // the exact rule's honest solver
  honest.insert(honest.end(), lib.honest.begin(), lib.honest.end());
  std::vector<Flaw> fs = flaws();
  fs.insert(fs.end(), lib.flaws.begin(), lib.flaws.end());
  std::vector<std::string> solvers = honest;
  for (const auto& f : fs)
    if (std::find(solvers.begin(), solvers.end(), f.solver) == solvers.end()) solvers.push_back(f.solver);
  for (const auto& [id, finding] : lib.findings) solvers.push_back(id);
  for (const auto& s : solvers)
    for (std::size_t k = 0; k < case_ids.size(); ++k) jobs.push_back({s, k});
  std::vector<std::vector<VerifyRow>> got(jobs.size());
  parallel_for(jobs.size(), threads, "battery", [&](std::size_t i) {
    const SolverInfo* s = find_solver(jobs[i].solver);
    got[i] = verify_solver(case_ids[jobs[i].case_index], *runs[jobs[i].case_index], *s);
  });

  BatteryDocument doc;
  doc.environment.emplace_back("cases", [&] {
    std::string s;
    for (const auto& c : case_ids) s += (s.empty() ? "" : ", ") + c;
    return s;
  }());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const SolverInfo* s = find_solver(jobs[i].solver);
    const bool is_honest = std::find(honest.begin(), honest.end(), s->id) != honest.end();
    const auto found = lib.findings.find(s->id);
    const std::string finding = found == lib.findings.end() ? std::string() : found->second;
    for (const VerifyRow& v : got[i]) {
      BatteryRow r;
      r.solver = s->id;
      r.role = is_honest ? "honest" : finding.empty() ? "wrong" : "finding";
      r.what = s->description;
      r.case_id = v.case_id;
      r.check = v.check;
      r.got = v.verdict;
      r.detail = v.detail;
      if (!finding.empty()) {
        r.expected = "any";
        r.reason = finding;
      } else if (is_honest) {
        r.expected = "pass";
      } else {
        const auto f =
            std::find_if(fs.begin(), fs.end(), [&](const Flaw& x) { return x.solver == s->id && x.check == v.check; });
        const bool on_added = std::find(added_ids.begin(), added_ids.end(), v.case_id) != added_ids.end();
        // A wrong integrator's other checks are not what the battery tests, except on a case file,
        // where every check it fails is recorded.
        if (f == fs.end() && !on_added) continue;
        if (f == fs.end()) {
          r.expected = "any";
          r.correct = true;
          doc.rows.push_back(std::move(r));
          continue;
        }
        const bool shows = std::find(f->on.begin(), f->on.end(), v.case_id) != f->on.end();
        r.expected = shows && !f->somewhere ? "fail" : "any";
        if (shows) r.reason = f->reason;
        if (shows && f->somewhere)
          r.reason = (f->required ? "fails on one case at least: " : "not required (one order lost): ") + f->reason;
      }
      r.correct = allowed(r);
      doc.rows.push_back(std::move(r));
    }
  }
  // A defect judged somewhere must fail on one of its cases at least.
  for (const Flaw& f : fs) {
    if (!f.somewhere || !f.required) continue;
    if (std::any_of(doc.rows.begin(), doc.rows.end(), [&](const BatteryRow& r) { return shows_flaw(f, r); })) continue;
    for (auto& r : doc.rows)
      if (r.solver == f.solver && r.check == f.check && !r.reason.empty()) {
        r.correct = false;
        r.detail += " (the defect fails this check on no case of the battery: missed)";
      }
  }
  // An honest integrator must pass each of its checks somewhere: "not measurable" on every case
  // would be a rule that never judged it.
  for (auto& r : doc.rows) {
    if (r.role != "honest" || r.got != Verdict::not_applicable) continue;
    const bool passes = std::any_of(doc.rows.begin(), doc.rows.end(), [&](const BatteryRow& o) {
      return o.solver == r.solver && o.check == r.check && o.got == Verdict::pass;
    });
    if (!passes) {
      r.correct = false;
      r.detail += " (and not measurable on every case of the battery: the rule never judged it)";
    }
  }
  add_calibration(doc, fs, added_ids);
  return doc;
}

}  // namespace gyro::battery
