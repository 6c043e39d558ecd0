// What the commands share: the usage error and exit codes, the number parsers behind the CLI11
// validators, and each command's registration on the command line (CLI11, Debian libcli11-dev).
//
// A command adds its subcommand, with its options bound to its own settings, and returns the
// action that runs it after parsing: the command line is parsed whole (an unknown option, a
// missing value, a repeated option, a number that is not one: a usage error, exit 2) before any
// command starts.
#pragma once

#include <CLI/CLI.hpp>
#include "gyrobench/ode/error.hpp"

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gyro::cli {

// Bad usage or bad input: exit code 2 with this one-line message.
class UsageError : public InputError {
 public:
  using InputError::InputError;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInternal = 3;

// Parses a whole string as a finite double; `what` names it in the error.
double parse_number(std::string_view text, std::string_view what);
// A whole number in [lo, hi], written in decimal digits ("4.5" and "1e6" are refused, never
// truncated or rounded).
long parse_integer(std::string_view text, std::string_view what, long lo, long hi);
// `s` for a one-line message: printable ASCII kept, other bytes as \xNN, at most 200 characters.
std::string printable(std::string_view s);

// CLI11 validators with parse_number's and parse_integer's rules and messages ("--rtol: 'x' is
// not a finite number"): an option's value is checked as text, then converted by CLI11.
CLI::Validator finite_number();
CLI::Validator whole_number(long lo, long hi);
// A file or folder name: refused when empty (`--json ''` would otherwise write nothing, exit 0).
CLI::Validator path_name();

// What runs a command once the command line is parsed; its exit code.
using Action = std::function<int()>;

Action add_list(CLI::App& app);
Action add_run(CLI::App& app);
Action add_verify(CLI::App& app);
Action add_report(CLI::App& app);
Action add_ballistic(CLI::App& app);
Action add_sweep(CLI::App& app);
Action add_study(CLI::App& app);
Action add_track(CLI::App& app);

}  // namespace gyro::cli
