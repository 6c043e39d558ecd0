// The order rule's grid (verify_order.cpp; docs/verification-rules.md): the pieces of a case's
// time line between its restarts, the length they share, the coarsest rung made a whole fraction
// of it, and the output grid every rung divides.  Private to verify/.
#pragma once

#include "gyrobench/verify/case.hpp"

#include <utility>
#include <vector>

namespace gyro::detail {

// The pieces' lengths: [t0, first restart], ..., [last restart, last output time].
std::vector<std::pair<double, double>> pieces(const CaseRun& run);

struct OrderGrid {
  std::vector<double> times;
  double spacing = 0;
  double remainder_share = 0;  // of the span, in the pieces' last (shorter) intervals
};

// The length nearly all of the span's pieces share (a track's sample interval), or 0 where no
// length covers 90% of the span: pieces within one part in 1e9 of each other count as one length.
double common_piece_length(const std::vector<std::pair<double, double>>& ps, double span);

// The coarsest rung: `D0` by the declared order, made a whole fraction of the pieces' common
// length where they share one (a track's samples): each piece then holds whole steps of every
// rung, and no remainder interval, where honest placements of steps differ, mixes into the fit
// (odeint's abm5 on turning-circle's 5 s pieces: 4.83, 4.72, 4.78 with 16% of the span in
// remainders, 5.00, 5.00, 4.99 without).
double coarsest_rung(double L, double D0);

// The grid the order runs output on: each piece cut at a + i·spacing, the spacing a whole number
// of the coarsest rung D less one part in 1e9.  L: the pieces' common length
// (common_piece_length), 0 where they share none.
OrderGrid order_grid(const CaseRun& run, const std::vector<std::pair<double, double>>& ps, double D, double L);

}  // namespace gyro::detail
