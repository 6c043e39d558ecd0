// The sweep engine (include/gyrobench/sweeps/sweep.hpp): its combinations are exact, so any
// split of the samples over ranks, threads and blocks gives the same summary bits; its shards hold
// every sample once; a resume from a cut folder completes the sweep to the same bits.
//
// The ranks here are in-process: a comm whose gather collects what ranks 1..n-1 left before rank
// 0 runs (run_sweep's only collective), so the split logic is tested without MPI; the MPI test
// (mpi_sweep_test.sh, ctest label mpi) runs the program itself under mpirun.
#include "gyrobench/results/json.hpp"
#include "gyrobench/sweeps/sweep.hpp"
#include "sweeps/sweep_folder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <barrier>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
using namespace gyro;

namespace {

// Rank `rank` of `size`, the ranks run as threads of this process, as MPI runs them as
// processes: the collectives meet at a barrier (gather leaves each rank's text in `box` for rank
// 0), and the ticket counter is one atomic shared by all.  A rank other than 0 stops drawing
// after a quota that differs from rank to rank, so the blocks are shared out unevenly (as ranks
// on cores of different speed take them), differently for each rank count.
struct InProcessWorld {
  explicit InProcessWorld(int n) : size(n), box(static_cast<std::size_t>(n)), sync(n) {}
  int size;
  std::vector<std::string> box;
  std::barrier<> sync;
  std::atomic<long> ticket{0};
};

class InProcessComm : public SweepComm {
 public:
  InProcessComm(int rank, InProcessWorld& w) : rank_(rank), w_(w) {}
  int rank() const override { return rank_; }
  int size() const override { return w_.size; }
  std::vector<std::string> gather(const std::string& text) override {
    w_.box[static_cast<std::size_t>(rank_)] = text;
    w_.sync.arrive_and_wait();
    return rank_ == 0 ? w_.box : std::vector<std::string>{};
  }
  std::string broadcast(const std::string& text) override {
    if (rank_ == 0) w_.box[0] = text;
    w_.sync.arrive_and_wait();
    std::string out = w_.box[0];
    w_.sync.arrive_and_wait();  // every rank has its copy before rank 0 may write the box again
    return out;
  }
  void open_tickets() override {
    if (rank_ == 0) w_.ticket = 0;
    w_.sync.arrive_and_wait();
  }
  long next_ticket() override {
    const long quota = rank_ == 0 ? std::numeric_limits<long>::max() : (rank_ * 7 + 3) % 11 + 1;
    if (drawn_++ >= quota) return std::numeric_limits<long>::max();
    return w_.ticket++;
  }
  void close_tickets() override { w_.sync.arrive_and_wait(); }

