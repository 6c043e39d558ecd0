// The sweep engine (include/gyrobench/sweeps/sweep.hpp): its combinations are exact, so any
// split of the samples over ranks, threads and blocks gives the same summary bits; its shards hold
// every sample once; a resume from a cut folder completes the sweep to the same bits.
//
// The ranks here are in-process: a comm whose gather collects what ranks 1..n-1 left before rank
// 0 runs (run_sweep's only collective), so the split logic is tested without MPI; the MPI test
// (mpi_sweep_test.sh, ctest label mpi) runs the program itself under mpirun.
#include "sweep_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <set>

namespace fs = std::filesystem;
using namespace gyro;
using namespace gyro::test;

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
