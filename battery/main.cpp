// gyro_battery: the rules' battery.
//
//   gyro_battery table [--json FILE] [--threads N] [--case-file F ...]
//                                                    every integrator of the battery through the
//                                                    rules; exit 1 if any verdict is not the
//                                                    one the rules must give
//   gyro_battery <gyrobench command> ...             gyrobench's command line with the battery's
//                                                    integrators registered (verify --solver
//                                                    wrong_heun_as_4, list, run, ...)
#include "battery.hpp"

#include "gyrobench/cases/registry.hpp"
#include "gyrobench/cli/run.hpp"
#include "gyrobench/results/json.hpp"
#include "gyrobench/verify/case.hpp"

#include <fmt/format.h>

#include <fnmatch.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

const char* kUsage =
    "usage: gyro_battery table [--json FILE] [--threads N] [--case GLOB ...] [--case-file FILE ...]\n"
    "       gyro_battery <gyrobench command> [options]   (gyrobench with the battery's integrators)\n"
    "\n"
    "table: runs every integrator of the rules' battery (honest wrappers of odeint and own loops,\n"
    "and wrong integrators, each with the flaw it has) through verify's rules on five cases, prints\n"
    "one line per integrator, case and check with the verdict expected and the one given, and\n"
    "exits 1 if any verdict is not the one the rules must give (0 otherwise, 2 for bad usage).\n"
    "  --json FILE   also write the rows (schema gyrobench.battery) to FILE (written whole)\n"
    "  --threads N   worker threads (default: the machine's cores)\n"
    "  --case GLOB   also judge every integrator on the built-in cases GLOB matches (not the\n"
    "                asymptotic ones, judged by their claims only), as on a case file; repeatable\n"
    "  --case-file FILE  also judge every integrator on the case of FILE (docs/case-files.md; a recorded\n"
    "                voyage): an honest one must pass there too, a wrong one's verdicts are recorded;\n"
    "                repeatable\n";

int usage_error(const std::string& what) {
  std::fprintf(stderr, "gyro_battery: %s\n%s", what.c_str(), kUsage);
  return 2;
}

// The whole document or nothing: a temporary file beside FILE, renamed over it.
void write_whole(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp-gyro-battery";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    f.flush();
    if (!f) {
      std::filesystem::remove(tmp);
      throw std::runtime_error("cannot write " + path);
    }
  }
  std::filesystem::rename(tmp, path);
}

int table(int argc, char** argv) {
  std::string json;
  std::vector<std::filesystem::path> case_files;
  std::vector<std::string> more_cases;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if ((a == "--json" || a == "--threads" || a == "--case-file" || a == "--case") && i + 1 >= argc)
      return usage_error(a + " needs a value");
    if (a == "--json") {
      json = argv[++i];
      if (std::filesystem::is_directory(json)) return usage_error("--json " + json + " is a folder");
    } else if (a == "--case") {
      const std::string glob = argv[++i];
      bool any = false;
      for (const auto& c : gyro::case_list())
        if (fnmatch(glob.c_str(), c->info().id.c_str(), 0) == 0) {
          more_cases.push_back(c->info().id);
          any = true;
        }
      if (!any) return usage_error("--case " + glob + ": no built-in case matches (gyro_battery list shows them)");
    } else if (a == "--case-file") {
      case_files.emplace_back(argv[++i]);
    } else if (a == "--threads") {
      const std::string v = argv[++i];
      if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos || v.size() > 4 || std::stoi(v) < 1)
        return usage_error("--threads " + v + ": give a whole number from 1 to 9999");
      threads = std::stoi(v);
    } else {
      return usage_error("unknown option " + a);
    }
  }
  const gyro::BatteryDocument doc = gyro::battery::run_battery(threads, case_files, more_cases);
  long wrong = 0;
  std::printf("%-26s %-14s %-9s %-8s %-15s %s\n", "solver", "case", "check", "expected", "got", "");
  for (const auto& r : doc.rows) {
    wrong += r.correct ? 0 : 1;
    std::printf("%-26s %-14s %-9s %-8s %-15s %s%s\n", r.solver.c_str(), r.case_id.c_str(), r.check.c_str(),
                r.expected.c_str(), std::string(gyro::verdict_name(r.got)).c_str(),
                r.correct ? "" : "WRONG VERDICT: ", r.correct ? "" : r.detail.c_str());
  }
  for (const auto& [k, v] : doc.environment)
    if (k != "cases") std::printf("calibration: %s: %s\n", k.c_str(), v.c_str());
  std::printf("battery: %zu rows, %ld wrong verdicts\n", doc.rows.size(), wrong);
  if (!json.empty()) write_whole(json, gyro::battery_document_json(doc));
  return wrong ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  gyro::battery::register_battery();
  if (argc >= 2 && std::strcmp(argv[1], "table") == 0) {
    try {
      return table(argc, argv);
    } catch (const gyro::InputError& e) {  // a case file the user gave: bad input, not the battery's failure
      std::fprintf(stderr, "gyro_battery: %s\n", e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "gyro_battery: %s\n", e.what());
      return 1;
    }
  }
  if (argc < 2) return usage_error("give a command: table, or a gyrobench command");
  return gyro::cli::run(argc, argv);
}
