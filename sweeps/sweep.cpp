// The sweep engine (see sweep.hpp): blocks over ranks and threads, exact combination of the
// distributions, shards as JSON Lines and their resume.
#include "gyrobench/sweeps/sweep.hpp"

#include "sweep_folder.hpp"

#include "gyrobench/results/digest.hpp"
#include "gyrobench/results/json.hpp"
#include "gyrobench/verify/parallel.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>

namespace gyro {

using namespace sweep_detail;

namespace {

void add_counters(Counters& into, const Counters& c) {
  into.rhs_evals += c.rhs_evals;
  into.jacobian_evals += c.jacobian_evals;
  into.steps_accepted += c.steps_accepted;
  into.steps_rejected += c.steps_rejected;
  into.matrix_exponentials += c.matrix_exponentials;
}

int bin_of(double v) { return static_cast<int>(std::floor(50 * std::log10(v))); }

}  // namespace

void add_value(SweepStat& s, double v, long index) {
  if (s.count == 0 || v < s.min || (v == s.min && index < s.argmin)) {
    s.min = v;
    s.argmin = index;
  }
  if (s.count == 0 || v > s.max || (v == s.max && index < s.argmax)) {
    s.max = v;
    s.argmax = index;
  }
  ++s.count;
  if (v > 0)
    ++s.histogram[bin_of(v)];
  else
    ++s.non_positive;
}

void merge_into(SweepStat& into, const SweepStat& from) {
  if (from.count == 0) return;
  if (into.name.empty()) into.name = from.name;
  if (into.count == 0 || from.min < into.min || (from.min == into.min && from.argmin < into.argmin)) {
    into.min = from.min;
    into.argmin = from.argmin;
  }
  if (into.count == 0 || from.max > into.max || (from.max == into.max && from.argmax < into.argmax)) {
    into.max = from.max;
    into.argmax = from.argmax;
  }
  into.count += from.count;
  into.non_positive += from.non_positive;
  for (const auto& [bin, n] : from.histogram) into.histogram[bin] += n;
}

void merge_into(SweepGroup& into, const SweepGroup& from) {
  into.group = from.group;
  into.samples += from.samples;
  if (from.failed > 0 && (into.failed == 0 || from.first_failed < into.first_failed)) {
    into.first_failed = from.first_failed;
    into.first_failure = from.first_failure;
  }
  into.failed += from.failed;
  for (const auto& s : from.outputs) {
    auto it =
        std::find_if(into.outputs.begin(), into.outputs.end(), [&](const SweepStat& x) { return x.name == s.name; });
    if (it == into.outputs.end()) {
      into.outputs.push_back(SweepStat{});
      it = into.outputs.end() - 1;
      it->name = s.name;
    }
    merge_into(*it, s);
  }
  add_counters(into.work, from.work);
}

namespace {

// The done blocks of a resumed sweep, the same on every rank.  Rank 0 checks every record and
// leaves every shard holding what checks before any rank opens one; the done blocks reach the
// other ranks as a string of 0 and 1.
Resumed resumed_blocks(const SweepJob& job, long nblocks, const SweepOutput& out, const std::string& identity,
                       SweepComm& comm, SweepResult& res) {
  Resumed resumed;
  std::string done;
  if (comm.rank() == 0) {
    resumed = check_and_compact(job, nblocks, out.dir, identity);
    res.rejected_records = resumed.rejected;
    res.first_rejected = resumed.first_rejected;
    for (const bool d : resumed.done) done += d ? '1' : '0';
  }
  done = comm.broadcast(done);
  if (comm.rank() != 0) {
    resumed.done.assign(static_cast<std::size_t>(nblocks), false);
    for (std::size_t b = 0; b < done.size() && b < resumed.done.size(); ++b) resumed.done[b] = done[b] == '1';
    resumed.count = std::count(done.begin(), done.end(), '1');
  }
  return resumed;
}

// Sample i; its failure set where the job threw, or gave an output that is not finite or not
// one of the sweep's.
SweepSample checked_sample(const SweepJob& job, long i) {
  SweepSample s;
  try {
    s = job.sample(i);
  } catch (const std::exception& e) {
    s = SweepSample{};
    s.failure = e.what();
  }
  s.index = i;
  s.group = job.group_of(i);
  for (const auto& [name, v] : s.outputs)
    if (s.failure.empty() && !std::isfinite(v)) s.failure = fmt::format("output {} is not finite", name);
  if (s.failure.empty())
    for (const auto& o : s.outputs)
      if (std::find(job.outputs.begin(), job.outputs.end(), o.first) == job.outputs.end())
        s.failure = fmt::format("output {} is not one of the sweep's", o.first);
  return s;
}

// A sample into its group's distributions: a failed one counted (the first kept), its outputs
// dropped.
void tally(std::map<long, SweepGroup>& groups, const SweepJob& job, SweepSample& s) {
  SweepGroup& g = groups[s.group];
  g.group = s.group;
  if (g.outputs.empty())
    for (const auto& name : job.outputs) g.outputs.push_back(SweepStat{name, 0, 0, 0, -1, -1, 0, {}});
  ++g.samples;
  if (!s.failure.empty()) {
    if (g.failed++ == 0) {
      g.first_failed = s.index;
      g.first_failure = s.failure;
    }
    s.outputs.clear();
  }
  for (const auto& o : s.outputs)
    add_value(*std::find_if(g.outputs.begin(), g.outputs.end(), [&](const SweepStat& x) { return x.name == o.first; }),
              o.second, s.index);
  add_counters(g.work, s.counters);
}

// Every rank's groups to rank 0, combined there (exactly: any order gives the same bits), into
// res.groups on rank 0.
void combine(const SweepJob& job, std::map<long, SweepGroup>& total, SweepComm& comm, SweepResult& res) {
  std::map<long, SweepGroup> merged;
  if (comm.size() == 1) {  // one rank: its groups are the total, without a JSON round trip to itself
    merged = std::move(total);
  } else {
    std::string mine_text;
    {
      std::vector<SweepGroup> v;
      for (auto& [id, g] : total) v.push_back(std::move(g));
      SweepDocument d;
      d.groups = std::move(v);
      mine_text = sweep_document_json(d);
    }
    const std::vector<std::string> all = comm.gather(mine_text);
    if (comm.rank() != 0) return;
    for (std::size_t r = 0; r < all.size(); ++r)
      for (const auto& g : parse_sweep_document(all[r], fmt::format("rank {}'s groups", r)).groups)
        merge_into(merged[g.group], g);
  }
  for (auto& [id, g] : merged) {
    if (job.group_inputs) g.inputs = job.group_inputs(id);
    res.groups.push_back(std::move(g));
  }
}

}  // namespace

SweepResult run_sweep(const SweepJob& job, int threads, SweepComm& comm, const SweepOutput& out, bool progress) {
  const int rank = comm.rank();
  const long bs = std::max(1L, job.block_size);
  const long nblocks = (job.samples + bs - 1) / bs;
  SweepResult res;
  res.blocks = nblocks;
  Resumed resumed;
  std::unique_ptr<RankLock> rank_lock;
  std::unique_ptr<Shard> samples, blocks;
  const std::string identity = digest_of(out.settings);
  if (!out.dir.empty()) rank_lock = std::make_unique<RankLock>(out.dir, rank);
  if (!out.dir.empty() && out.resume) resumed = resumed_blocks(job, nblocks, out, identity, comm, res);
  // Collective, with a barrier: every rank knows the done blocks before any rank writes a record.
  comm.open_tickets();
  if (!out.dir.empty()) {
    samples = std::make_unique<Shard>(out.dir / shard_name("samples", rank));
    blocks = std::make_unique<Shard>(out.dir / shard_name("blocks", rank));
  }
  if (resumed.done.empty()) resumed.done.assign(static_cast<std::size_t>(nblocks), false);
  res.resumed_blocks = resumed.count;
  // The blocks still to run, the same list on every rank (every rank read every block record);
  // ticket t is block todo[t].
  std::vector<long> todo;
  for (long b = 0; b < nblocks; ++b)
    if (!resumed.done[static_cast<std::size_t>(b)]) todo.push_back(b);
  std::map<long, SweepGroup> total = std::move(resumed.groups);
  std::mutex m;
  parallel_drain(
      static_cast<long>(todo.size()), threads, "sweep", [&] { return comm.next_ticket(); },
      [&](long k) {
        const long b = todo[static_cast<std::size_t>(k)], first = b * bs, count = std::min(bs, job.samples - first);
        std::map<long, SweepGroup> groups;
        std::string lines;
        for (long i = first; i < first + count; ++i) {
          SweepSample s = checked_sample(job, i);
          tally(groups, job, s);
          if (samples) {
            lines += sweep_sample_line(s);
            lines += '\n';
          }
        }
        // What does not depend on the shard's length is made outside the lock.
        SweepBlock rec;
        if (samples) {
          rec.block = b;
          rec.first = first;
          rec.count = count;
          rec.samples_digest = digest_of(lines);
          rec.sweep = identity;
          for (const auto& [id, g] : groups) rec.groups.push_back(g);
        }
        std::lock_guard<std::mutex> lock(m);
        if (samples) {
          rec.samples_begin = samples->size();
          rec.samples_end = samples->append(lines);
          rec.digest = record_digest(rec);
          blocks->append(sweep_block_line(rec) + '\n');
        }
        for (const auto& [id, g] : groups) merge_into(total[id], g);
      },
      progress && rank == 0);
  comm.close_tickets();
  combine(job, total, comm, res);
  return res;
}

}  // namespace gyro
