// A sweep folder's files (sweep.hpp says what each holds): the append-only shards, the locks that
// keep one run writing at a time, and the resume's check of every block record against its shard.
#pragma once

#include "gyrobench/sweeps/sweep.hpp"

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gyro::sweep_detail {

std::string shard_name(const char* kind, int rank);

// An append-only shard, written by one rank (its threads under the engine's lock).  It is
// opened at its current end: the resume has cut it to what checks, and nothing ever grows it
// except the appends.
class Shard {
 public:
  explicit Shard(const std::filesystem::path& p);
  ~Shard();
  Shard(const Shard&) = delete;
  Shard& operator=(const Shard&) = delete;
  long size() const { return size_; }
  // Appends and flushes; returns the file's length after it.
  long append(const std::string& text);

 private:
  std::filesystem::path path_;
  std::FILE* f_ = nullptr;
  long size_ = 0;
};

// A rank's share of the folder's rank lock (ranks.lock, shared): held while the rank may write,
// so that a new run can tell that ranks of an earlier one (a killed mpirun's) still write.
class RankLock {
 public:
  RankLock(const std::filesystem::path& dir, int rank);
  ~RankLock();
  RankLock(const RankLock&) = delete;
  RankLock& operator=(const RankLock&) = delete;

 private:
  int fd_ = -1;
};

// What the folder's block records say once checked: every done block, their groups, and the
// records that did not check (their blocks run again).
struct Resumed {
  std::vector<bool> done;
  std::map<long, SweepGroup> groups;  // of every done block
  long count = 0;
  long rejected = 0;
  std::string first_rejected;  // "blocks-00000.jsonl line 4: ...", empty if none
};

// Rank 0, before any rank writes: reads every blocks-R.jsonl, checks each record (its digest, the
// sweep's identity, the block's place in the job, its byte range and digest in samples-R.jsonl,
// not a block already done) and rewrites every shard pair to hold exactly the records that check
// and their sample lines, each sample once.  A shard is only ever cut or rewritten whole, never
// padded.  `identity` is digest_of the sweep's settings.
Resumed check_and_compact(const SweepJob& job, long nblocks, const std::filesystem::path& dir,
                          const std::string& identity);

// The record's digest (digest_of its line with `digest` empty).
std::string record_digest(SweepBlock b);

}  // namespace gyro::sweep_detail
