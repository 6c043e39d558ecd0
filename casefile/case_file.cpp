// Case files, the case: a CaseFileSpec (spec.cpp reads it) as a Case of Roitenberg's
// vertical (2.12) whose reference is the exact propagator.
#include "gyrobench/casefile/case_file.hpp"

#include "reader.hpp"

#include "gyrobench/models/vertical_model.hpp"
#include "gyrobench/verify/problem_case.hpp"
#include "gyrobench/verify/reference_solvers.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace gyro {

namespace fs = std::filesystem;
using roitenberg::State4;
using roitenberg::VerticalParams;

namespace {

// A case file's case: no parameters (the file holds them), expm as its reference.
class FileCase : public FunctionCase {
 public:
  FileCase(CaseInfo info, Builder build) : FunctionCase(std::move(info), {}, std::move(build)) {}
  const Solver* reference_solver() const override { return &gyro::reference_solver(ReferenceKind::exact); }
};

}  // namespace

LoadedCase make_file_case(const CaseFileSpec& spec) {
  if (spec.gyroframe) return case_file_detail::make_gyroframe_file_case(spec);
  const VerticalParams p = spec.instrument;
  const auto m = spec.manoeuvre;
  const State4 x0 = spec.x0;
  const std::vector<double> times = uniform_times(m->t0(), spec.t_end, spec.intervals);
  // The fastest rate of the problem, for the fixed-step solvers' dt ladder: the instrument's
  // own plus the fastest forcing (rolling frequency, turn rate) of any segment.
  // A piece of a few steps is not in the asymptotic range of a fixed-step method (a track's 5 s
  // samples against dt = 0.2/rate = 4 s), and a multistep method restarts on every piece with
  // its start-up steps: the ladder's coarsest step is at most a twentieth of the shortest
  // segment, so that the start-up is a small and shrinking part of every piece.
  double forcing = 0, shortest = std::numeric_limits<double>::infinity();
  for (const auto& seg : m->segments()) {
    forcing = std::max(forcing, seg.roll_freq + std::abs(seg.turn_rate));
    shortest = std::min(shortest, seg.duration);
  }
  const double rate = std::max(std::sqrt(p.k * p.r) + p.s + forcing, std::isfinite(shortest) ? 4.0 / shortest : 0.0);
  auto build = [p, m, x0, times, rate](const ParamMap&) -> std::unique_ptr<CaseRun> {
    // The reference is the exact propagator on the run's own problem at other times: its
    // functions reach that problem through `own`, set once the run holds it, rather than each
    // holding a copy (a recorded track's breakpoints are 8 MB a copy per 10^6 samples), and the
    // complex form is built only when a run asks for it.
    auto own = std::make_shared<const Problem<4>*>(nullptr);
    auto solve_at = [own](std::vector<double> ts) {
      Problem<4> at = **own;
      at.times = std::move(ts);
      const SolveResult<4> r = solve_reference(ReferenceKind::exact, at);
      if (r.status != SolveStatus::ok) throw CaseInputError("the case file's reference failed: " + r.message);
      return r.states;
    };
    // At any t: from t0 to t (cheap: one exponential per segment crossed).
    auto reference = [own, solve_at](double t) {
      const double t0 = (*own)->t0;
      return solve_at(t > t0 ? std::vector<double>{t} : std::vector<double>{t0}).back();
    };
    auto complex = [p, m, x0, times] { return roitenberg::make_problem(p, m, x0, times, roitenberg::Form::complex); };
    auto run = std::make_unique<ProblemCaseRun<4>>(std::vector<std::string>{"alpha", "beta", "gamma", "delta"},
                                                   roitenberg::make_problem(p, m, x0, times, roitenberg::Form::real),
                                                   ProblemCaseRun<4>::ComplexBuilder(complex), reference, rate);
    *own = &run->problem();
    // At many times: one solve (a huge track's reference at its outputs, not one solve each).
    run->set_batch_reference(solve_at);
    return run;
  };
  LoadedCase out;
  out.c = std::make_unique<FileCase>(spec.info, build);
  out.solvers = spec.solvers;
  out.inputs = spec.inputs;
  return out;
}

LoadedCase parse_case_file(std::string_view text, const std::string& name, const fs::path& base) {
  return make_file_case(parse_case_spec(text, name, base));
}

LoadedCase load_case_file(const fs::path& file) {
  LoadedCase c = make_file_case(load_case_spec(file));
  c.file = file;
  return c;
}

}  // namespace gyro
