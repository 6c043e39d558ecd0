// How `gyrobench sweep` talks to its other ranks: through MPI when the program is built with it
// (GYRO_WITH_MPI) and runs under a launcher (mpirun, srun: the launcher's environment says so),
// alone otherwise.  MPI is initialised only here, by the sweep, and only under a launcher: every
// other command, and a sweep started by hand, never touches it.
#pragma once

#include "gyrobench/sweeps/sweep.hpp"

#include <memory>
#include <string>

namespace gyro::cli {

// The launcher's ranks on this node and in all (from its environment), 1 and 1 without one.
struct LaunchInfo {
  int world_size = 1, world_rank = 0, local_size = 1;
  bool launched = false;
};
LaunchInfo launch_info();

// MPI's world under a launcher; one process otherwise.  Throws UsageError if a launcher started
// several ranks of a gyrobench built without MPI (each would do the whole sweep).
std::unique_ptr<SweepComm> make_program_comm();

// "Open MPI 4.1.4" or "" (built without MPI), for messages and --help.
std::string mpi_library_version();

}  // namespace gyro::cli
