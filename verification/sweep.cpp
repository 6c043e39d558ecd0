// The sweep engine (see sweep.hpp): blocks over ranks and threads, exact combination of the
// distributions, shards as JSON Lines and their resume.
#include "gyrobench/verification/sweep.hpp"

#include "gyrobench/results/json.hpp"
#include "gyrobench/verification/parallel.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <system_error>

namespace gyro {

namespace fs = std::filesystem;

namespace {

constexpr const char* kSettingsFile = "sweep.json";

std::string shard_name(const char* kind, int rank) { return fmt::format("{}-{:05d}.jsonl", kind, rank); }

// The file's bytes; SweepFolderError if it cannot be read.
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw SweepFolderError(fmt::format("cannot read {}: {}", p.string(), std::strerror(errno)));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_whole(const fs::path& p, const std::string& text) {
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    o << text;
    o.flush();
    if (!o) throw SweepFolderError(fmt::format("cannot write {}: {}", tmp.string(), std::strerror(errno)));
  }
  std::error_code ec;
  fs::rename(tmp, p, ec);
  if (ec) throw SweepFolderError(fmt::format("cannot write {}: {}", p.string(), ec.message()));
}

// The rank in a shard's name (blocks-00003.jsonl: 3), or -1.
int shard_rank(const fs::path& p) {
  const std::string n = p.filename().string();
  const auto dash = n.find('-'), dot = n.find('.');
  if (dash == std::string::npos || dot == std::string::npos || dot <= dash + 1) return -1;
  try {
    return std::stoi(n.substr(dash + 1, dot - dash - 1));
  } catch (const std::exception&) {
    return -1;
  }
}

void add_counters(Counters& into, const Counters& c) {
  into.rhs_evals += c.rhs_evals;
  into.jacobian_evals += c.jacobian_evals;
  into.steps_accepted += c.steps_accepted;
  into.steps_rejected += c.steps_rejected;
  into.matrix_exponentials += c.matrix_exponentials;
}

int bin_of(double v) { return static_cast<int>(std::floor(50 * std::log10(v))); }

// An append-only shard, written by one rank (its threads under the engine's lock).
class Shard {
 public:
  Shard(const fs::path& p, long keep_bytes) : path_(p) {
    // Cut a killed run's tail, then append.
    if (fs::exists(p)) {
      std::error_code ec;
      fs::resize_file(p, static_cast<std::uintmax_t>(keep_bytes), ec);
      if (ec) throw SweepFolderError(fmt::format("cannot cut {} back to its last block: {}", p.string(), ec.message()));
    }
    f_ = std::fopen(p.c_str(), "ab");
    if (!f_) throw SweepFolderError(fmt::format("cannot open {}: {}", p.string(), std::strerror(errno)));
    size_ = keep_bytes;
  }
  ~Shard() {
    if (f_) std::fclose(f_);
  }
  Shard(const Shard&) = delete;
  Shard& operator=(const Shard&) = delete;
  // Appends and flushes; returns the file's length after it.
  long append(const std::string& text) {
    if (std::fwrite(text.data(), 1, text.size(), f_) != text.size() || std::fflush(f_) != 0)
      throw SweepFolderError(fmt::format("cannot write {}: {}", path_.string(), std::strerror(errno)));
    size_ += static_cast<long>(text.size());
    return size_;
  }

 private:
  fs::path path_;
  std::FILE* f_ = nullptr;
  long size_ = 0;
};

// What a folder's block records say: every done block, this rank's share of their groups, and
// how much of this rank's own shards to keep.
struct Resumed {
  std::vector<bool> done;
  std::map<long, SweepGroup> groups;  // of the done blocks b with b % size == rank
  long count = 0;
  long keep_blocks_bytes = 0, keep_samples_bytes = 0;
};

Resumed read_done_blocks(const SweepJob& job, long nblocks, const fs::path& dir, int rank, int size) {
  Resumed r;
  r.done.assign(static_cast<std::size_t>(nblocks), false);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("blocks-", 0) == 0 && n.size() > 6 && n.substr(n.size() - 6) == ".jsonl") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());  // a fixed order: the first record of a block wins
  const fs::path own = dir / shard_name("blocks", rank);
  for (const auto& f : files) {
    const std::string text = slurp(f);
    long keep = 0, samples_end = 0, line = 0;
    for (std::size_t at = 0; at < text.size();) {
      ++line;
      const std::size_t nl = text.find('\n', at);
      if (nl == std::string::npos) break;  // a line cut by a kill: not a record
      SweepBlock b;
      try {
        b = parse_sweep_block_line(std::string_view(text).substr(at, nl - at),
                                   fmt::format("{} line {}", f.string(), line));
      } catch (const ResultsError&) {
        break;  // the tail of a killed run
      }
      const long first = b.block * job.block_size;
      if (b.block < 0 || b.block >= nblocks || b.first != first ||
          b.count != std::min(job.block_size, job.samples - first))
        throw SweepFolderError(fmt::format("{}: block {} is not a block of this sweep", f.string(), b.block));
      at = nl + 1;
      keep = static_cast<long>(at);
      samples_end = b.samples_end;
      if (r.done[static_cast<std::size_t>(b.block)]) continue;
      r.done[static_cast<std::size_t>(b.block)] = true;
      ++r.count;
      if (b.block % size == rank)
        for (const auto& g : b.groups) merge_into(r.groups[g.group], g);
    }
    if (f == own) {
      r.keep_blocks_bytes = keep;
      r.keep_samples_bytes = samples_end;
    } else if (rank == 0 && shard_rank(f) >= size) {
      // A shard of a rank this run does not have: nobody appends to it, rank 0 cuts its tail (a
      // cut block's samples would otherwise be there twice once the block runs again).
      std::error_code ec;
      fs::resize_file(f, static_cast<std::uintmax_t>(keep), ec);
      const fs::path sp = dir / shard_name("samples", shard_rank(f));
      if (!ec && fs::exists(sp)) fs::resize_file(sp, static_cast<std::uintmax_t>(samples_end), ec);
      if (ec) throw SweepFolderError(fmt::format("cannot cut {} back to its last block: {}", f.string(), ec.message()));
    }
  }
  return r;
}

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

