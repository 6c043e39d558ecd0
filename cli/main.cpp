// gyrobench: verify and benchmark ODE integrators on the classical theory of gyroscopic
// verticals (Roitenberg 1943, Merkin 1963).
#include "gyrobench/cli/run.hpp"

int main(int argc, char** argv) { return gyro::cli::run(argc, argv); }
