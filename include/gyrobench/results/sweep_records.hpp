// The results schema's sweep records (part of records.hpp, which includes it): a sweep's sample,
// an output's distribution over a group, a group, a block of a shard and the sweep's summary.
#pragma once

#include "gyrobench/ode/counters.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace gyro {

// One sample of a sweep: its index (the sweep's order, whatever the thread or rank count), the
// group it belongs to (a grid point of a design sweep; 0 for one group), the inputs that made it
// (a seed, a grid point), what it measured, its work, or why it failed.  Stored one per line
// (JSON Lines) in a sweep's shards.
struct SweepSample {
  long index = 0;
  long group = 0;
  std::vector<std::pair<std::string, double>> inputs;   // e.g. ("seed", 7), ("s_nu", 1.73)
  std::vector<std::pair<std::string, double>> outputs;  // e.g. ("rel_linf", 3e-14), ("B", 1.13)
  Counters counters;
  std::string failure;  // empty: the sample ran
};

// The distribution of one output over a group's samples, combined exactly: the extremes with the
// index of the sample that reached them (a tie goes to the lower index) and counts over bins of
// log10(value), 50 to a decade.  Counts, minima and maxima combine in any order to the same bits,
// so the summary does not depend on how the samples were split over ranks, threads or blocks.
struct SweepStat {
  std::string name;
  long count = 0;
  double min = 0, max = 0;        // meaningful when count > 0
  long argmin = -1, argmax = -1;  // sample indices
  long non_positive = 0;          // values <= 0, outside the histogram (counted below its first bin)
  std::map<int, long> histogram;  // bin k: [10^(k/50), 10^((k+1)/50))
};

// One group of a sweep (a design sweep's grid point; the whole sweep for a Monte Carlo): its
// inputs, how many samples ran and failed (the first failure by index), each output's
// distribution and the summed work.
struct SweepGroup {
  long group = 0;
  std::vector<std::pair<std::string, double>> inputs;
  long samples = 0, failed = 0;
  long first_failed = -1;  // sample index
  std::string first_failure;
  std::vector<SweepStat> outputs;
  Counters work;  // summed over the group's samples
};

// A block of a sweep as its shard records it: samples [first, first + count), done, their groups'
// distributions, and where the block's sample lines lie in the rank's sample shard with their
// digest.  A block is done when this record is in the block index and checks: its own digest
// (over the record with `digest` empty), the sweep's identity, and its byte range and digest
// against the sample shard.  A record that does not check is not done; its block runs again.
struct SweepBlock {
  long block = 0, first = 0, count = 0;
  long samples_begin = 0, samples_end = 0;  // byte range [begin, end) in the sample shard
  std::string samples_digest;               // digest_of those bytes
  std::string sweep;                        // digest_of the sweep's settings (sweep.json): whose block
  std::string digest;                       // digest_of the record's line written with this field empty
  std::vector<SweepGroup> groups;
};

// What a sweep stores as its summary (summary.json, --json): which sweep, on what, its settings,
// the summary numbers and every group.  Nothing in it depends on the ranks or threads it ran on.
struct SweepDocument {
  std::string sweep;                                    // "ballistic-grid", "monte-carlo", "case"
  std::string case_id, solver;                          // monte-carlo, case
  long samples = 0;                                     // in all
  std::vector<std::pair<std::string, double>> summary;  // e.g. ("max_rel_linf", ...)
  std::vector<SweepGroup> groups;
};

}  // namespace gyro
