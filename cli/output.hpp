// Where the commands write, and how: nothing outside a command's own output is touched, a
// document is complete or absent, and a failed write is an error, never exit 0.
//
//   * Output files (--json FILE): checked before any work (a folder, a dangling parent or a
//     name too long is bad input, exit 2); a regular file is written to a temporary file beside
//     it and renamed over it, so a reader sees the old or the new document, never half of one;
//     a device or pipe (/dev/stdout, /dev/full) is written directly and every error reported.
//   * The report folder (--out DIR): replaced only if it is empty or a report of ours (its marker
//     file kReportMarker lists the files that report wrote, and it holds no other); built beside it in a
//     temporary folder that an interrupt (INT, TERM, HUP) removes, and that the next run removes
//     when the process that made it is dead (KILL).
//   * Standard output: flushed and checked at exit (main.cpp).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>
#include "gyrobench/ode/error.hpp"

namespace gyro::cli {

// A write that failed (disk full, device error): exit code 1 with this one-line message.
class OutputError : public FailureError {
 public:
  using FailureError::FailureError;
};

// Throws UsageError unless `path` can name an output file: not a folder, its parent a folder,
// not too long.  `option` names it in the message (e.g. "--json").
void check_output_file(const std::string& path, std::string_view option);

// Throws UsageError (before any work) when the output `path` is one of `inputs`, or with
// `folder` (an output folder the command replaces) holds one: compared by identity (device and
// inode), so a link, a hard link or another spelling of the same file is caught.  A path that
// does not exist yet is no input.  `option` names it in the message.
void check_not_an_input(const std::string& path, std::string_view option, const std::vector<std::string>& inputs,
                        bool folder = false);

// Writes `content` to `path` as a whole (see above).  Throws OutputError on failure; a
// temporary file is never left behind.
void write_output_file(const std::string& path, std::string_view content);

// Writes `content` to standard output; throws OutputError if it could not be written.
void write_stdout(std::string_view content);

// The file a report folder carries to say it is one (and so may be replaced).
inline constexpr const char* kReportMarker = ".gyrobench-report";

// The report's target folder and the temporary folder it is built in.
class ReportTarget {
 public:
  // Validates --out (UsageError with a one-line message if DIR is not ours to replace),
  // removes the stale temporary folders of dead gyrobench processes beside it, creates the
  // temporary folder (with the marker and figures/) and arms the interrupt cleanup.
  // `command` ("report", "study", "sweep case") begins its messages.
  explicit ReportTarget(const std::string& out_dir, std::string command = "report");
  ~ReportTarget();  // removes the temporary folder unless commit() ran
  ReportTarget(const ReportTarget&) = delete;
  ReportTarget& operator=(const ReportTarget&) = delete;

  const std::filesystem::path& tmp() const { return tmp_; }
  const std::filesystem::path& target() const { return target_; }
  // Checks DIR again (it may have changed during the run), then moves the temporary folder into
  // place, removing the previous report.
  void commit();

 private:
  std::filesystem::path target_, tmp_;
  std::string command_;
  bool committed_ = false;
};

// Why `dir` may not be replaced by a report (empty when it may): exposed for the tests.
std::string report_target_refusal(const std::filesystem::path& dir);

}  // namespace gyro::cli
