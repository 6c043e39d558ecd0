// The sweep engine: N samples, keyed by index, run in blocks over ranks × threads, their results
// combined into per-group distributions that do not depend on the split.
//
//   - Samples are keyed by index.  A sample's inputs come from its index alone (a seed, a grid
//     point), so sample i is the same computation on every rank and thread count.
//   - The samples are cut into blocks of block_size; the ranks' threads take the blocks still to
//     run from one counter shared by every rank (SweepComm's tickets: an MPI atomic under MPI), so
//     a faster core or node takes more of them.  Which rank runs a block changes from run to run;
//     what it computes, and so the summary, does not.
//   - Each group's distribution (SweepStat: counts over log10 bins, extremes with the index that
//     reached them) combines by integer addition and min/max — associative and commutative, so
//     every split gives the same bits.  No floating sum is formed.
//   - With an output folder, each rank appends its samples to samples-R.jsonl and, once a block's
//     samples are written, the block's record to blocks-R.jsonl: its byte range in the sample
//     shard, the digest of those bytes, the sweep's identity (the digest of its settings, which
//     name every input file by its digest) and the record's own digest.  A block is done when its
//     record is there and checks against its shard.  --resume checks every record, keeps the
//     blocks that check and rewrites the shards to hold them alone (a record that does not check:
//     its block runs again), so after any kill, cut, deletion or corruption the sample set is
//     complete and each sample in it once.  The ranks may be fewer or more than the first run's.
//     Memory per rank is a block per thread plus the groups' distributions, whatever N is.
//   - One run writes a folder at a time: rank 0 holds sweep.lock for the run and every rank holds
//     ranks.lock shared; a second run is refused at once, naming the holder.
//   - A sample that throws is a failed record with the message, never a lost sweep.
//
// MPI is not known here: the ranks talk through SweepComm (SerialComm for one process; the program
// gives an MPI one when it is built with MPI and runs under mpirun).
#pragma once

#include "gyrobench/ode/error.hpp"
#include "gyrobench/results/records.hpp"

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gyro {

class SweepComm {
 public:
  virtual ~SweepComm() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Collective: every rank's text at rank 0, in rank order; an empty vector elsewhere.
  virtual std::vector<std::string> gather(const std::string& text) = 0;
  // Collective: rank 0's text on every rank.
  virtual std::string broadcast(const std::string& text) = 0;
  // Stops every rank at once (a rank that cannot go on while the others wait in a collective);
  // alone, it returns and the caller's error ends the process.
  virtual void abort(int /*code*/) {}
  // A counter shared by every rank, for the blocks' dynamic share-out: open_tickets (collective)
  // sets it to 0; next_ticket returns its value and adds 1, atomically over all ranks (called by
  // one thread of a rank at a time); close_tickets (collective) ends it.
  virtual void open_tickets() = 0;
  virtual long next_ticket() = 0;
  virtual void close_tickets() = 0;
};

class SerialComm : public SweepComm {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::vector<std::string> gather(const std::string& text) override { return {text}; }
  std::string broadcast(const std::string& text) override { return text; }
  void open_tickets() override { ticket_ = 0; }
  long next_ticket() override { return ticket_++; }
  void close_tickets() override {}

 private:
  long ticket_ = 0;
};

// A sweep folder that cannot be used (not ours, another sweep's, unreadable shards): one line.
class SweepFolderError : public InputError {
 public:
  using InputError::InputError;
};

struct SweepJob {
  long samples = 0;
  long block_size = 1000;
  std::vector<std::string> outputs;  // every name a sample may measure, in order
  std::function<long(long index)> group_of = [](long) { return 0L; };
  std::function<std::vector<std::pair<std::string, double>>(long group)> group_inputs;  // optional
  std::function<SweepSample(long index)> sample;  // its failure, or an exception: a failed record
};

struct SweepOutput {
  std::filesystem::path dir;  // empty: no shards (the summary only)
  std::string settings;       // the sweep's settings as text (sweep.json): a resume must match them
  bool resume = false;
};

struct SweepResult {
  std::vector<SweepGroup> groups;  // rank 0: every group, by group number; empty elsewhere
  long blocks = 0, resumed_blocks = 0;
  long rejected_records = 0;   // rank 0, on --resume: block records that did not check (run again)
  std::string first_rejected;  // the first of them, where and why
};

// Rank 0's hold on a sweep folder for the whole run (sweep.lock, exclusive).  Holds nothing when
// the sweep has no folder.
class SweepFolderLock {
 public:
  SweepFolderLock() = default;
  explicit SweepFolderLock(int fd) : fd_(fd) {}
  SweepFolderLock(SweepFolderLock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  SweepFolderLock& operator=(SweepFolderLock&& o) noexcept;
  SweepFolderLock(const SweepFolderLock&) = delete;
  SweepFolderLock& operator=(const SweepFolderLock&) = delete;
  ~SweepFolderLock();
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

// The folder's state as rank 0 leaves it before the work: created (a new sweep; its settings
// written to sweep.json), or holding this sweep (resume); locked for this run until the returned
// lock is dropped.  Throws SweepFolderError if it is a file, is not empty and holds no sweep,
// holds a sweep without --resume, holds another sweep's settings, or is in use by another run
// (its rank 0, or ranks an earlier run left running).  Nothing is created in a folder not ours.
[[nodiscard]] SweepFolderLock prepare_sweep_folder(const SweepOutput& out);

// Runs the job on this rank with `threads` threads (collective: every rank calls it).  The folder
// must have been prepared by rank 0 (prepare_sweep_folder) before.  Throws SweepFolderError for
// shards it cannot read or write.
SweepResult run_sweep(const SweepJob& job, int threads, SweepComm& comm, const SweepOutput& out, bool progress = true);

// The exact combinations the engine uses (exposed for tests): one value into a distribution, and
// two distributions or groups into one.
void add_value(SweepStat& s, double v, long index);
void merge_into(SweepStat& into, const SweepStat& from);
void merge_into(SweepGroup& into, const SweepGroup& from);

}  // namespace gyro
