// The exit code follows from the kind of error (gyrobench/ode/error.hpp), not from where it is
// caught: every error type gyrobench throws, and the standard library's, against its code.
#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/cli/run.hpp"
#include "gyrobench/models/domain_error.hpp"
#include "gyrobench/ode/error.hpp"
#include "gyrobench/report/report.hpp"
#include "gyrobench/results/json.hpp"
#include "gyrobench/solvers/timeline.hpp"
#include "gyrobench/sweeps/sweep.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <new>
#include <system_error>

using gyro::cli::exit_code_of;

// The input's fault: exit 2, whichever layer found it.
TEST(Errors, InputErrorsExitTwo) {
  EXPECT_EQ(exit_code_of(gyro::InputError("x")), 2);
  EXPECT_EQ(exit_code_of(gyro::CaseInputError("a parameter outside its domain")), 2);
  EXPECT_EQ(exit_code_of(gyro::SolverUsageError("dt must be > 0")), 2);
  EXPECT_EQ(exit_code_of(gyro::ProblemError("output times not finite")), 2);
  EXPECT_EQ(exit_code_of(gyro::roitenberg::ClosedFormDomainError("kr < s^2/4")), 2);
  EXPECT_EQ(exit_code_of(gyro::ResultsError("verify.json: not JSON")), 2);
  EXPECT_EQ(exit_code_of(gyro::report::ReportInputError("a figure given twice")), 2);
  EXPECT_EQ(exit_code_of(gyro::SweepFolderError("not a sweep folder of ours")), 2);
}

// The work's failure: exit 1.
TEST(Errors, FailuresExitOne) {
  EXPECT_EQ(exit_code_of(gyro::FailureError("x")), 1);
  EXPECT_EQ(exit_code_of(gyro::SolveFailure("step limit reached")), 1);
  // The system's own errors are failures of the work too (a full disk, no memory).
  EXPECT_EQ(
      exit_code_of(std::filesystem::filesystem_error("rename", std::make_error_code(std::errc::no_space_on_device))),
      1);
  EXPECT_EQ(exit_code_of(std::bad_alloc()), 1);
}

// gyrobench's own fault: exit 3 — a numerical search that did not converge on valid input is not
// "your input was wrong".
TEST(Errors, InternalErrorsExitThree) {
  EXPECT_EQ(exit_code_of(gyro::InternalError("brent_min: no convergence in 200 iterations")), 3);
  EXPECT_EQ(exit_code_of(std::logic_error("an invariant broken")), 3);
  EXPECT_EQ(exit_code_of(std::out_of_range("vector::at")), 3);
}
