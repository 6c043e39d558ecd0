// What the two ballistic cases share (r7-worst-case, r9-short-period): their parameters read
// into a worst-case setup, the run against the Duhamel solution, the simulated worst case.
#pragma once

#include "gyrobench/verify/case.hpp"

#include "gyrobench/models/worst_case_manoeuvre.hpp"

#include <memory>
#include <string>
#include <vector>

namespace gyro::ballistic_case {

using Setup = roitenberg::WorstCaseSetup;

inline const std::vector<std::string> kGeoNames = {"alpha1", "beta1", "gamma1", "delta1"};

// The parameters of r7-worst-case, with their defaults and domains.
std::vector<ParamSpec> worst_case_params();

// The parameters of r7-worst-case (defaults merged in) as a setup; CaseInputError with the
// parameter's name outside the ranges where the analysis is finite.
Setup setup(const ParamMap& v);

// |W(T)| after the N-reversal manoeuvre, by the exact reference on (7.7) (the larger of
// without and with a final reversal at T).
double simulated_worst(const Setup& s, int N);

// The run: (7.7) along the worst-case manoeuvre for evaluation at s.T, from the no-deviation
// state, against the Duhamel solution (7.19).
std::unique_ptr<CaseRun> worst_case_run(const Setup& s, int n_out);

}  // namespace gyro::ballistic_case
