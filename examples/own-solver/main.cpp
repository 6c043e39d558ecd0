// gyrobench with one more solver: register it, then run gyrobench's command line.
#include "tsit5.hpp"

#include <gyrobench/cli/run.hpp>
#include <gyrobench/solvers/solvers.hpp>

int main(int argc, char** argv) {
  gyro::register_solver(own::make_tsit5_solver());
  return gyro::cli::run(argc, argv);
}
