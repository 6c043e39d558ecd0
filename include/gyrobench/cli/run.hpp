// The command-line program as a function: a program of its own registers its solvers
// (gyro::register_solver) and then calls run(), and gets every command of gyrobench with them.
#pragma once

namespace gyro::cli {

// gyrobench's main: parses argv, runs the command, returns the exit code (0 ok, 1 a check, a
// solve or a write failed, 2 bad usage or input).
int run(int argc, char** argv);

}  // namespace gyro::cli
