// Command-line parsing helpers shared by the subcommands.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gyro::cli {

// Bad usage or bad input: exit code 2 with this one-line message.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitUsage = 2;

// Parses a whole string as a finite double; `what` names it in the error.
double parse_number(std::string_view text, std::string_view what);
// A whole number in [lo, hi] ("1e6" is one; "4.5" is refused, never truncated).
long parse_integer(std::string_view text, std::string_view what, long lo, long hi);
// `s` for a one-line message: printable ASCII kept, other bytes as \xNN, at most 200 characters.
std::string printable(std::string_view s);

// Cursor over argv.
class Args {
 public:
  Args(int argc, char** argv, int first) : v_(argv + first, argv + argc) {}
  bool done() const { return i_ >= v_.size(); }
  std::string_view peek() const { return v_[i_]; }
  std::string_view next() { return v_[i_++]; }
  // The value of option `opt` (the next argument), or UsageError.
  std::string_view value(std::string_view opt) {
    if (done()) throw UsageError("option " + std::string(opt) + " needs a value");
    return next();
  }
  // The same for an option that may be given once: a repeat is a UsageError, not "the last wins".
  std::string_view option(std::string_view opt);

 private:
  std::vector<std::string_view> v_;
  std::size_t i_ = 0;
  std::vector<std::string> seen_;  // copies: the caller's option text need not outlive the call
};

bool is_help(std::string_view a);

int cmd_list(Args& args);
int cmd_run(Args& args);
int cmd_verify(Args& args);
int cmd_report(Args& args);
int cmd_ballistic(Args& args);
int cmd_sweep(Args& args);

}  // namespace gyro::cli
