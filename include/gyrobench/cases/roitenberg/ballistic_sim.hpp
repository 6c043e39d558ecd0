// The worst-case manoeuvre of Roitenberg §7 simulated by expm on (7.7), for sweeps.
#pragma once

namespace gyro {

struct WorstCasePoint {
  double B;             // (7.38)
  double D;             // (7.34)
  double Wm_formula;    // (7.37), rad
  double Wm_simulated;  // |W| after N reversals by expm, rad
};

// Throws CaseInputError outside kr > s²/4.  Thread-safe: every call builds its own problem.
WorstCasePoint worst_case_point(double s_nu, double kr_nu2, double vm, int reversals);

}  // namespace gyro