 private:
  int rank_;
  InProcessWorld& w_;
  long drawn_ = 0;
};

// The sweep on `ranks` in-process ranks of `threads` threads each: rank 0's result.
SweepResult run_ranks(const SweepJob& j, int ranks, int threads, const SweepOutput& out = {}) {
  InProcessWorld w(ranks);
  std::vector<SweepResult> res(static_cast<std::size_t>(ranks));
  std::vector<std::string> errors(static_cast<std::size_t>(ranks));
  std::vector<std::thread> pool;
  for (int r = 0; r < ranks; ++r)
    pool.emplace_back([&, r] {
      InProcessComm c(r, w);
      try {
        res[static_cast<std::size_t>(r)] = run_sweep(j, threads, c, out, false);
      } catch (const std::exception& e) {
        // Said at once: a rank that throws before a collective leaves the others waiting there.
        std::fprintf(stderr, "rank %d: %s\n", r, e.what());
        errors[static_cast<std::size_t>(r)] = e.what();
      }
    });
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (!e.empty()) throw std::runtime_error(e);
  return res[0];
}

// A job whose samples span many decades and repeat values (ties for the extremes), with a
// failing sample every 97 and four groups.
SweepJob job(long n, long block) {
  SweepJob j;
  j.samples = n;
  j.block_size = block;
  j.outputs = {"x", "y"};
  j.group_of = [](long i) { return i % 4; };
  j.group_inputs = [](long g) { return std::vector<std::pair<std::string, double>>{{"g", static_cast<double>(g)}}; };
  j.sample = [](long i) {
    if (i % 97 == 13) throw std::runtime_error("sample " + std::to_string(i) + " fails");
    std::mt19937 rng(static_cast<unsigned>(i + 1));
    SweepSample s;
    const double u = static_cast<double>(rng() >> 5) * (1.0 / 134217728.0);
    s.outputs = {{"x", std::pow(10.0, -16 + 18 * u)}, {"y", static_cast<double>(i % 7) - 2}};  // y: ties, <= 0
    s.counters.rhs_evals = static_cast<long>(i % 11);
    return s;
  };
  return j;
}

std::string summary(const SweepJob& j, int ranks, int threads, const SweepOutput& out = {}) {
  SweepDocument d;
  d.sweep = "test";
  d.samples = j.samples;
  d.groups = run_ranks(j, ranks, threads, out).groups;
  return sweep_document_json(d);
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gyro_test_sweep_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

std::multiset<std::string> sample_lines(const fs::path& dir) {
  std::multiset<std::string> lines;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("samples-", 0) == 0) {
      std::ifstream in(e.path());
      for (std::string l; std::getline(in, l);) lines.insert(l);
    }
  return lines;
}

}  // namespace

// The summary's bits do not depend on ranks, threads or block size: 1, 2, 3 and 7 ranks, 1 and 3
// threads, blocks of 1, 10 and 1000.  (Non-exact combination — a floating sum in another order —
// would differ in the last bits for some of these.)
TEST(Sweep, SummaryIsTheSameBitsForAnySplit) {
  const std::string ref = summary(job(1000, 1000), 1, 1);
  for (int ranks : {1, 2, 3, 7})
    for (int threads : {1, 3})
      for (long block : {1L, 10L, 1000L})
        EXPECT_EQ(summary(job(1000, block), ranks, threads), ref) << ranks << threads << block;
}

// What the summary holds: every sample counted once, the failures by their first index, the
// extremes with the lowest index on ties, the non-positive values outside the histogram.
TEST(Sweep, SummaryCountsEverySampleOnce) {
  const SweepJob j = job(1000, 10);
  const SweepResult r = run_ranks(j, 1, 2);
  ASSERT_EQ(r.groups.size(), 4u);
  long samples = 0, failed = 0;
  for (const auto& g : r.groups) {
    samples += g.samples;
    failed += g.failed;
    EXPECT_EQ(g.inputs, (std::vector<std::pair<std::string, double>>{{"g", static_cast<double>(g.group)}}));
    long hist = 0;
    for (const auto& [bin, n] : g.outputs[0].histogram) hist += n;
    EXPECT_EQ(hist + g.outputs[0].non_positive, g.outputs[0].count);
    EXPECT_EQ(g.outputs[0].count, g.samples - g.failed);
  }
  EXPECT_EQ(samples, 1000);
  long want_failed = 0;
  for (long i = 0; i < 1000; ++i) want_failed += i % 97 == 13;
  EXPECT_EQ(failed, want_failed);
  // Sample 13 fails first (group 1); y = i % 7 - 2 is least (-2) first at the group's lowest i % 7 == 0.
  EXPECT_EQ(r.groups[1].first_failed, 13);
  EXPECT_EQ(r.groups[1].first_failure, "sample 13 fails");
  const SweepStat& y0 = r.groups[0].outputs[1];
  EXPECT_EQ(y0.min, -2);
  EXPECT_EQ(y0.argmin, 0);  // i = 0: i % 4 == 0 and i % 7 == 0
  EXPECT_EQ(y0.max, 4);
  EXPECT_EQ(y0.argmax, 20);  // the lowest i with i % 4 == 0 and i % 7 == 6
}

