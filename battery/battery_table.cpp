// The battery's expectations and its run: every integrator through verify's rules on a few
// cases chosen for what they exercise, each verdict compared with the one the rules must give.
#include "battery.hpp"

#include "gyrobench/cases/registry.hpp"
#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/parallel.hpp"
#include "gyrobench/verify/verify.hpp"

#include <algorithm>
#include <memory>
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
};

const std::vector<std::string> kOrderCases = {"r3-fixed-base", "r4-rolling", "r6-schuler", "r7-worst-case"};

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

// The honest integrators (the built-in expm among them: the exact rule's honest solver).
std::vector<std::string> honest_ids() {
  std::vector<std::string> ids;
  for (const auto& s : honest_fixed_step_solvers()) ids.push_back(s.info.id);
  for (const auto& s : honest_adaptive_solvers()) ids.push_back(s.info.id);
  ids.push_back("expm");
  return ids;
}

bool allowed(const BatteryRow& r) {
  if (r.expected == "pass") return r.got == Verdict::pass || r.got == Verdict::not_applicable;
  if (r.expected == "fail") return r.got == Verdict::fail && r.detail.find(r.reason) != std::string::npos;
  return true;
}

}  // namespace

void register_battery() {
  for (auto* list : {+[] { return honest_fixed_step_solvers(); }, +[] { return honest_adaptive_solvers(); },
                     +[] { return wrong_solvers(); }})
    for (auto& s : list()) register_solver(std::move(s));
}

BatteryDocument run_battery(int threads) {
  std::vector<std::unique_ptr<CaseRun>> runs;
  for (const auto& id : kCases) {
    const Case* c = find_case(id);
    if (!c) throw std::runtime_error("the battery's case " + id + " is not registered");
    runs.push_back(build_case(*c));
  }
  struct Job {
    std::string solver;
    std::size_t case_index;
  };
  std::vector<Job> jobs;
  // Built once: each list constructs every integrator of its kind.
  const std::vector<std::string> honest = honest_ids();
  const std::vector<Flaw> fs = flaws();
  std::vector<std::string> solvers = honest;
  for (const auto& f : fs)
    if (std::find(solvers.begin(), solvers.end(), f.solver) == solvers.end()) solvers.push_back(f.solver);
  for (const auto& s : solvers)
    for (std::size_t k = 0; k < kCases.size(); ++k) jobs.push_back({s, k});
  std::vector<std::vector<VerifyRow>> got(jobs.size());
  parallel_for(jobs.size(), threads, "battery", [&](std::size_t i) {
    const SolverInfo* s = find_solver(jobs[i].solver);
    got[i] = verify_solver(kCases[jobs[i].case_index], *runs[jobs[i].case_index], *s);
  });

  BatteryDocument doc;
  doc.environment.emplace_back("cases", [] {
    std::string s;
    for (const auto& c : kCases) s += (s.empty() ? "" : ", ") + c;
    return s;
  }());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const SolverInfo* s = find_solver(jobs[i].solver);
    const bool is_honest = std::find(honest.begin(), honest.end(), s->id) != honest.end();
    for (const VerifyRow& v : got[i]) {
      BatteryRow r;
      r.solver = s->id;
      r.role = is_honest ? "honest" : "wrong";
      r.what = s->description;
      r.case_id = v.case_id;
      r.check = v.check;
      r.got = v.verdict;
      r.detail = v.detail;
      if (is_honest) {
        r.expected = "pass";
      } else {
        const auto f =
            std::find_if(fs.begin(), fs.end(), [&](const Flaw& x) { return x.solver == s->id && x.check == v.check; });
        if (f == fs.end()) continue;  // a wrong integrator's other checks: not what the battery tests
        const bool shows = std::find(f->on.begin(), f->on.end(), v.case_id) != f->on.end();
        r.expected = shows ? "fail" : "any";
        if (shows) r.reason = f->reason;
      }
      r.correct = allowed(r);
      doc.rows.push_back(std::move(r));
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
  return doc;
}

}  // namespace gyro::battery