void prepare_sweep_folder(const SweepOutput& out) {
  if (out.dir.empty()) return;
  const fs::path& d = out.dir;
  std::error_code ec;
  const auto st = fs::symlink_status(d, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw SweepFolderError(fmt::format("--out {}: not a folder", d.string()));
  if (!fs::exists(st)) {
    if (!fs::create_directory(d, ec) || ec)
      throw SweepFolderError(fmt::format("--out {}: cannot create it: {}", d.string(), ec.message()));
  }
  const fs::path settings = d / kSettingsFile;
  if (fs::exists(settings)) {
    if (!out.resume)
      throw SweepFolderError(
          fmt::format("--out {}: holds a sweep already ({}); --resume continues it, or give another folder", d.string(),
                      kSettingsFile));
    if (slurp(settings) != out.settings)
      throw SweepFolderError(fmt::format(
          "--out {}: holds another sweep (its {} differs from this command's settings); give another folder",
          d.string(), kSettingsFile));
    return;
  }
  if (!fs::is_empty(d, ec) || ec)
    throw SweepFolderError(
        fmt::format("--out {}: not empty and not a gyrobench sweep folder (no {}); give an empty or new folder",
                    d.string(), kSettingsFile));
  write_whole(settings, out.settings);
}

SweepResult run_sweep(const SweepJob& job, int threads, SweepComm& comm, const SweepOutput& out, bool progress) {
  const int rank = comm.rank(), size = comm.size();
  const long bs = std::max(1L, job.block_size);
  const long nblocks = (job.samples + bs - 1) / bs;
  SweepResult res;
  res.blocks = nblocks;
  Resumed resumed;
  std::unique_ptr<Shard> samples, blocks;
  if (!out.dir.empty() && out.resume) resumed = read_done_blocks(job, nblocks, out.dir, rank, size);
  // Collective, with a barrier: every rank has read every block record before any rank writes
  // one, so all ranks agree on the blocks still to run and each done block is merged once.
  comm.open_tickets();
  if (!out.dir.empty()) {
    samples = std::make_unique<Shard>(out.dir / shard_name("samples", rank), resumed.keep_samples_bytes);
    blocks = std::make_unique<Shard>(out.dir / shard_name("blocks", rank), resumed.keep_blocks_bytes);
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
          SweepGroup& g = groups[s.group];
          g.group = s.group;
          if (g.outputs.empty())
            for (const auto& name : job.outputs) g.outputs.push_back(SweepStat{name, 0, 0, 0, -1, -1, 0, {}});
          ++g.samples;
          if (!s.failure.empty()) {
            if (g.failed++ == 0) {
              g.first_failed = i;
              g.first_failure = s.failure;
            }
            s.outputs.clear();
          }
          for (const auto& o : s.outputs)
            add_value(*std::find_if(g.outputs.begin(), g.outputs.end(),
                                    [&](const SweepStat& x) { return x.name == o.first; }),
                      o.second, i);
          add_counters(g.work, s.counters);
          if (samples) {
            lines += sweep_sample_line(s);
            lines += '\n';
          }
        }
        std::lock_guard<std::mutex> lock(m);
        if (samples) {
          SweepBlock rec;
          rec.block = b;
          rec.first = first;
          rec.count = count;
          rec.samples_end = samples->append(lines);
          for (const auto& [id, g] : groups) rec.groups.push_back(g);
          blocks->append(sweep_block_line(rec) + '\n');
        }
        for (const auto& [id, g] : groups) merge_into(total[id], g);
      },
      progress && rank == 0);
  comm.close_tickets();
  // Every rank's groups to rank 0, combined there (exactly: any order gives the same bits).
  std::string mine_text;
  {
    std::vector<SweepGroup> v;
    for (auto& [id, g] : total) v.push_back(std::move(g));
    SweepDocument d;
    d.groups = std::move(v);
    mine_text = sweep_document_json(d);
  }
  const std::vector<std::string> all = comm.gather(mine_text);
  if (rank != 0) return res;
  std::map<long, SweepGroup> merged;
  for (std::size_t r = 0; r < all.size(); ++r)
    for (const auto& g : parse_sweep_document(all[r], fmt::format("rank {}'s groups", r)).groups)
      merge_into(merged[g.group], g);
  for (auto& [id, g] : merged) {
    if (job.group_inputs) g.inputs = job.group_inputs(id);
    res.groups.push_back(std::move(g));
  }
  return res;
}

}  // namespace gyro
