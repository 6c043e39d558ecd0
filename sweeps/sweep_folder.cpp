// A sweep folder (sweep.hpp): the folder rules, its locks, the shards and the resume's check.
//
// Locks (flock(2), released by the kernel when a process dies, however it dies):
//   sweep.lock  exclusive, held by rank 0 for the whole run: a second run is refused at once and
//               told whose it is (the holder writes its pid and host into the file);
//   ranks.lock  shared, held by every rank while it may write; a new run's rank 0 must get it
//               exclusively (and lets it go at once), so ranks an earlier run left behind (a
//               SIGKILLed mpirun's: Open MPI puts its ranks in their own process groups) keep
//               the folder refused until they end.
// On NFS, Linux emulates flock with POSIX record locks, which lock across nodes (the sweep folder
// of a cluster run) but not between two opens in one process: ranks are processes, so that holds.
#include "sweep_folder.hpp"

#include "gyrobench/results/digest.hpp"
#include "gyrobench/results/json.hpp"
#include "gyrobench/results/owned_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

namespace gyro {

namespace fs = std::filesystem;
using namespace sweep_detail;

namespace {

constexpr const char* kSettingsFile = "sweep.json";
constexpr const char* kFolderLock = "sweep.lock";
constexpr const char* kRanksLock = "ranks.lock";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw SweepFolderError(fmt::format("cannot read {}: {}", p.string(), std::strerror(errno)));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ".NAME.tmp" beside p: where a file is built before it is renamed over p.
fs::path tmp_beside(const fs::path& p) { return p.parent_path() / ("." + p.filename().string() + ".tmp"); }

std::string host_name() {
  char h[256] = {};
  if (gethostname(h, sizeof h - 1) != 0) return "?";
  return h;
}

// Who holds a lock, as its holder wrote it ("pid 123 on node7"), or a placeholder.
std::string holder_of(const fs::path& lock) {
  std::ifstream in(lock);
  std::string text, line;
  while (std::getline(in, line) && text.size() < 200)
    if (!line.empty()) text += (text.empty() ? "" : ", ") + line;
  return text.empty() ? std::string("a process that has not said who it is") : text;
}

int open_lock(const fs::path& p) { return open_owned_file(p, OwnedOpen::lock); }

void write_holder(int fd, const std::string& text, bool replace) {
  if (replace && ::ftruncate(fd, 0) != 0) return;  // the holder's name is a courtesy, not the lock
  (void)!::pwrite(fd, text.data(), text.size(), replace ? 0 : ::lseek(fd, 0, SEEK_END));
}

// The rank in a shard's name (blocks-00003.jsonl: 3), or -1 for any other name.
int shard_rank(const std::string& n, const std::string& kind) {
  const std::string prefix = kind + "-";
  if (n.rfind(prefix, 0) != 0 || !n.ends_with(".jsonl")) return -1;
  const std::string digits = n.substr(prefix.size(), n.size() - prefix.size() - 6);
  if (digits.empty() || digits.size() > 9 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return -1;
  return std::stoi(digits);
}

// Where two settings texts (one key a line) first differ, as "LINE in the folder, LINE here",
// the enclosing key named for a line of an array of objects (an input file's digest).
std::string first_difference(const std::string& theirs, const std::string& ours) {
  std::istringstream a(theirs), b(ours);
  std::string la, lb, file;
  auto trim = [](std::string l) {
    l.erase(0, l.find_first_not_of(' '));
    if (!l.empty() && l.back() == ',') l.pop_back();
    return l.size() > 160 ? l.substr(0, 160) + "..." : l;
  };
  while (true) {
    const bool ga = static_cast<bool>(std::getline(a, la)), gb = static_cast<bool>(std::getline(b, lb));
    if (!ga && !gb) return "the same lines";
    if (la != lb || ga != gb)
      return fmt::format("{} in the folder, {} here{}", ga ? trim(la) : "its end", gb ? trim(lb) : "its end",
                         file.empty() ? "" : " for " + file);
    if (la.find("\"file\":") != std::string::npos) file = trim(la);
  }
}

bool only_lock_files(const fs::path& d) {
  std::error_code ec;
  for (fs::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (n != kFolderLock && n != kRanksLock) return false;
  }
  return !ec;
}

}  // namespace

// ---- the folder and its locks ------------------------------------------------------------------

SweepFolderLock& SweepFolderLock::operator=(SweepFolderLock&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(o.fd_, -1);
  }
  return *this;
}

SweepFolderLock::~SweepFolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

SweepFolderLock prepare_sweep_folder(const SweepOutput& out) {
  if (out.dir.empty()) return {};
  const fs::path& d = out.dir;
  std::error_code ec;
  const auto st = fs::symlink_status(d, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw SweepFolderError(fmt::format("--out {}: not a folder", d.string()));
  if (!fs::exists(st) && (!fs::create_directory(d, ec) || ec))
    throw SweepFolderError(fmt::format("--out {}: cannot create it: {}", d.string(), ec.message()));
  const fs::path settings = d / kSettingsFile;
  auto not_ours = [&] {
    return SweepFolderError(
        fmt::format("--out {}: not empty and not a gyrobench sweep folder (no {}); give an empty or new folder",
                    d.string(), kSettingsFile));
  };
  // Nothing is created in a folder that is not ours, and nothing of ours is a link: a sweep
  // writes no file through one (each open also refuses it, should one appear later).
  if (!fs::exists(settings) && !only_lock_files(d)) throw not_ours();
  for (fs::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_symlink(ec)) check_owned_file(it->path());
  SweepFolderLock lock(open_lock(d / kFolderLock));
  if (::flock(lock.fd(), LOCK_EX | LOCK_NB) != 0)
    throw SweepFolderError(
        fmt::format("--out {}: in use by another gyrobench sweep ({}); wait for it to end or stop it", d.string(),
                    holder_of(d / kFolderLock)));
  // Held exclusively only to learn that no earlier run's rank holds it; let go on return, before
  // this run's ranks take it shared.
  const SweepFolderLock ranks(open_lock(d / kRanksLock));
  if (::flock(ranks.fd(), LOCK_EX | LOCK_NB) != 0)
    throw SweepFolderError(
        fmt::format("--out {}: ranks of an earlier run still write to it ({}); a killed mpirun can leave its "
                    "ranks running: wait for them to end or stop them",
                    d.string(), holder_of(d / kRanksLock)));
  // Asked again under the lock: another run may have begun this folder in between.
  const bool resuming = fs::exists(settings);
  if (resuming && !out.resume)
    throw SweepFolderError(
        fmt::format("--out {}: holds a sweep already ({}); --resume continues it, or give another folder", d.string(),
                    kSettingsFile));
  if (resuming) {
    if (const std::string theirs = slurp(settings); theirs != out.settings)
      throw SweepFolderError(fmt::format(
          "--out {}: holds another sweep (its {} differs from this command's settings: {}); give another folder",
          d.string(), kSettingsFile, first_difference(theirs, out.settings)));
  } else if (!only_lock_files(d)) {
    throw not_ours();
  }
  // The holders' names are written once the folder is known to be this run's: a refused command
  // leaves the folder as it found it.
  write_holder(ranks.fd(), "", true);
  write_holder(lock.fd(), fmt::format("pid {} on {}\n", getpid(), host_name()), true);
  if (!resuming) write_owned_file(settings, out.settings);
  return lock;
}

namespace sweep_detail {

std::string shard_name(const char* kind, int rank) { return fmt::format("{}-{:05d}.jsonl", kind, rank); }

RankLock::RankLock(const fs::path& dir, int rank) {
  fd_ = open_lock(dir / kRanksLock);
  if (::flock(fd_, LOCK_SH | LOCK_NB) != 0) {
    ::close(fd_);
    throw SweepFolderError(fmt::format("{}: another run holds the folder", (dir / kRanksLock).string()));
  }
  write_holder(fd_, fmt::format("rank {} pid {} on {}\n", rank, getpid(), host_name()), false);
}

RankLock::~RankLock() {
  if (fd_ >= 0) ::close(fd_);
}

Shard::Shard(const fs::path& p) : path_(p) {
  const int fd = open_owned_file(p, OwnedOpen::append);
  f_ = ::fdopen(fd, "ab");
  if (!f_) {
    ::close(fd);
    throw SweepFolderError(fmt::format("cannot open {}: {}", p.string(), std::strerror(errno)));
  }
  std::error_code ec;
  size_ = static_cast<long>(fs::file_size(p, ec));
  if (ec) throw SweepFolderError(fmt::format("cannot read {}: {}", p.string(), ec.message()));
}

Shard::~Shard() {
  if (f_) std::fclose(f_);
}

long Shard::append(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size() || std::fflush(f_) != 0)
    throw SweepFolderError(fmt::format("cannot write {}: {}", path_.string(), std::strerror(errno)));
  size_ += static_cast<long>(text.size());
  return size_;
}

std::string record_digest(SweepBlock b) {
  b.digest.clear();
  return digest_of(sweep_block_line(b));
}

namespace {

// A new file of the folder (open_owned_file's create) written through stdio: `so << text`,
// then close(), false if any write failed.
class OwnedStream {
 public:
  explicit OwnedStream(const fs::path& p) {
    const int fd = open_owned_file(p, OwnedOpen::create);
    f_ = ::fdopen(fd, "wb");
    if (!f_) ::close(fd);
    ok_ = f_ != nullptr;
  }
  ~OwnedStream() {
    if (f_) std::fclose(f_);
  }
  OwnedStream(const OwnedStream&) = delete;
  OwnedStream& operator=(const OwnedStream&) = delete;
  OwnedStream& operator<<(std::string_view text) {
    ok_ = ok_ && std::fwrite(text.data(), 1, text.size(), f_) == text.size();
    return *this;
  }
  OwnedStream& operator<<(char c) { return *this << std::string_view(&c, 1); }
  bool close() {
    if (f_) ok_ = std::fclose(std::exchange(f_, nullptr)) == 0 && ok_;
    return ok_;
  }

 private:
  std::FILE* f_ = nullptr;
  bool ok_ = false;
};

// The bytes [begin, end) of `in` into `bytes`; false if they could not all be read.
bool read_range(std::ifstream& in, long begin, long end, std::string& bytes) {
  bytes.resize(static_cast<std::size_t>(end - begin));
  in.clear();
  in.seekg(begin);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(in);
}

// Why a parsed record is not a done block of this sweep (empty when it is): its own digest, the
// sweep's identity, its place in the job, its byte range in the sample shard (`ssize` bytes, read
// from `samples`) and the digest of those bytes, and a block already done.
std::string record_problem(const SweepBlock& b, const SweepJob& job, long nblocks, const std::string& identity,
                           std::ifstream& samples, long ssize, const fs::path& spath, const Resumed& r,
                           std::string& bytes) {
  const long first = b.block * job.block_size;
  if (record_digest(b) != b.digest) return "its digest differs from the record (an edited or damaged record)";
  if (b.sweep != identity) return "a record of another sweep (its identity differs from sweep.json's)";
  if (b.block < 0 || b.block >= nblocks || b.first != first || b.count != std::min(job.block_size, job.samples - first))
    return fmt::format("block {} is not a block of this sweep", b.block);
  if (b.samples_begin < 0 || b.samples_end < b.samples_begin || b.samples_end > ssize)
    return fmt::format("its samples [{}, {}) lie outside {} ({} bytes)", b.samples_begin, b.samples_end,
                       spath.filename().string(), ssize);
  if (!read_range(samples, b.samples_begin, b.samples_end, bytes) || digest_of(bytes) != b.samples_digest)
    return "its samples differ from the record's digest of them";
  if (r.done[static_cast<std::size_t>(b.block)]) return fmt::format("block {} is recorded twice", b.block);
  return {};
}

// One rank's shard pair as the resume finds it: the records that check, and whether the files
// are those records and nothing else once their tails are cut (else they are rewritten).
struct ShardCheck {
  std::vector<SweepBlock> good;
  long blocks_keep = 0, samples_keep = 0;
  bool in_place = true;
};

ShardCheck check_shard(const SweepJob& job, long nblocks, const fs::path& bpath, const fs::path& spath,
                       const std::string& identity, Resumed& r) {
  ShardCheck c;
  std::error_code ec;
  const long ssize = fs::exists(spath, ec) ? static_cast<long>(fs::file_size(spath, ec)) : 0;
  std::ifstream samples(spath, std::ios::binary);
  std::ifstream in(bpath, std::ios::binary);
  long offset = 0, line_no = 0;
  std::string line, bytes;
  while (std::getline(in, line)) {
    ++line_no;
    if (in.eof()) break;  // no newline: a line torn by a kill, not a record
    offset += static_cast<long>(line.size()) + 1;
    std::string why;
    SweepBlock b;
    try {
      b = parse_sweep_block_line(line, "record");
      why = record_problem(b, job, nblocks, identity, samples, ssize, spath, r, bytes);
    } catch (const ResultsError& e) {
      why = fmt::format("not a block record ({})", e.what());
    }
    if (!why.empty()) {
      if (r.rejected++ == 0) r.first_rejected = fmt::format("{} line {}: {}", bpath.filename().string(), line_no, why);
      c.in_place = false;
      continue;
    }
    if (b.samples_begin != c.samples_keep) c.in_place = false;
    c.samples_keep = b.samples_end;
    c.blocks_keep = offset;
    r.done[static_cast<std::size_t>(b.block)] = true;
    ++r.count;
    for (const auto& g : b.groups) merge_into(r.groups[g.group], g);
    c.good.push_back(std::move(b));
  }
  return c;
}

// The shard pair rewritten to hold exactly the good records and their samples, in their order.
void rewrite_shard(ShardCheck& c, const fs::path& bpath, const fs::path& spath) {
  const fs::path bt = tmp_beside(bpath), st = tmp_beside(spath);
  {
    std::ifstream from(spath, std::ios::binary);
    OwnedStream so(st), bo(bt);
    std::string bytes;
    long at = 0;
    for (auto& b : c.good) {
      if (!read_range(from, b.samples_begin, b.samples_end, bytes)) break;
      so << bytes;
      b.samples_begin = at;
      b.samples_end = at += static_cast<long>(bytes.size());
      b.digest = record_digest(b);
      bo << sweep_block_line(b) << '\n';
    }
    if ((!c.good.empty() && !from) || !so.close() || !bo.close())
      throw SweepFolderError(fmt::format("cannot rewrite {}: {}", bpath.string(), std::strerror(errno)));
  }
  std::error_code ec;
  fs::rename(st, spath, ec);
  if (!ec) fs::rename(bt, bpath, ec);
  if (ec) throw SweepFolderError(fmt::format("cannot rewrite {}: {}", bpath.string(), ec.message()));
}

}  // namespace

Resumed check_and_compact(const SweepJob& job, long nblocks, const fs::path& dir, const std::string& identity) {
  Resumed r;
  r.done.assign(static_cast<std::size_t>(nblocks), false);
  std::vector<int> ranks;
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    for (const char* kind : {"blocks", "samples"})
      if (const int k = shard_rank(n, kind); k >= 0) ranks.push_back(k);
    if (n.starts_with(".") && n.ends_with(".jsonl.tmp")) stale.push_back(e.path());  // a killed rewrite's
  }
  for (const auto& p : stale) fs::remove(p);
  std::sort(ranks.begin(), ranks.end());
  ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
  for (const int k : ranks) {  // in rank order: the first record of a block wins
    const fs::path bpath = dir / shard_name("blocks", k), spath = dir / shard_name("samples", k);
    check_owned_file(bpath);  // a shard that is a link is not read as this folder's
    check_owned_file(spath);
    ShardCheck c = check_shard(job, nblocks, bpath, spath, identity, r);
    std::error_code ec;
    if (c.in_place) {  // cut the tails a kill left; never grown: both lengths were checked above
      if (fs::exists(bpath, ec)) fs::resize_file(bpath, static_cast<std::uintmax_t>(c.blocks_keep), ec);
      if (!ec && fs::exists(spath, ec)) fs::resize_file(spath, static_cast<std::uintmax_t>(c.samples_keep), ec);
      if (ec)
        throw SweepFolderError(fmt::format("cannot cut {} back to its last block: {}", bpath.string(), ec.message()));
    } else {
      rewrite_shard(c, bpath, spath);
    }
  }
  return r;
}

}  // namespace sweep_detail

}  // namespace gyro
