// Runs a program without a shell: argv is passed as it is, so no name or label from an input
// file can become a command.  Used for gnuplot.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gyro::report {

// Runs argv[0] (looked up on PATH) in `cwd` (empty: the current folder) with INT/TERM/HUP at
// their defaults, stdin from /dev/null, stdout and stderr captured into *output (if given).
// Returns the exit status, or -1 if the program could not be started or did not exit normally.
int run_program(const std::vector<std::string>& argv, const std::filesystem::path& cwd, std::string* output);

}  // namespace gyro::report
