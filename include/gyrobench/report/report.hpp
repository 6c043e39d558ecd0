// The report as a library: stored results in, a report folder out.  Nothing here solves: the
// input is what `gyrobench verify --json` stored (a VerifyDocument) and, optionally, what the
// benchmarks measured (a BenchDocument); a program or a test builds the report from results it
// read or made by hand.
//
//   Report r = build_report(results, bench);   // the page, the CSV files, the figures to draw
//   write_report(r, dir, renderer);            // files into dir/, figures into dir/figures/
//
// The page (index.md and index.html, one document rendered twice) holds the papers' errors
// found, the papers' audit, every case with its checks, claims, tables and figures, the
// benchmarks' work against time when given, and the environment the results were made in.
#pragma once

#include "gyrobench/ode/error.hpp"
#include "gyrobench/report/document.hpp"
#include "gyrobench/report/figures.hpp"
#include "gyrobench/results/records.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gyro::report {

// Stored results the report cannot render as they are (a figure whose series have more x than
// y values, a name that cannot be a file name, a figure given twice): one line naming the
// problem.
class ReportInputError : public InputError {
 public:
  using InputError::InputError;
};

struct PlannedFigure {
  PlannedFigure() = default;
  PlannedFigure(std::string s, Figure f, std::optional<HeatMap> h = std::nullopt)
      : stem(std::move(s)), figure(std::move(f)), heat(std::move(h)) {}
  std::string stem;  // file stem under figures/: "<case>-<name>"
  Figure figure;
  std::optional<HeatMap> heat;  // set: drawn as this heat map (figure gives its title and labels)
};

struct Report {
  Doc doc;                                                 // index.md and index.html
  std::vector<std::pair<std::string, std::string>> files;  // file name → text (CSV, JSON)
  std::vector<PlannedFigure> figures;                      // drawn into figures/
  std::string title = "gyrobench report";                  // index.html's title
};

// The report of these results.  `renderer_version` names what will draw the figures (for the
// environment table).  Throws ReportInputError for results it cannot render.
// `designs`: design sweeps' summaries (gyrobench sweep case), each shown as its own section and
// stored as <case>-design.json (two of one case are refused).
// `battery`: the rules' battery (gyro_battery table --json), shown as its own section.
// `scores`: integrators from outside scored under the rules (benchmarks/python/score_scipy.py),
// shown as its own section.
Report build_report(const VerifyDocument& results, const BenchDocument* bench = nullptr,
                    const std::string& renderer_version = {}, const std::vector<SweepDocument>& designs = {},
                    const BatteryDocument* battery = nullptr, const ScoresDocument* scores = nullptr);
// The scores' section: each scored solver's verdict on each case (the failed checks with their
// details), its cheapest rung to each accuracy target beside gyrobench's cheapest, timed in the
// same run, and scores_checks.csv, scores_work.csv, scores.json.  Its title names the scored
// solvers' families ("SciPy under the same rules").
void add_scores_section(Report& out, const ScoresDocument& scores, int level);
std::string scores_section_title(const ScoresDocument& scores);
// The battery's section of a report: one row per integrator and check, its verdict on each case
// (a verdict the rules must not give marked), battery.csv (every row) and battery.json.
void add_battery_section(Report& out, const BatteryDocument& battery, int level);

// The study of one case (gyrobench study): its deviations and their largest values, the §7
// bound beside them, and the cheapest solver to each accuracy target, from a StudyDocument.
Report build_study_report(const StudyDocument& study, const std::string& renderer_version = {});

// One output of a design sweep as the report shows it: the output's name in the sweep's groups
// and its label with unit ("largest tilt [arcmin]").
struct SweepOutputView {
  std::string output, label;
};

// A design sweep over 1 or 2 instrument parameters (gyrobench sweep case): a table of every grid
// point (each view's largest value over the point's samples and its p99 bound) and per view a
// heat map of the plane (a line over one parameter), from the sweep's summary.
Report build_sweep_report(const SweepDocument& sweep, const std::vector<SweepOutputView>& views,
                          const std::string& renderer_version = {});
// The views a design sweep's summary has: the largest tilt, and |W| / W_m(inf) where measured.
std::vector<SweepOutputView> design_sweep_views(const SweepDocument& sweep);
// The same as a section of another report, its heading at `level`, its table as csv_name.csv.
void add_sweep_section(Report& out, const SweepDocument& sweep, const std::vector<SweepOutputView>& views, int level,
                       const std::string& csv_name);

// Called before each figure is drawn: (figures drawn so far, all figures, the stem).
using FigureProgress = std::function<void(std::size_t, std::size_t, const std::string&)>;

// Writes the report into `dir` (an existing folder the caller owns; the command that calls it
// builds in a temporary folder and moves it into place): index.md, index.html, the files, and
// every figure through `renderer` into dir/figures.  Throws std::runtime_error if a file cannot
// be written, a figure cannot be drawn, or a figure the page shows is not there afterwards.
void write_report(const Report& report, const std::filesystem::path& dir, FigureRenderer& renderer,
                  const FigureProgress& progress = {});

// A name that may become a file name: letters, digits, - _ . and =, not starting with . or -,
// at most 96 characters.
bool is_file_name_part(const std::string& s);

}  // namespace gyro::report
