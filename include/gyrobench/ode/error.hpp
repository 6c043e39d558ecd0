// gyrobench's errors: one root, three kinds.  The kind says whose the problem is, and with it
// the command line's exit code (cli/run.cpp: exit_code_of):
//   InputError     the input was wrong — an option, a case's parameter outside its domain, a
//                  malformed case file or results file, a model refusing what it was given: exit 2;
//   FailureError   the work failed — a solve broke down, a reference could not be computed, a
//                  write did not complete: exit 1;
//   InternalError  gyrobench itself went wrong — an invariant broken, a numerical search that did
//                  not converge on valid input: exit 3.
// Every message is one line, ready for stderr.  The lowest layer holds them, so every layer throws
// the same types.
#pragma once

#include <stdexcept>

namespace gyro {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputError : public Error {
 public:
  using Error::Error;
};

class FailureError : public Error {
 public:
  using Error::Error;
};

class InternalError : public Error {
 public:
  using Error::Error;
};

}  // namespace gyro
