// How the report draws a figure.  The report decides which figures there are and writes the page
// that shows them; a FigureRenderer turns one Figure into files.  The default is gnuplot (Debian's
// gnuplot-nox): a data file and a script per figure, rendered to PNG (pngcairo) and SVG —
// gnuplot rather than matplotlib: one small Debian package with no Python stack, scripts that
// stay readable beside the data they plot.  A test gives its own renderer (one that draws
// nothing, say) to check what the report does without one.
#pragma once

#include "gyrobench/results/records.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace gyro::report {

// A value over a uniform grid (a design sweep's plane), drawn as a heat map: z[iy * x.size() + ix]
// at (x[ix], y[iy]); NaN where the grid has no value.
struct HeatMap {
  std::vector<double> x, y, z;
  std::string zlabel;
};

class FigureRenderer {
 public:
  virtual ~FigureRenderer() = default;
  // What draws the figures, for the report's environment ("gnuplot 5.4 patchlevel 4").
  virtual std::string version() const = 0;
  // Writes dir/<stem>.png and dir/<stem>.svg (and whatever it needs beside them).  Throws
  // std::runtime_error if it cannot.
  virtual void render(const Figure& fig, const std::filesystem::path& dir, const std::string& stem) = 0;
  // The same for a heat map (fig gives its title and axis labels).  A renderer without heat maps
  // throws std::runtime_error.
  virtual void render_heat_map(const Figure& fig, const HeatMap& heat, const std::filesystem::path& dir,
                               const std::string& stem);
};

// The gnuplot version string, or empty if gnuplot is not installed.
std::string gnuplot_version();

// Writes dir/<stem>.dat and dir/<stem>.gp and runs gnuplot (no shell: labels from input files
// stay text) to make dir/<stem>.png and dir/<stem>.svg.  Non-positive values are dropped from
// log axes.
class GnuplotRenderer : public FigureRenderer {
 public:
  std::string version() const override { return gnuplot_version(); }
  void render(const Figure& fig, const std::filesystem::path& dir, const std::string& stem) override;
  void render_heat_map(const Figure& fig, const HeatMap& heat, const std::filesystem::path& dir,
                       const std::string& stem) override;
};

}  // namespace gyro::report
