// The command-line program as a function: a program of its own registers its solvers
// (gyro::register_solver) and then calls run(), and gets every command of gyrobench with them.
#pragma once

#include <exception>

namespace gyro::cli {

// gyrobench's main: parses argv, runs the command, returns the exit code (0 ok, 1 a check, a
// solve or a write failed, 2 bad usage or input, 3 an internal error).
int run(int argc, char** argv);

// The exit code of an error, from its kind (gyrobench/ode/error.hpp): an InputError 2, a
// FailureError 1, an InternalError or a std::logic_error (a broken invariant) 3, any other
// std::exception (the system's: no memory, a file system error) 1.
int exit_code_of(const std::exception& e);

}  // namespace gyro::cli
