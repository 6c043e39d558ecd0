#include "gyrobench/ode/error.hpp"
#include "gyrobench/report/figures.hpp"

#include "report_files.hpp"
#include "spawn.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace gyro::report {

namespace {

// A gnuplot single-quoted literal: gnuplot substitutes backquoted commands and expands escapes
// only inside double quotes, so a label from an input file stays text.  Control characters
// (a newline would end the string and start a command) become spaces; a quote is doubled.
std::string quote_gp(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
      q += ' ';
    else if (c == '\'')
      q += "''";
    else
      q += c;
  }
  return q + "'";
}

}  // namespace

std::string gnuplot_version() {
  std::string out;
  if (run_program({"gnuplot", "--version"}, {}, &out) != 0) return {};
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

namespace {

// Run in the figures folder: the script names its data and outputs relative to it, so the
// committed scripts reproduce the figures from where they stand.  No shell between us and it.
void run_gnuplot(const std::filesystem::path& dir, const std::filesystem::path& gp, const std::string& stem) {
  std::string out;
  const int rc = run_program({"gnuplot", gp.filename().string()}, dir, &out);
  if (rc != 0 || !std::filesystem::exists(dir / (stem + ".png")))
    throw FailureError("gnuplot failed on " + gp.filename().string() + ": " + out.substr(0, out.find('\n')));
}

// A heat map: the grid's values as "x y z" rows, a blank line between y rows (gnuplot's grid
// format), drawn `with image`; the script for both terminals.
std::string heat_map_script(const Figure& fig, const HeatMap& h, const std::filesystem::path& dat,
                            const std::string& stem) {
  if (h.x.empty() || h.y.empty() || h.z.size() != h.x.size() * h.y.size())
    throw InternalError("heat map " + stem + ": the values do not fill the grid");
  std::ostringstream d;
  for (std::size_t iy = 0; iy < h.y.size(); ++iy) {
    for (std::size_t ix = 0; ix < h.x.size(); ++ix) {
      const double z = h.z[iy * h.x.size() + ix];
      d << fmt::format("{:.10g} {:.10g} ", h.x[ix], h.y[iy]) << (std::isfinite(z) ? fmt::format("{:.10g}", z) : "NaN")
        << '\n';
    }
    d << '\n';
  }
  write_file(dat, d.str());
  std::ostringstream g;
  g << "# " << fig.title << "\n";
  g << "set title " << quote_gp(fig.title) << " noenhanced\n";
  g << "set xlabel " << quote_gp(fig.xlabel) << " noenhanced\nset ylabel " << quote_gp(fig.ylabel) << " noenhanced\n";
  // Viridis (matplotlib's default map, van der Walt and Smith 2015), sampled at nine points:
  // perceptually uniform and monotone in lightness, so equal steps of the value look equal and
  // the map reads in grey; a rainbow's bands invent edges and wash out its middle.
  g << "set cblabel " << quote_gp(h.zlabel) << " noenhanced\n"
    << "set palette defined (0 '#440154', 1 '#472c7a', 2 '#3b518b', 3 '#2c718e', 4 '#21908d', 5 '#27ad81', "
       "6 '#5cc863', 7 '#aadc32', 8 '#fde725')\nset tics out\n";
  // Values over a decade or more, all positive: a log colour scale, so that the region of
  // interest (the smallest values) is not one colour.
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const double z : h.z)
    if (std::isfinite(z)) lo = std::min(lo, z), hi = std::max(hi, z);
  if (lo > 0 && hi >= 10 * lo) {
    // Labels at 1, 2, 5 times the powers of ten in range (gnuplot's own give one a decade).
    std::string tics;
    for (double p = std::pow(10, std::floor(std::log10(lo))); p <= hi; p *= 10)
      for (const double m : {1.0, 2.0, 5.0})
        if (m * p >= lo && m * p <= hi) tics += (tics.empty() ? "" : ", ") + fmt::format("{:g}", m * p);
    g << "set logscale cb\nset format cb '%g'\n";
    if (!tics.empty()) g << "set cbtics (" << tics << ")\n";
  }
  // The axes end at the outer cells' edges (a uniform grid: half a spacing beyond the end values).
  auto range = [&](const char* axis, const std::vector<double>& v) {
    const double half = v.size() > 1 ? 0.5 * (v.back() - v.front()) / static_cast<double>(v.size() - 1)
                                     : 0.5 * std::max(std::abs(v.front()), 1e-300);
    g << fmt::format("set {}range [{:.10g}:{:.10g}]\n", axis, v.front() - half, v.back() + half);
  };
  range("x", h.x);
  range("y", h.y);
  const std::string plot = "plot " + quote_gp(dat.filename().string()) + " using 1:2:3 with image notitle";
  for (const char* term : {"pngcairo size 960,720 font 'sans,10'", "svg size 960,720 dynamic font 'sans,10'"}) {
    const std::string ext = std::string(term).rfind("png", 0) == 0 ? ".png" : ".svg";
    g << "set terminal " << term << "\nset output " << quote_gp(stem + ext) << "\n" << plot << "\nunset output\n";
  }
  return g.str();
}

}  // namespace

