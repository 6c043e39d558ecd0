// What the sweep suites share: in-process ranks (a comm whose collectives meet at a barrier), the
// sweep run on them, a test job with ties, failures and groups, and a folder's sample lines.
#pragma once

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

namespace gyro::test {

namespace fs = std::filesystem;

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
inline SweepResult run_ranks(const SweepJob& j, int ranks, int threads, const SweepOutput& out = {}) {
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
inline SweepJob job(long n, long block) {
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

inline std::string summary(const SweepJob& j, int ranks, int threads, const SweepOutput& out = {}) {
  SweepDocument d;
  d.sweep = "test";
  d.samples = j.samples;
  d.groups = run_ranks(j, ranks, threads, out).groups;
  return sweep_document_json(d);
}

inline fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gyro_test_sweep_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

inline std::multiset<std::string> sample_lines(const fs::path& dir) {
  std::multiset<std::string> lines;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("samples-", 0) == 0) {
      std::ifstream in(e.path());
      for (std::string l; std::getline(in, l);) lines.insert(l);
    }
  return lines;
}

}  // namespace gyro::test
