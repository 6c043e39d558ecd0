// A study of one case file (gyrobench study F --out DIR): what the instrument does on the
// manoeuvre, and what it costs to compute.
//
//   - the deviations against time: α, β, γ, δ by the case's exact reference (expm), in arc
//     minutes, and their largest values;
//   - Roitenberg §7: the ballistic deviation W = w1 − w* (7.9), (7.12) along the track, beside
//     Bulgakov's worst-case bound W_m(∞) = 2 B v_m / sqrt(gR) (7.37) for the track's velocities:
//     W depends on the velocity's changes only (7.16), so every velocity of the track lying in a
//     circle of radius v_m (the smallest such circle, at least half the largest velocity change)
//     is Bulgakov's |v| ≤ v_m about that circle's centre; the bound holds from a settled start
//     (W = Θ = 0, `[initial] settled = true`);
//   - every solver's work against the error it reaches on this case (rtol or dt ladders), from
//     which the report picks the cheapest to each accuracy target (CPU time and RHS evaluations).
#pragma once

#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/results/records.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace gyro {

struct StudyOptions {
  std::vector<double> targets = {1e-6, 1e-10};  // relative linf error to reach
  std::vector<const Solver*> solvers;           // the solvers studied (none: the study has no work rows)
  int repetitions = 5;                          // timed batches per rung (the median is kept)
  double min_batch_seconds = 2e-3;              // a timed batch is at least this much CPU time
  std::function<void(const std::string&)> progress;
};

// The smallest circle holding every point (x, y): its radius (Welzl's algorithm, iterative).
double enclosing_circle_radius(const std::vector<std::array<double, 2>>& points);

// What the vertical does on the case's manoeuvre, from its solution x at the output times (the
// exact propagator's): the largest |alpha|, |beta|, |gamma|, |delta| and tilt |alpha + i beta|
// (rad); the track's velocities (the largest speed and change, v_m: the smallest circle holding
// them); §7's ballistic deviation W along x and Bulgakov's W_m(inf) (7.37) for v_m, unless the
// case has no speed term or is over-damped (no_bound says why).  `series`: also alpha, beta and
// |W| against time, in arc minutes.
struct Deviations {
  double max_alpha = 0, max_beta = 0, max_gamma = 0, max_delta = 0, max_tilt = 0, t_tilt = 0;
  double max_speed = 0, largest_velocity_change = 0, v_m = 0;  // m/s
  std::optional<double> W_m_inf;                               // rad
  double B = 0, max_W = 0, t_W = 0, start_W = 0;               // (7.38); rad, s, rad
  std::string no_bound;
  Series alpha, beta, W;
};
Deviations deviations_of(const CaseFileSpec& spec, const Trajectory& x, bool series);

// Runs the study.  Throws CaseInputError for a case it cannot study (an unknown solver name).
StudyDocument run_study(const CaseFileSpec& spec, const StudyOptions& options = {});
// A recorded track's part of a study (study_track.cpp): the summary of what was read as the table
// "track", the speed and the course against time (figures track-speed, track-course), and the
// path (track-path) where the log has positions.  Nothing for a manoeuvre of segments.
void add_track_to_study(const CaseFileSpec& spec, StudyDocument& doc);

}  // namespace gyro
