// A design sweep of a user's instrument (gyrobench sweep case): a case file's Roitenberg vertical
// over a grid of 1 or 2 of its [instrument] parameters (s, damping_time_min, k, r,
// free_period_min), each grid point solved on the file's manoeuvre, and per point what the
// designer reads off: the largest tilt |alpha + i beta|, |alpha|, |beta|, §7's largest ballistic
// deviation |W| beside Bulgakov's W_m(inf) (7.37) for the track's velocities (Deviations of
// study.hpp), in arc minutes.
//
// Manoeuvres: the file's own [manoeuvre] (one sample per point), or with `manoeuvres` = M > 0 the
// first M draws of the file's [random_manoeuvre] (draw_manoeuvre) at every point — the same M
// manoeuvres at each point (common random numbers), so two designs are compared on the same
// seas.  A point's distribution is then over its M manoeuvres.
//
// Every grid point is built and checked when the sweep is made (a value the file's rules refuse is
// a CaseFileError naming the point), before any work; samples are keyed by index: sample i is
// grid point i / samples_per_point on draw i % samples_per_point.
#pragma once

#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/results/records.hpp"
#include "gyrobench/solvers/solvers.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace gyro {

// key = lo:hi:n — n values from lo to hi, evenly spaced (n = 1: lo, with hi = lo).
struct DesignAxis {
  std::string key;
  double lo = 0, hi = 0;
  int n = 1;
  double at(int i) const { return n == 1 ? lo : lo + (hi - lo) * i / (n - 1); }
};

struct DesignSweep {
  std::string case_id, file;
  std::vector<CaseFileSpec::Input> inputs;  // every file read (the case file, its track) with its digest
  std::vector<DesignAxis> axes;
  std::vector<CaseFileSpec> points;  // row-major: the last axis fastest
  const Solver* solver = nullptr;
  long samples_per_point = 1;
  bool random = false;  // draws of the file's [random_manoeuvre] (else its own [manoeuvre])
  long samples() const { return static_cast<long>(points.size()) * samples_per_point; }
};

// Reads the case file and builds every grid point.  Throws CaseFileError (the file, a point's
// value) or CaseInputError (the axes: 1 or 2, no quantity twice, n from 1 to 10000; a gyroframe
// file; manoeuvres > 0 in a file without [random_manoeuvre]).  `solver` outlives the sweep.
DesignSweep make_design_sweep(const std::filesystem::path& file, const std::vector<DesignAxis>& axes,
                              const Solver& solver, long manoeuvres = 0);

// The outputs every sample measures, in order.
const std::vector<std::string>& design_outputs();
// The grid point's parameters (the axes' keys and values).
std::vector<std::pair<std::string, double>> design_point_inputs(const DesignSweep& d, long group);
// Sample `index`'s grid point on its manoeuvre (the file's, or its draw).
CaseFileSpec design_sample_spec(const DesignSweep& d, long index);
// One sample: its grid point solved and its deviations; a failed solve is the sample's failure.
// On a drawn manoeuvre its inputs add `manoeuvre_draw` (the draw number, from 0).
SweepSample design_sample(const DesignSweep& d, long index);

}  // namespace gyro