// The quantile bound: the upper edge of the bin holding the nearest-rank quantile, so it is never
// below the exact quantile and at most a bin (10^(1/50) = 1.047) above it.
TEST(Sweep, QuantileBoundIsWithinABin) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-12, 1);  // the spread of relative errors
  std::vector<double> v;
  SweepStat s;
  s.name = "e";
  for (long i = 0; i < 5000; ++i) {
    v.push_back(std::pow(10.0, u(rng)));
    add_value(s, v.back(), i);
  }
  std::sort(v.begin(), v.end());
  for (double q : {0.01, 0.5, 0.9, 0.99, 1.0}) {
    const double exact = v[static_cast<std::size_t>(std::ceil(q * 5000)) - 1], bound = sweep_quantile_bound(s, q);
    EXPECT_GE(bound, exact) << q;
    EXPECT_LE(bound, exact * std::pow(10.0, 1.0 / 50) * (1 + 1e-12)) << q;
  }
  EXPECT_EQ(sweep_quantile_bound(s, 1.0), v.back());  // capped by the exact maximum
}

// Shards: every sample once, whatever the split; a folder cut as a kill leaves it (the last block
// records gone, a torn line at the ends) resumes, with another rank count, to the same bits.
TEST(Sweep, ShardsHoldEverySampleOnceAndResume) {
  const SweepJob j = job(600, 7);
  const fs::path a = fresh_dir("a"), b = fresh_dir("b");
  SweepOutput oa{a, "{\"test\": 1}\n", false}, ob{b, "{\"test\": 1}\n", false};
  auto lock_a = prepare_sweep_folder(oa);
  auto lock_b = prepare_sweep_folder(ob);
  const std::string sa = summary(j, 1, 1, oa), sb = summary(j, 3, 2, ob);
  EXPECT_EQ(sa, sb);
  const auto la = sample_lines(a);
  EXPECT_EQ(la.size(), 600u);
  EXPECT_EQ(la, sample_lines(b));
  // Cut b: drop the last two block records of every rank that has three or more (the share-out
  // is dynamic: on a busy machine a rank may have run few blocks, or none) and tear the last lines.
  int cut = 0;
  for (const auto& e : fs::directory_iterator(b)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("blocks-", 0) != 0) continue;
    std::ifstream in(e.path());
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    in.close();
    if (lines.size() < 3) continue;
    ++cut;
    std::ofstream out(e.path(), std::ios::trunc);
    for (std::size_t i = 0; i + 2 < lines.size(); ++i) out << lines[i] << '\n';
    out << lines[lines.size() - 2].substr(0, 20);  // torn
  }
  ASSERT_GE(cut, 1);  // 86 blocks over 3 ranks: one rank ran at least 29
  for (const auto& e : fs::directory_iterator(b))
    if (e.path().filename().string().rfind("samples-", 0) == 0) std::ofstream(e.path(), std::ios::app) << "{\"ind";
  // Resumed on 2 ranks (not the 3 that wrote it).
  ob.resume = true;
  lock_b = SweepFolderLock();
  lock_b = prepare_sweep_folder(ob);
  const SweepResult r0 = run_ranks(j, 2, 1, ob);
  EXPECT_GT(r0.resumed_blocks, 0);
  EXPECT_LT(r0.resumed_blocks, r0.blocks);
  SweepDocument d;
  d.sweep = "test";
  d.samples = j.samples;
  d.groups = r0.groups;
  EXPECT_EQ(sweep_document_json(d), sa);
  // Rank 2's shard (no rank 2 this time) was cut by rank 0, the others by their ranks: every
  // sample is in the shards exactly once, no torn line left.
  EXPECT_EQ(sample_lines(b), la);
  fs::remove_all(a);
  fs::remove_all(b);
}

