// gyrobench: verify and benchmark ODE integrators on the classical theory of gyroscopic
// verticals (Roitenberg 1943, Merkin 1963).
#include "args.hpp"

#include "../solvers/problem.hpp"
#include "../verification/case.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <iostream>

namespace gyro::cli {

double parse_number(std::string_view text, std::string_view what) {
  double v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || text.empty() || !std::isfinite(v))
    throw UsageError(std::string(what) + ": '" + std::string(text) + "' is not a finite number");
  return v;
}

bool is_help(std::string_view a) { return a == "--help" || a == "-h" || a == "help"; }

}  // namespace gyro::cli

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

int main(int argc, char** argv) {
  using namespace gyro::cli;
  if (argc < 2) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  const std::string_view cmd = argv[1];
  if (is_help(cmd)) {
    std::cout << kUsage;
    return kExitOk;
  }
  Args args(argc, argv, 2);
  try {
    if (cmd == "list") return cmd_list(args);
    if (cmd == "run") return cmd_run(args);
    if (cmd == "verify") return cmd_verify(args);
    if (cmd == "report") return cmd_report(args);
    if (cmd == "ballistic") return cmd_ballistic(args);
    if (cmd == "sweep") return cmd_sweep(args);
    throw UsageError("unknown command '" + std::string(cmd) + "' (try gyrobench --help)");
  } catch (const UsageError& e) {
    std::cerr << "gyrobench: " << e.what() << '\n';
    return kExitUsage;
  } catch (const gyro::CaseInputError& e) {
    std::cerr << "gyrobench: " << e.what() << '\n';
    return kExitUsage;
  } catch (const gyro::SolverUsageError& e) {
    std::cerr << "gyrobench: " << e.what() << '\n';
    return kExitUsage;
  } catch (const std::domain_error& e) {  // a closed form refused its input
    std::cerr << "gyrobench: " << e.what() << '\n';
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "gyrobench: error: " << e.what() << '\n';
    return kExitFailed;
  }
}
