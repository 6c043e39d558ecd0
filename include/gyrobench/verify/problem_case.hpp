// The two building blocks of most cases, built-in or a program's own (register_case):
// ProblemCaseRun — a CaseRun that is one Problem<N> (and optionally its complex-form twin) plus
//                  a closed-form reference;
// FunctionCase   — a Case made of its description, parameters and a builder function (and
//                  optionally claims, figures and tables).
#pragma once

#include "gyrobench/verify/case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace gyro {

inline bool within_range(const std::vector<double>& x) {
  for (double v : x)
    if (!(std::abs(v) <= kMaxStateMagnitude)) return false;
  return true;
}

template <int N>
class ProblemCaseRun : public CaseRun {
 public:
  using Reference = std::function<State<N>(double)>;

  ProblemCaseRun(std::vector<std::string> names, Problem<N> real, std::optional<Problem<N>> complex, Reference ref,
                 double fastest_rate)
      : names_(std::move(names)),
        real_(std::move(real)),
        complex_(std::move(complex)),
        ref_(std::move(ref)),
        rate_(fastest_rate) {}

  const std::vector<std::string>& state_names() const override { return names_; }
  const std::vector<double>& times() const override { return real_.times; }
  double fastest_rate() const override { return rate_; }
  std::vector<double> restarts() const override {
    std::vector<double> r;
    const double t_last = real_.times.empty() ? real_.t0 : real_.times.back();
    for (double t : real_.breakpoints)
      if (t > real_.t0 && t < t_last) r.push_back(t);
    for (const auto& j : real_.jumps)
      if (j.t > real_.t0 && j.t < t_last) r.push_back(j.t);
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    return r;
  }
  // The complex form built only when a run asks for it (a sweep's samples never do): the same
  // problem, without its construction in every sample.
  using ComplexBuilder = std::function<Problem<N>()>;
  ProblemCaseRun(std::vector<std::string> names, Problem<N> real, ComplexBuilder complex, Reference ref,
                 double fastest_rate)
      : ProblemCaseRun(std::move(names), std::move(real), std::nullopt, std::move(ref), fastest_rate) {
    complex_builder_ = std::move(complex);
  }

  bool has_complex_form() const override { return complex_.has_value() || static_cast<bool>(complex_builder_); }
  bool has_reference() const override { return static_cast<bool>(ref_); }
  std::string not_applicable_reason(const SolverInfo& solver) const override {
    return gyro::not_applicable_reason(solver, real_);
  }
  double reference_uncertainty() const override { return uncertainty_fn_ ? uncertainty_fn_() : uncertainty_; }
  // The problem solved (real form): a benchmark's limit rebuilds its arithmetic from it.
  const Problem<N>& problem() const { return real_; }
  // A numerical reference's uncertainty (relative to the state's scale), for verify's bounds.
  void set_reference_uncertainty(double u) { uncertainty_ = u; }
  // The same, known only once the reference is computed (a reference computed when first asked).
  void set_reference_uncertainty(std::function<double()> u) { uncertainty_fn_ = std::move(u); }

  std::vector<double> reference(double t) const override {
    const State<N> x = ref_(t);
    return std::vector<double>(x.begin(), x.end());
  }
  std::vector<std::vector<double>> reference_at(const std::vector<double>& times) const override {
    if (!batch_) return CaseRun::reference_at(times);
    std::vector<std::vector<double>> out;
    out.reserve(times.size());
    for (const State<N>& x : batch_(times)) out.emplace_back(x.begin(), x.end());
    return out;
  }
  // The reference at many sorted times at once (one solve where the reference is a solve).
  using BatchReference = std::function<std::vector<State<N>>(const std::vector<double>&)>;
  void set_batch_reference(BatchReference b) { batch_ = std::move(b); }

  SolveStatus solve_only(const Solver& solver, const SolverOptions& opt, Counters* counters) const override {
    const SolveResult<N> r = solve<N>(solver, real_, opt);
    if (counters) *counters = r.counters;
    return r.status;
  }

  ErrorRun run_error(const Solver& solver, const SolverOptions& opt) const override {
    ErrorRun e;
    const SolveResult<N> r = solve<N>(solver, real_, opt);
    e.status = r.status;
    e.message = r.message;
    e.counters = r.counters;
    if (r.status != SolveStatus::ok) return e;
    if (!ref_ && !batch_) {
      e.status = SolveStatus::not_applicable;
      e.message = "the case has no reference";
      return e;
    }
    // error_metrics' linf_rel with state_scale() as the scale: max |x - ref| / max |ref| over the
    // output grid, the same operations in the same order, one reference evaluation per output.
    const std::vector<double>& ts = real_.times;
    std::vector<State<N>> refs;
    if (batch_) refs = batch_(ts);
    double err = 0, ref_max = 0;
    for (std::size_t i = 0; i < ts.size(); ++i) {
      const State<N> y = batch_ ? refs[i] : ref_(ts[i]);
      const State<N>& x = r.states[i];
      for (int c = 0; c < N; ++c) {
        if (!(std::abs(x[c]) <= kMaxStateMagnitude)) {
          e.status = SolveStatus::failed;
          e.message = fmt::format("the solution diverged (|state| above {:.0e} or non-finite) by t = {:.6g} s",
                                  kMaxStateMagnitude, ts[i]);
          return e;
        }
        if (!(std::abs(y[c]) <= kMaxStateMagnitude))
          throw CaseInputError(
              fmt::format("the reference exceeds {:.0e} at t = {:.6g} s: the case's inputs are out of range",
                          kMaxStateMagnitude, ts[i]));
        err = std::max(err, std::abs(x[c] - y[c]));
        ref_max = std::max(ref_max, std::abs(y[c]));
      }
    }
    e.rel_linf = err / (ref_max > 0 ? ref_max : 1.0);
    return e;
  }

