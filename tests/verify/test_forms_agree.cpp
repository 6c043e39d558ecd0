// The real form (2.12) and the complex form (6.3)/(7.1) are the same system written twice,
// independently (vertical_model.cpp).  Through a solver whose arithmetic is fixed in advance
// (expm, fixed-step rk4 and ABM at the same dt) they must agree to rounding: 1e-13 relative to
// the case's state magnitude.  Adaptive solvers choose their steps from error estimates, and a
// last-bit difference between the forms can flip an accept/reject decision (seen on the
// multi-segment r6-schuler: 8e-13); for them the forms must agree to their accuracy rule,
// kAdaptiveTol at rtol kAdaptiveRtol.
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/verify/verify.hpp"

#include <gtest/gtest.h>

using namespace gyro;

TEST(Forms, RealAndComplexAgreeOnEveryCase) {
  double worst_fixed = 0;
  for (const auto& c : case_list()) {
    auto run = build_case(*c);
    if (!run->has_complex_form()) continue;  // Merkin's cases have no complex form
    const double scale = run->state_scale();
    for (const auto& s : solver_list()) {
      SolverOptions o;
      o.rtol = kAdaptiveRtol;
      o.atol = 1e-10 * scale;
      o.dt = dt_ladder(*run).back();
      const RunOutput a = run->run(s, o, false);
      const RunOutput b = run->run(s, o, true);
      ASSERT_EQ(a.status, SolveStatus::ok) << c->info().id << " " << s.id << ": " << a.message;
      ASSERT_EQ(b.status, SolveStatus::ok) << c->info().id << " " << s.id << ": " << b.message;
      double d = 0;
      for (std::size_t i = 0; i < a.numeric.states.size(); ++i)
        for (std::size_t k = 0; k < a.numeric.states[i].size(); ++k)
          d = std::max(d, std::abs(a.numeric.states[i][k] - b.numeric.states[i][k]));
      const double tol = s.kind == SolverKind::adaptive ? kAdaptiveTol : kFormsTol;
      EXPECT_LE(d / scale, tol) << c->info().id << " with " << s.id;
      if (s.kind != SolverKind::adaptive) worst_fixed = std::max(worst_fixed, d / scale);
    }
  }
  std::printf("largest real/complex difference, expm and fixed-step: %.2e relative\n", worst_fixed);
}
