#include "environment.hpp"

#include "gyrobench_build_config.hpp"
#include "gyrobench_commit.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <unistd.h>

#include <ctime>
#include <fstream>

namespace gyro::cli {

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      const std::string v = line.substr(line.find(':') + 1);
      const auto b = v.find_first_not_of(' ');
      return b == std::string::npos ? std::string() : v.substr(b);
    }
  return {};
}

}  // namespace

std::vector<std::pair<std::string, std::string>> build_environment() {
  std::vector<std::pair<std::string, std::string>> e;
  auto add = [&](std::string k, std::string v) { e.emplace_back(std::move(k), std::move(v)); };
  add("gyrobench version", GYRO_VERSION);
  add("compiler", GYRO_BUILD_COMPILER);
  add("build type", GYRO_BUILD_TYPE);
  add("compiler flags", GYRO_BUILD_CXX_FLAGS);
  add("Boost", GYRO_BUILD_BOOST);
  add("Eigen", GYRO_BUILD_EIGEN);
  const std::string sundials = GYRO_BUILD_SUNDIALS;
  add("SUNDIALS (CVODE)", sundials.empty() ? "not built (cvode_adams and cvode_bdf absent)" : sundials);
  add("nlohmann-json", GYRO_BUILD_NLOHMANN_JSON);
  add("fmt", GYRO_BUILD_FMT);
  add("CLI11", GYRO_BUILD_CLI11);
  add("GeographicLib (Merkin's second reference)", GYRO_BUILD_GEOGRAPHICLIB);
  const std::string cpu = cpu_model();
  add("CPU", (cpu.empty() ? std::string("unknown") : cpu) + ", " + std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) +
                 " cores online");
  add("date", fmt::format("{:%Y-%m-%d %H:%M} UTC", fmt::gmtime(std::time(nullptr))));
  add("code commit", GYRO_BUILD_COMMIT);
  return e;
}

std::string version_text() {
  auto part = [](const std::string& version, const std::string& built, const std::string& absent) {
    return version.empty() ? absent : built + version;
  };
  return fmt::format("gyrobench {}\ncommit: {}\nbuild type: {} ({})\n", GYRO_VERSION, GYRO_BUILD_COMMIT,
                     GYRO_BUILD_TYPE, GYRO_BUILD_COMPILER) +
         "CVODE: " + part(GYRO_BUILD_SUNDIALS, "SUNDIALS ", "not built (no cvode_adams, cvode_bdf)") + "\n" +
         "MPI: " + part(GYRO_BUILD_MPI, "the MPI standard ", "not built (sweeps run on one process)") + "\n" +
         "Python module: " + part(GYRO_BUILD_PYTHON, "built for Python ", "not built") + "\n";
}

}  // namespace gyro::cli
