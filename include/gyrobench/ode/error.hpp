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

#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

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

// Bytes from a user's file quoted in a message keep it one line: control characters (a CR, a
// NUL, a tab) are written as \xNN.
inline std::string one_line(std::string_view s) {
  std::string o;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", u);
      o += buf;
    } else {
      o += c;
    }
  }
  return o;
}

}  // namespace gyro
