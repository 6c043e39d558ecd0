#include "gyrobench/verify/case.hpp"

#include "gyrobench/verify/metrics.hpp"

#include <cmath>
#include <sstream>

namespace gyro {

std::string_view kind_name(CaseKind kind) {
  switch (kind) {
    case CaseKind::exact:
      return "exact";
    case CaseKind::asymptotic:
      return "asymptotic";
    case CaseKind::invariant:
      return "invariant";
  }
  return "?";
}

ErrorRun CaseRun::run_error(const Solver& solver, const SolverOptions& opt) const {
  ErrorRun e;
  const RunOutput out = run(solver, opt, false);
  e.status = out.status;
  e.message = out.message;
  e.counters = out.counters;
  if (out.status != SolveStatus::ok) return e;
  if (!out.reference) {
    e.status = SolveStatus::not_applicable;
    e.message = "the case has no reference";
    return e;
  }
  e.rel_linf = error_metrics(out.numeric, *out.reference, state_scale()).linf_rel;
  return e;
}

double CaseRun::state_scale() const {
  double m = 0;
  for (const auto& x : reference_at(times()))
    for (double v : x) m = std::max(m, std::abs(v));
  return m;
}

ParamMap resolve_params(const Case& c, const ParamMap& overrides) {
  return resolve_params(c.info().id, c.params(), overrides);
}

ParamMap resolve_params(const std::string& case_id, const std::vector<ParamSpec>& specs, const ParamMap& overrides) {
  ParamMap values;
  for (const auto& p : specs) values[p.name] = p.value;
  for (const auto& kv : overrides) {
    // Not a structured binding: clang 14 cannot capture one in the lambda below.
    const std::string& name = kv.first;
    const double v = kv.second;
    const ParamSpec* spec = nullptr;
    for (const auto& p : specs)
      if (p.name == name) spec = &p;
    if (!spec && specs.empty())
      throw CaseInputError("case " + case_id + " has no parameters, so none named '" + name +
                           "' (a case file's values are the keys in the file: change them there)");
    if (!spec) {
      std::ostringstream msg;
      msg << "case " << case_id << " has no parameter '" << name << "' (it accepts:";
      for (const auto& p : specs) msg << ' ' << p.name;
      msg << ')';
      throw CaseInputError(msg.str());
    }
    if (!std::isfinite(v)) throw CaseInputError("parameter " + name + " must be a finite number");
    auto bad = [&](const char* what) {
      std::ostringstream msg;
      msg << "parameter " << name << " = " << v << " is non-physical: it must be " << what;
      throw CaseInputError(msg.str());
    };
    switch (spec->domain) {
      case Domain::any:
        break;
      case Domain::positive:
        if (!(v > 0)) bad("> 0");
        break;
      case Domain::nonnegative:
        if (!(v >= 0)) bad(">= 0");
        break;
      case Domain::count:
      case Domain::whole: {
        const double lo = spec->domain == Domain::count ? 1 : 0, hi = spec->max > 0 ? spec->max : kDefaultCountMax;
        if (!(v >= lo && v <= hi && v == std::floor(v))) {
          std::ostringstream what;
          what << "a whole number from " << lo << " to " << hi;
          bad(what.str().c_str());
        }
        break;
      }
      case Domain::flag:
        if (!(v == 0 || v == 1)) bad("0 or 1");
        break;
    }
    values[name] = v;
  }
  return values;
}

ClaimRecord not_measured_claim(const UnmeasuredStatement& u) {
  ClaimRecord c;
  c.claim = u.name;
  c.source = u.source;
  c.statement = u.statement;
  c.truth = "not measured";
  c.printed = u.statement;
  c.computed = "not measured";
  c.status = ClaimStatus::not_measured;
  c.rule = ClaimRule::unmeasured;
  c.verdict = Verdict::not_applicable;
  c.detail = u.reason;
  return c;
}

std::unique_ptr<CaseRun> build_case(const Case& c, const ParamMap& overrides) {
  return c.build(resolve_params(c, overrides));
}

std::vector<double> uniform_times(double t0, double T, int n) {
  std::vector<double> t(static_cast<std::size_t>(n) + 1);
  // (T - t0) i / n, unless (T - t0) n overflows (a huge T whose outputs are all finite): then
  // the fraction first.
  const double span = T - t0;
  const bool fits = std::isfinite(span * n);
  for (int i = 0; i <= n; ++i)
    t[static_cast<std::size_t>(i)] = t0 + (fits ? span * i / n : span * (static_cast<double>(i) / n));
  t.back() = T;
  return t;
}

}  // namespace gyro
