// Figures drawn with gnuplot (Debian's gnuplot-nox): a data file and a script per figure,
// rendered to PNG (pngcairo) and SVG.  gnuplot rather than matplotlib: one small Debian
// package with no Python stack, scripts that stay readable beside the data they plot.
#pragma once

#include "gyrobench/verification/case.hpp"

#include <filesystem>
#include <string>

namespace gyro::cli {

// The gnuplot version string, or empty if gnuplot is not installed.
std::string gnuplot_version();

// Writes dir/<stem>.dat and dir/<stem>.gp and runs gnuplot to make dir/<stem>.png and
// dir/<stem>.svg.  Non-positive values are dropped from log axes.  Throws std::runtime_error
// if gnuplot fails.
void render(const Figure& fig, const std::filesystem::path& dir, const std::string& stem);

}  // namespace gyro::cli
