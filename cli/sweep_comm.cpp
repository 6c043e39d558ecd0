#include "sweep_comm.hpp"
#include "gyrobench/ode/error.hpp"

#include "args.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <stdexcept>
#include <string>

#ifdef GYRO_HAVE_MPI
#include <mpi.h>
#endif

namespace gyro::cli {

namespace {

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const long x = std::strtol(v, &end, 10);
  return (*end == 0 && x >= 0 && x < (1L << 30)) ? static_cast<int>(x) : fallback;
}

#ifdef GYRO_HAVE_MPI
void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw FailureError(fmt::format("MPI: {} failed (error {})", what, rc));
}

// The collectives are called by the main thread, the ticket counter by one worker thread at a
// time (the engine serialises the draws): MPI_THREAD_SERIALIZED.
class MpiComm : public SweepComm {
 public:
  MpiComm() {
    int provided = 0;
    check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided), "MPI_Init_thread");
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw FailureError(
          "MPI: this MPI library does not give MPI_THREAD_SERIALIZED (the sweep's threads draw "
          "blocks from a counter on rank 0)");
    }
    check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
    check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
  }
  // A window left open (an error between open and close) is not freed: that is collective, and
  // the other ranks are not there; the error path aborts every rank first.
  ~MpiComm() override { MPI_Finalize(); }
  // The counter: one long in a window on rank 0, read and incremented by MPI_Fetch_and_op
  // (atomic with respect to every other rank's) under a passive-target lock held by each rank
  // from open to close.
  void open_tickets() override {
    check(MPI_Win_allocate(rank_ == 0 ? static_cast<MPI_Aint>(sizeof(long)) : 0, sizeof(long), MPI_INFO_NULL,
                           MPI_COMM_WORLD, &counter_, &win_),
          "MPI_Win_allocate");
    if (rank_ == 0) *counter_ = 0;
    check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");  // the counter is 0 before any rank draws
    check(MPI_Win_lock_all(0, win_), "MPI_Win_lock_all");
  }
  long next_ticket() override {
    const long one = 1;
    long got = 0;
    check(MPI_Fetch_and_op(&one, &got, MPI_LONG, 0, 0, MPI_SUM, win_), "MPI_Fetch_and_op");
    check(MPI_Win_flush(0, win_), "MPI_Win_flush");
    return got;
  }
  void close_tickets() override {
    check(MPI_Win_unlock_all(win_), "MPI_Win_unlock_all");
    check(MPI_Win_free(&win_), "MPI_Win_free");  // collective: every rank has drawn its last ticket
    win_ = MPI_WIN_NULL;
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  std::vector<std::string> gather(const std::string& text) override {
    const int n = static_cast<int>(text.size());
    std::vector<int> sizes(rank_ == 0 ? static_cast<std::size_t>(size_) : 0), offsets(sizes.size());
    check(MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
    std::string all;
    if (rank_ == 0) {
      long total = 0;
      for (std::size_t r = 0; r < sizes.size(); ++r) {
        offsets[r] = static_cast<int>(total);
        total += sizes[r];
      }
      if (total > (1L << 31) - 1) throw FailureError("MPI: the ranks' summaries exceed 2 GB");
      all.resize(static_cast<std::size_t>(total));
    }
    check(MPI_Gatherv(text.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD),
          "MPI_Gatherv");
    std::vector<std::string> out;
    for (std::size_t r = 0; r < sizes.size(); ++r)
      out.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(sizes[r])));
    return out;
  }
  std::string broadcast(const std::string& text) override {
    int n = static_cast<int>(text.size());
    check(MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
    std::string out = rank_ == 0 ? text : std::string(static_cast<std::size_t>(n), '\0');
    check(MPI_Bcast(out.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
    return out;
  }
  void abort(int code) override { MPI_Abort(MPI_COMM_WORLD, code); }

 private:
  int rank_ = 0, size_ = 1;
  MPI_Win win_ = MPI_WIN_NULL;
  long* counter_ = nullptr;
};
#endif

}  // namespace

LaunchInfo launch_info() {
  LaunchInfo l;
  // Open MPI's mpirun, then the PMI of MPICH's hydra and of srun --mpi=pmi2.  (Not Slurm's own
  // SLURM_NTASKS: a batch script has it without any launcher.)
  for (const auto& [size, rank, local] :
       {std::array<const char*, 3>{"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_LOCAL_SIZE"},
        std::array<const char*, 3>{"PMI_SIZE", "PMI_RANK", "MPI_LOCALNRANKS"}}) {
    const int n = env_int(size, 0);
    if (n < 1) continue;
    l.launched = true;
    l.world_size = n;
    l.world_rank = env_int(rank, 0);
    l.local_size = std::max(1, env_int(local, n));
    return l;
  }
  // srun --mpi=pmix: the size comes from MPI itself.
  if (std::getenv("PMIX_RANK")) l.launched = true;
  return l;
}

std::unique_ptr<SweepComm> make_program_comm() {
  const LaunchInfo l = launch_info();
#ifdef GYRO_HAVE_MPI
  if (l.launched) return std::make_unique<MpiComm>();
#else
  if (l.launched && l.world_size > 1)
    throw UsageError(fmt::format(
        "sweep: started as {} ranks, but this gyrobench is built without MPI (each rank would run the whole "
        "sweep); build with -DGYRO_WITH_MPI=ON (Debian libopenmpi-dev) or run it once, with --threads",
        l.world_size));
#endif
  return std::make_unique<SerialComm>();
}

std::string mpi_library_version() {
#ifdef GYRO_HAVE_MPI
  char v[MPI_MAX_LIBRARY_VERSION_STRING];
  int n = 0;
  if (MPI_Get_library_version(v, &n) != MPI_SUCCESS) return "MPI";
  std::string s(v, static_cast<std::size_t>(n));
  return s.substr(0, s.find(','));
#else
  return "";
#endif
}

}  // namespace gyro::cli