// The folder rules: a file, a foreign non-empty folder, a sweep without --resume and another
// sweep's settings are refused, each untouched.
TEST(Sweep, FolderRules) {
  const fs::path d = fresh_dir("rules");
  fs::create_directories(d);
  std::ofstream(d / "mine.txt") << "keep";
  auto refused = [](const SweepOutput& o, const std::string& want) {
    try {
      auto lock = prepare_sweep_folder(o);
    } catch (const SweepFolderError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "not refused: " << o.dir;
  };
  refused({d, "{}\n", false}, "not empty and not a gyrobench sweep folder");
  refused({d / "mine.txt", "{}\n", false}, "not a folder");
  const fs::path s = fresh_dir("rules-sweep");
  (void)prepare_sweep_folder({s, "{\"a\": 1}\n", false});
  refused({s, "{\"a\": 1}\n", false}, "holds a sweep already");
  refused({s, "{\"a\": 2}\n", true}, "holds another sweep");
  EXPECT_NO_THROW((void)prepare_sweep_folder({s, "{\"a\": 1}\n", true}));
  std::ifstream in(d / "mine.txt");
  std::string keep;
  in >> keep;
  EXPECT_EQ(keep, "keep");
  fs::remove_all(d);
  fs::remove_all(s);
}

namespace {

// Every line of every shard of one kind, in file order, with the file's name.
std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

void write_lines(const fs::path& p, const std::vector<std::string>& v) {
  std::ofstream out(p, std::ios::trunc);
  for (const auto& l : v) out << l << '\n';
}

const std::string kSettings = "{\"test\": \"corruption\"}\n";

// A whole sweep of `j` in a new folder on 2 ranks: the folder, its summary and its sample set.
struct Finished {
  fs::path dir;
  std::string summary;
  std::multiset<std::string> samples;
};

Finished finished(const SweepJob& j, const std::string& name, const std::string& settings = kSettings) {
  Finished f{fresh_dir(name), {}, {}};
  const SweepOutput o{f.dir, settings, false};
  const auto lock = prepare_sweep_folder(o);
  f.summary = summary(j, 2, 2, o);
  f.samples = sample_lines(f.dir);
  return f;
}

// The folder resumed on 3 ranks: rank 0's result; the summary and sample set are checked
// against the uninterrupted run's.
SweepResult resume_and_compare(const SweepJob& j, const Finished& ref, const fs::path& dir, const std::string& what) {
  const SweepOutput o{dir, kSettings, true};
  const auto lock = prepare_sweep_folder(o);
  const SweepResult r = run_ranks(j, 3, 1, o);
  SweepDocument d;
  d.sweep = "test";
  d.samples = j.samples;
  d.groups = r.groups;
  EXPECT_EQ(sweep_document_json(d), ref.summary) << what;
  EXPECT_EQ(sample_lines(dir), ref.samples) << what;  // complete, each sample once
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << what << ": left " << e.path();
  return r;
}

fs::path copy_of(const Finished& f, const std::string& name) {
  const fs::path d = fresh_dir(name);
  fs::copy(f.dir, d, fs::copy_options::recursive);
  return d;
}

}  // namespace

// Each way a folder is damaged between a run and its resume: the damaged blocks run again, and
// the summary and the sample set are those of the uninterrupted run.  Before the records carried
// byte ranges and digests, a cut shard was padded with NUL bytes and its samples never re-ran, a
// deleted one counted as done, and an edited record or another sweep's shards gave a wrong
// summary with exit 0.
TEST(Sweep, ResumeChecksEveryRecordAgainstItsShard) {
  const SweepJob j = job(500, 9);  // 56 blocks
  const Finished ref = finished(j, "ref");
  const Finished other = finished(j, "other", "{\"test\": \"another sweep of the same shape\"}\n");
  ASSERT_EQ(ref.samples.size(), 500u);
  const fs::path s0 = "samples-00000.jsonl", b0 = "blocks-00000.jsonl";
  struct Damage {
    const char* what;
    std::function<void(const fs::path&)> apply;
    bool rejects;  // some record no longer checks
    bool reruns;   // some block is no longer done
  };
  const std::vector<Damage> damages = {
      {"a sample shard cut in the middle of a block",
       [&](const fs::path& d) { fs::resize_file(d / s0, fs::file_size(d / s0) / 2 + 17); }, true, true},
      {"a sample shard deleted", [&](const fs::path& d) { fs::remove(d / s0); }, true, true},
      {"one byte of a sample shard flipped",
       [&](const fs::path& d) {
         std::fstream f(d / s0, std::ios::in | std::ios::out | std::ios::binary);
         f.seekp(static_cast<std::streamoff>(fs::file_size(d / s0) / 3));
         const char c = static_cast<char>(f.peek());
         f.put(static_cast<char>(c ^ 0x04));
       },
       true, true},
      {"a block record's count edited",
       [&](const fs::path& d) {
         auto v = lines_of(d / b0);
         const auto at = v[0].find("\"samples\":");
         ASSERT_NE(at, std::string::npos);
         v[0].insert(at + 10, "1");
         write_lines(d / b0, v);
       },
       true, true},
      {"another sweep's shards copied in",
       [&](const fs::path& d) {
         fs::copy_file(other.dir / s0, d / s0, fs::copy_options::overwrite_existing);
         fs::copy_file(other.dir / b0, d / b0, fs::copy_options::overwrite_existing);
       },
       true, true},
      {"a block shard deleted (its samples unrecorded)", [&](const fs::path& d) { fs::remove(d / b0); }, false, true},
      {"a rank's shards copied under another rank's name (every block recorded twice)",
       [&](const fs::path& d) {
         fs::copy_file(d / s0, d / "samples-00007.jsonl");
         fs::copy_file(d / b0, d / "blocks-00007.jsonl");
       },
       true, false},
      {"a sample shard grown by garbage past its last block",
       [&](const fs::path& d) { std::ofstream(d / s0, std::ios::app) << std::string(100, '\0'); }, false, false},
  };
  int n = 0;
  for (const auto& dmg : damages) {
    const fs::path d = copy_of(ref, "damage" + std::to_string(n++));
    ASSERT_TRUE(fs::exists(d / s0) && fs::exists(d / b0)) << "rank 0 ran no block: " << dmg.what;
    dmg.apply(d);
    const SweepResult r = resume_and_compare(j, ref, d, dmg.what);
    EXPECT_EQ(r.rejected_records > 0, dmg.rejects) << dmg.what << ": " << r.first_rejected;
    EXPECT_EQ(r.resumed_blocks < r.blocks, dmg.reruns) << dmg.what;
    // A second resume finds every record good and runs nothing.
    const SweepResult again = resume_and_compare(j, ref, d, std::string(dmg.what) + ", resumed twice");
    EXPECT_EQ(again.rejected_records, 0) << dmg.what << ": " << again.first_rejected;
    EXPECT_EQ(again.resumed_blocks, again.blocks) << dmg.what;
    fs::remove_all(d);
  }
  fs::remove_all(ref.dir);
  fs::remove_all(other.dir);
}

// One writer at a time: while a run holds the folder a second is refused at once and told who
// holds it; ranks an earlier run left running (a killed mpirun's) hold it too.  Before, two
// resumes of one folder both ran, and a third found samples missing.
TEST(Sweep, OneRunWritesAFolderAtATime) {
  const fs::path d = fresh_dir("lock");
  const SweepOutput o{d, kSettings, false}, resume{d, kSettings, true};
  auto refused = [&](const std::string& want) {
    try {
      const auto second = prepare_sweep_folder(resume);
    } catch (const SweepFolderError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "a second run was let in (" << want << ")";
  };
  {
    const auto first = prepare_sweep_folder(o);
    refused("in use by another gyrobench sweep (pid " + std::to_string(getpid()));
  }
  EXPECT_NO_THROW((void)prepare_sweep_folder(resume));  // the first run ended: free
  {
    const sweep_detail::RankLock left_behind(d, 1);  // a rank of a killed run, still writing
    refused("ranks of an earlier run still write to it (rank 1 pid " + std::to_string(getpid()));
  }
  EXPECT_NO_THROW((void)prepare_sweep_folder(resume));
  fs::remove_all(d);
}
