// The whole `gyrobench sweep ballistic-grid --points N --out DIR` on two threads against its limit,
// the same command on one thread with its time halved: the two cores each doing half of the
// one-thread work, with nothing serial.  The ratio to that limit is the reciprocal of the
// sweep's parallel efficiency (1: both cores used to the full).
//
//   sweep/ballistic-grid/20000, /200000   the command at --threads 2 (wall time, its manual time);
//                                         counters limit_us (half the --threads 1 time),
//                                         ratio_to_limit and efficiency (its reciprocal)
//
// Each iteration runs the one-thread and the two-thread command back to back (wall clock: a
// slow spell of this shared machine falls on both); the counters are medians over the
// iterations.  Everything the command does is in both times: the program's start, the samples,
// their shards and digests, the combined summary and its writing.  The output folder is a fresh
// one under the system's temporary folder each time, removed after.
#include "expm_limit.hpp"

#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

// Wall seconds of `GYRO_PROGRAM sweep ballistic-grid --points N --threads T --out DIR`, its output
// discarded; a negative value if it could not run or did not exit 0.
double run_sweep_command(long points, int threads, const fs::path& dir) {
  const std::string program = GYRO_PROGRAM, n = std::to_string(points), t = std::to_string(threads), out = dir.string();
  std::vector<std::string> words = {program, "sweep", "ballistic-grid", "--points", n, "--threads", t, "--out", out};
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&io, 2, "/dev/null", O_WRONLY, 0);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, program.c_str(), &io, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&io);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? secs : -1;
}

void BM_sweep_command(benchmark::State& st) {
  const long points = st.range(0);
  std::error_code ec;
  const fs::path base = fs::temp_directory_path() / ("gyro-sweep-bench-" + std::to_string(::getpid()));
  fs::create_directory(base, ec);
  if (ec) {
    st.SkipWithError(("cannot create " + base.string() + ": " + ec.message()).c_str());
    return;
  }
  std::vector<double> limits, ratios;
  for (auto _ : st) {
    const double t1 = run_sweep_command(points, 1, base / "one");
    const double t2 = run_sweep_command(points, 2, base / "two");
    fs::remove_all(base / "one", ec);
    fs::remove_all(base / "two", ec);
    if (t1 <= 0 || t2 <= 0) {
      fs::remove_all(base, ec);
      st.SkipWithError("the sweep command failed (is the program " GYRO_PROGRAM " built?)");
      return;
    }
    st.SetIterationTime(t2);
    limits.push_back(t1 / 2);
    ratios.push_back(t2 / (t1 / 2));
  }
  fs::remove_all(base, ec);
  gyro::bench::set_limit_counters(st, limits, ratios);
  st.counters["efficiency"] = 1 / gyro::bench::median(ratios);
}

}  // namespace

BENCHMARK(BM_sweep_command)
    ->Name("sweep/ballistic-grid")
    ->Arg(20000)
    ->Iterations(5)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", gyro::bench::range_min)
    ->ComputeStatistics("max", gyro::bench::range_max);
BENCHMARK(BM_sweep_command)
    ->Name("sweep/ballistic-grid")
    ->Arg(200000)
    ->Iterations(3)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", gyro::bench::range_min)
    ->ComputeStatistics("max", gyro::bench::range_max);
