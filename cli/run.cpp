// The command line: usage, dispatch to the commands, exit codes, the check of stdout.
#include "gyrobench/cli/run.hpp"

#include "args.hpp"
#include "environment.hpp"
#include "output.hpp"

#include "gyrobench/solvers/solve_types.hpp"
#include "gyrobench/verify/case.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <sstream>

namespace gyro::cli {

int exit_code_of(const std::exception& e) {
  if (dynamic_cast<const InputError*>(&e)) return kExitUsage;
  if (dynamic_cast<const FailureError*>(&e)) return kExitFailed;
  if (dynamic_cast<const InternalError*>(&e) || dynamic_cast<const std::logic_error*>(&e)) return kExitInternal;
  return kExitFailed;
}

}  // namespace gyro::cli

namespace {

const char* kDescription =
    "Verify and benchmark ODE integrators on the theory of gyroscopic verticals\n"
    "(Roitenberg 1943, the four-gyro vertical; Merkin 1963, the Earth's oblateness).";
const char* kFooter =
    "'gyrobench <command> --help' describes each command.\n"
    "exit codes: 0 ok, 1 a verification, a solve or a write failed, 2 bad usage or bad input,\n"
    "3 an internal error (gyrobench's own fault: please report it).";

// Runs the command; every error becomes one line on stderr and the exit code of its kind.
int guarded(const std::function<int()>& action) {
  try {
    return action();
  } catch (const std::bad_alloc&) {
    // Where no reader named the file it was reading (track.cpp does): the machine's memory.
    std::cerr << "gyrobench: error: out of memory\n";
    return gyro::cli::kExitFailed;
  } catch (const std::exception& e) {
    const int code = gyro::cli::exit_code_of(e);
    const char* kind = code == gyro::cli::kExitUsage      ? ""
                       : code == gyro::cli::kExitInternal ? "internal error: "
                                                          : "error: ";
    std::cerr << "gyrobench: " << kind << e.what() << '\n';
    return code;
  }
}

// The help: a command's summary (its description up to the first blank line) in the list of
// commands, its whole description in its own help.
class Help : public CLI::Formatter {
 public:
  std::string make_subcommand(const CLI::App* sub) const override {
    const std::string d = sub->get_description();
    std::stringstream out;
    CLI::detail::format_help(out, sub->get_name(), d.substr(0, d.find("\n\n")), column_width_);
    return out.str();
  }
};

// CLI11's message, said the way gyrobench says it elsewhere.
std::string usage_message(const CLI::ParseError& e, CLI::App& deepest, const std::string& next_word) {
  std::string m = e.what();
  if (const auto p = m.find(": At Most 1 required but received "); p != std::string::npos)
    return m.substr(0, p) + " is given more than once (an option takes one value)";
  if (m == "A subcommand is required") {
    std::string names;
    for (const CLI::App* s : deepest.get_subcommands([](CLI::App*) { return true; }))
      names += (names.empty() ? "" : " or ") + s->get_name();
    return "which one? " + names + (next_word.empty() ? std::string() : " ('" + next_word + "' is not one)");
  }
  return m;
}

// "sweep monte-carlo": the subcommands the parser had entered when it stopped.
std::string command_path(CLI::App& app, CLI::App** deepest) {
  std::string path;
  CLI::App* a = &app;
  for (;;) {
    const auto subs = a->get_subcommands();
    if (subs.empty()) break;
    a = subs.front();
    path += (path.empty() ? "" : " ") + a->get_name();
  }
  *deepest = a;
  return path;
}

}  // namespace

namespace gyro::cli {

int run(int argc, char** argv) {
  CLI::App app(kDescription, "gyrobench");
  app.formatter(std::make_shared<Help>());  // before the commands: they inherit it
  app.footer(kFooter);
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", version_text(),
                       "print the version, the commit, the build type and the optional parts, and exit");
  std::vector<std::pair<CLI::App*, Action>> commands;
  for (auto add : {add_list, add_run, add_verify, add_report, add_ballistic, add_sweep, add_study, add_track}) {
    Action action = add(app);
    commands.emplace_back(app.get_subcommands([](CLI::App*) { return true; }).back(), std::move(action));
  }
  int rc = kExitOk;
  const std::string first = argc >= 2 ? argv[1] : "";
  bool known = first == "--help" || first == "-h" || first == "help" || first == "--version";
  for (const auto& [cmd, action] : commands) known = known || first == cmd->get_name();
  if (argc < 2) {
    std::cerr << app.help();
    return kExitUsage;
  }
  if (!known) {
    std::cerr << "gyrobench: unknown command '" << printable(first) << "' (try gyrobench --help)\n";
    return kExitUsage;
  }
  try {
    if (first == "help") throw CLI::CallForHelp();
    app.parse(argc, argv);
    for (const auto& [cmd, action] : commands)
      if (cmd->parsed()) rc = guarded(action);
    if (!app.get_subcommands().size()) std::cout << app.help();
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();  // the help of the deepest command given
  } catch (const CLI::CallForVersion&) {
    std::cout << version_text();
  } catch (const CLI::ParseError& e) {
    CLI::App* deepest = nullptr;
    const std::string where = command_path(app, &deepest);
    // The word after the commands, for "which one? ... ('nope' is not one)".
    std::string next;
    const int depth = where.empty() ? 0 : 1 + static_cast<int>(std::count(where.begin(), where.end(), ' '));
    if (depth + 1 < argc && argv[depth + 1][0] != '-') next = argv[depth + 1];
    std::cerr << "gyrobench: " << (where.empty() ? "" : where + ": ") << printable(usage_message(e, *deepest, next))
              << '\n';
    return kExitUsage;
  }
  // Whatever a command printed is checked here: a full disk or a closed pipe on stdout is a
  // failure (exit 1), never a silent exit 0.
  errno = 0;
  std::cout.flush();
  const int cout_errno = errno;
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
    const int e = errno ? errno : cout_errno;
    std::cerr << "gyrobench: cannot write to standard output"
              << (e ? std::string(": ") + std::strerror(e) : std::string()) << '\n';
    return rc == kExitOk ? kExitFailed : rc;
  }
  return rc;
}

}  // namespace gyro::cli
