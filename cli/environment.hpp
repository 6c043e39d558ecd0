// The environment a result was made in, as (item, value) rows: the build (from CMake, recorded
// when it was configured and built: compiler, flags, libraries, commit), the machine
// (/proc/cpuinfo, the cores online) and the date.  Stored with the results it describes.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace gyro::cli {

std::vector<std::pair<std::string, std::string>> build_environment();

// `gyrobench --version`: the version, the commit, the build type and the optional parts (CVODE,
// MPI, the Python module), one per line.
std::string version_text();

}  // namespace gyro::cli