void FigureRenderer::render_heat_map(const Figure&, const HeatMap&, const std::filesystem::path&,
                                     const std::string& stem) {
  throw InternalError("heat map " + stem + ": this renderer draws no heat maps");
}

void GnuplotRenderer::render_heat_map(const Figure& fig, const HeatMap& heat, const std::filesystem::path& dir,
                                      const std::string& stem) {
  const auto dat = dir / (stem + ".dat"), gp = dir / (stem + ".gp");
  write_file(gp, heat_map_script(fig, heat, dat, stem));
  run_gnuplot(dir, gp, stem);
}

void GnuplotRenderer::render(const Figure& fig, const std::filesystem::path& dir, const std::string& stem) {
  const auto dat = dir / (stem + ".dat"), gp = dir / (stem + ".gp");
  std::vector<std::size_t> kept(fig.series.size(), 0);
  {
    std::ostringstream d;
    for (std::size_t s = 0; s < fig.series.size(); ++s) {
      const auto& se = fig.series[s];
      d << "# " << se.label << '\n';
      for (std::size_t i = 0; i < se.x.size(); ++i) {
        if ((fig.logx && !(se.x[i] > 0)) || (fig.logy && !(se.y[i] > 0))) continue;
        if (!std::isfinite(se.x[i]) || !std::isfinite(se.y[i])) continue;
        d << fmt::format("{:.10g} {:.10g}\n", se.x[i], se.y[i]);
        ++kept[s];
      }
      d << "\n\n";  // gnuplot index separator
    }
    write_file(dat, d.str());
  }
  {
    std::ostringstream g;
    g << "# " << fig.title << "\n";
    g << "set title " << quote_gp(fig.title) << " noenhanced\n";
    g << "set xlabel " << quote_gp(fig.xlabel) << " noenhanced\nset ylabel " << quote_gp(fig.ylabel) << " noenhanced\n";
    g << "set grid\nset key outside right top noenhanced\n";
    if (fig.logx) g << "set logscale x\nset format x '10^{%L}'\n";
    if (fig.logy)
      g << "set logscale y\nset format y '10^{%L}'\n";
    else
      g << "set format y '%.7g'\n";  // close values stay distinct on a linear axis
    std::string plot = "plot ";
    bool any = false;
    for (std::size_t s = 0; s < fig.series.size(); ++s) {
      if (kept[s] == 0) continue;
      if (any) plot += ", \\\n     ";
      // Eight colours cycle; dash type and marker change with each cycle so that no two series
      // look alike.
      const std::string style = " lc " + std::to_string(s % 8 + 1) + " dt " + std::to_string(s / 8 + 1);
      plot += quote_gp(dat.filename().string()) + " index " + std::to_string(s) + " using 1:2 with " +
              (fig.series[s].points ? "linespoints pt " + std::to_string(s % 12 + 1) + " ps 1.0"
                                    : std::string("lines lw 1.5")) +
              style + " title " + quote_gp(fig.series[s].label);
      any = true;
    }
    if (!any) plot = "set label 1 'no data on these axes' at graph 0.4, graph 0.5\nplot [0:1][0:1] NaN notitle";
    for (const char* term : {"pngcairo size 960,600 font 'sans,10'", "svg size 960,600 dynamic font 'sans,10'"}) {
      const std::string ext = std::string(term).rfind("png", 0) == 0 ? ".png" : ".svg";
      g << "set terminal " << term << "\nset output " << quote_gp(stem + ext) << "\n" << plot << "\nunset output\n";
    }
    write_file(gp, g.str());
  }
  run_gnuplot(dir, gp, stem);
}

}  // namespace gyro::report
