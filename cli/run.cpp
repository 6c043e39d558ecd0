// The command line: usage, dispatch to the commands, exit codes, the check of stdout.
#include "gyrobench/cli/run.hpp"

#include "args.hpp"
#include "output.hpp"

#include "gyrobench/solvers/solve_types.hpp"
#include "gyrobench/verification/case.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace {

const char* kUsage = R"(usage: gyrobench <command> [options]

Verify and benchmark ODE integrators on the theory of gyroscopic verticals
(Roitenberg 1943, the four-gyro vertical; Merkin 1963, the Earth's oblateness).

commands:
  list     list the cases and the solvers
  run      run one case with one solver: trajectory, reference, errors, work counters
  verify   run every case with every applicable solver against its reference
  report   write the report folder: tables, figures, the papers' audit
  ballistic  the worst-case ballistic deviation of one instrument (Roitenberg §7-§9)
  sweep    parallel sweeps: the ballistic grid, a Monte Carlo over a case's seeds

'gyrobench <command> --help' describes each command.
exit codes: 0 ok, 1 a verification or a solve failed, 2 bad usage or bad input.
)";

}  // namespace

namespace {

int dispatch(std::string_view cmd, gyro::cli::Args& args) {
  using namespace gyro::cli;
  try {
    if (cmd == "list") return cmd_list(args);
    if (cmd == "run") return cmd_run(args);
    if (cmd == "verify") return cmd_verify(args);
    if (cmd == "report") return cmd_report(args);
    if (cmd == "ballistic") return cmd_ballistic(args);
    if (cmd == "sweep") return cmd_sweep(args);
    throw UsageError("unknown command '" + printable(cmd) + "' (try gyrobench --help)");
  } catch (const UsageError& e) {
    std::cerr << "gyrobench: " << e.what() << '\n';
    return kExitUsage;
  } catch (const gyro::CaseInputError& e) {
    std::cerr << "gyrobench: " << e.what() << '\n';
    return kExitUsage;
  } catch (const gyro::SolverUsageError& e) {
    std::cerr << "gyrobench: " << e.what() << '\n';
    return kExitUsage;
  } catch (const gyro::ProblemError& e) {  // a malformed problem from the input (output times)
    std::cerr << "gyrobench: " << e.what() << '\n';
    return kExitUsage;
  } catch (const std::domain_error& e) {  // a closed form refused its input
    std::cerr << "gyrobench: " << e.what() << '\n';
    return kExitUsage;
  } catch (const OutputError& e) {
    std::cerr << "gyrobench: " << e.what() << '\n';
    return kExitFailed;
  } catch (const std::exception& e) {
    std::cerr << "gyrobench: error: " << e.what() << '\n';
    return kExitFailed;
  }
}

}  // namespace

namespace gyro::cli {

int run(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  const std::string_view cmd = argv[1];
  Args args(argc, argv, 2);
  int rc = kExitOk;
  if (is_help(cmd)) std::cout << kUsage;
  else rc = dispatch(cmd, args);
  // Whatever a command printed is checked here: a full disk or a closed pipe on stdout is a
  // failure (exit 1), never a silent exit 0.
  errno = 0;
  std::cout.flush();
  const int cout_errno = errno;
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
    const int e = errno ? errno : cout_errno;
    std::cerr << "gyrobench: cannot write to standard output" << (e ? std::string(": ") + std::strerror(e) : std::string())
              << '\n';
    return rc == kExitOk ? kExitFailed : rc;
  }
  return rc;
}

}  // namespace gyro::cli