  RunOutput run(const Solver& solver, const SolverOptions& opt, bool complex_form,
                const std::vector<double>* times) const override {
    RunOutput out;
    if (complex_form && !has_complex_form()) {
      out.status = SolveStatus::not_applicable;
      out.message = "the case has no complex form";
      return out;
    }
    std::optional<Problem<N>> built;
    if (complex_form && !complex_) built = complex_builder_();
    const Problem<N>& base = complex_form ? (complex_ ? *complex_ : *built) : real_;
    const Problem<N>* pr = &base;
    Problem<N> custom;
    if (times) {
      if (!times->empty() && (times->front() < base.t0 || times->back() > real_.times.back()))
        throw CaseInputError("output times must lie within the case's interval");
      custom = base;
      custom.times = *times;
      pr = &custom;
    }
    SolveResult<N> r = solve<N>(solver, *pr, opt);
    out.status = r.status;
    out.message = r.message;
    out.counters = r.counters;
    if (r.status != SolveStatus::ok) return out;
    if (ref_) {
      Trajectory ref;
      ref.times = pr->times;
      ref.states = reference_at(pr->times);
      for (std::size_t i = 0; i < ref.states.size(); ++i)
        if (!within_range(ref.states[i]))
          throw CaseInputError(
              fmt::format("the reference exceeds {:.0e} at t = {:.6g} s: the case's inputs are out of range",
                          kMaxStateMagnitude, ref.times[i]));
      out.reference = std::move(ref);
    }
    out.numeric.times = pr->times;
    for (std::size_t i = 0; i < r.states.size(); ++i) {
      const auto& x = r.states[i];
      out.numeric.states.emplace_back(x.begin(), x.end());
      if (!within_range(out.numeric.states.back())) {
        out.status = SolveStatus::failed;
        out.message = fmt::format("the solution diverged (|state| above {:.0e} or non-finite) by t = {:.6g} s",
                                  kMaxStateMagnitude, pr->times[i]);
        out.numeric = {};
        out.reference.reset();
        return out;
      }
    }
    return out;
  }

 private:
  std::vector<std::string> names_;
  Problem<N> real_;
  std::optional<Problem<N>> complex_;
  ComplexBuilder complex_builder_;
  Reference ref_;
  BatchReference batch_;
  double rate_;
  double uncertainty_ = 0;
  std::function<double()> uncertainty_fn_;
};

class FunctionCase : public Case {
 public:
  using Builder = std::function<std::unique_ptr<CaseRun>(const ParamMap&)>;
  using Claims = std::function<std::vector<ClaimRecord>(const ParamMap&)>;
  using Figures = std::function<std::vector<Figure>(const ParamMap&)>;
  using Tables = std::function<std::vector<Table>(const ParamMap&)>;
  FunctionCase(CaseInfo info, std::vector<ParamSpec> params, Builder build, Claims claims = {}, Figures figures = {},
               Tables tables = {})
      : info_(std::move(info)),
        params_(std::move(params)),
        build_(std::move(build)),
        claims_(std::move(claims)),
        figures_(std::move(figures)),
        tables_(std::move(tables)) {}
  CaseInfo info() const override { return info_; }
  std::vector<ParamSpec> params() const override { return params_; }
  std::unique_ptr<CaseRun> build(const ParamMap& v) const override { return build_(v); }
  std::vector<ClaimRecord> claims(const ParamMap& v) const override {
    return claims_ ? claims_(v) : std::vector<ClaimRecord>{};
  }
  std::vector<Figure> figures(const ParamMap& v) const override {
    return figures_ ? figures_(v) : std::vector<Figure>{};
  }
  std::vector<Table> tables(const ParamMap& v) const override { return tables_ ? tables_(v) : std::vector<Table>{}; }
  std::optional<WorkPrecisionSetup> work_precision() const override {
    return work_precision_set_ ? work_precision_ : Case::work_precision();
  }
  std::vector<UnmeasuredStatement> unmeasured() const override { return unmeasured_; }
  // The paper's statements of the case that gyrobench does not measure.
  FunctionCase& with_unmeasured(std::vector<UnmeasuredStatement> u) {
    unmeasured_ = std::move(u);
    return *this;
  }
  // The case's own place in the work–precision study (none: not one of its cases).
  FunctionCase& with_work_precision(std::optional<WorkPrecisionSetup> w) {
    work_precision_ = std::move(w);
    work_precision_set_ = true;
    return *this;
  }

 private:
  std::optional<WorkPrecisionSetup> work_precision_;
  bool work_precision_set_ = false;
  std::vector<UnmeasuredStatement> unmeasured_;
  CaseInfo info_;
  std::vector<ParamSpec> params_;
  Builder build_;
  Claims claims_;
  Figures figures_;
  Tables tables_;
};

// with_unmeasured on a case being registered: out.push_back(with_unmeasured(std::make_unique<
// FunctionCase>(...), statements)).
inline std::unique_ptr<FunctionCase> with_unmeasured(std::unique_ptr<FunctionCase> c,
                                                     std::vector<UnmeasuredStatement> u) {
  c->with_unmeasured(std::move(u));
  return c;
}

}  // namespace gyro
