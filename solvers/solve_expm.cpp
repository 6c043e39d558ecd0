// The exact propagator for piecewise-constant-coefficient systems.
//
// On a segment, x' = A x + G z with z' = F z (z generates the inputs: constants, ramps,
// sinusoids).  The augmented state y = (x, z) obeys y' = M y with the block-triangular
//   M = [ A  G ]
//       [ 0  F ],
// so y(t + h) = exp(M h) y(t) exactly (Van Loan, "Computing integrals involving the matrix
// exponential", IEEE TAC 23, 1978).  One matrix exponential per segment and distinct output
// step; each output is then a matrix–vector product x ← Φ x + Γ z, z ← Ψ z.
//
// Its segments, their balancing and the workspace that holds them: expm_segment.hpp; the march
// over them, part by part: expm_propagator.hpp.
//
// Where the segment is two complex equations with constant, ramp and rotating inputs (the
// vertical's real and complex forms), the step's Φ, Γ, Ψ come in closed form instead
// (solvers/closed_form_step.hpp): no augmented matrix, no Padé, no balancing.
#include "expm_propagator.hpp"
#include "gyrobench/solvers/timeline.hpp"
#include "solver_impl.hpp"

#include <memory>

namespace gyro::detail {

using namespace expm;

template <int N>
SolveResult<N> solve_expm(const Problem<N>& p, const SolverOptions& /*opt*/) {
  SolveResult<N> res;
  if (!p.lti) {
    res.status = SolveStatus::not_applicable;
    res.message = p.lti_absent_reason;
    return res;
  }
  // Segments are built and prepared one at a time, in order: memory does not grow with their
  // number.  Consecutive segments with the same coefficients (a track's straight stretch at
  // constant speed: the same A, G, F and start of the generators) share their exponentials.
  // Their matrices live in the thread's workspace, kept from one solve to the next with the
  // capacity of their buffers: a solve of few outputs pays no allocation for them (a nested solve
  // on the same thread, should a segment's builder run one, gets its own).
  thread_local Workspace<N> shared;
  std::unique_ptr<Workspace<N>> own;
  Workspace<N>& ws = shared.busy ? *(own = std::make_unique<Workspace<N>>()) : shared;
  const BusyFlag busy(ws.busy);
  ExpmPropagator<N> propagator(*p.lti, ws, res.counters);
  propagator.start(p.t0);
  walk_timeline<N>(
      p, res.states,
      [&](State<N>& x, double a, double b, const double* ot, std::size_t n_out, State<N>* ox) {
        propagator.advance(x, a, b, ot, n_out, ox);
      },
      &res.counters);
  return res;
}

#define GYRO_INST(n) template SolveResult<n> solve_expm<n>(const Problem<n>&, const SolverOptions&);
GYRO_FOR_EACH_DIM(GYRO_INST)
#undef GYRO_INST

}  // namespace gyro::detail
