// The design-sweep report (gyrobench sweep case --out DIR): per grid point of the instrument's
// parameters, the largest deviation over the sweep's manoeuvres, its distribution and the §7
// bound, as a table and heat maps of the plane — rendered from the sweep's summary (a
// SweepDocument).  Nothing here solves.
#include "gyrobench/report/report.hpp"

#include "report_files.hpp"

#include "gyrobench/results/json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace gyro::report {

namespace {

const SweepStat* stat_of(const SweepGroup& g, const std::string& name) {
  for (const auto& s : g.outputs)
    if (s.name == name && s.count > 0) return &s;
  return nullptr;
}

std::string num(const SweepStat* s, double v) { return s ? fmt::format("{:.4g}", v) : std::string("-"); }

// The sorted distinct values of a group input: the grid's axis.
std::vector<double> axis(const SweepDocument& d, std::size_t k) {
  std::set<double> v;
  for (const auto& g : d.groups)
    if (k < g.inputs.size()) v.insert(g.inputs[k].second);
  return {v.begin(), v.end()};
}

}  // namespace

std::vector<SweepOutputView> design_sweep_views(const SweepDocument& sweep) {
  const std::vector<SweepOutputView> all = {{"max_tilt_arcmin", "largest tilt [arcmin]"},
                                            {"max_W_over_W_m_inf", "largest |W| / W_m(inf)"}};
  std::vector<SweepOutputView> shown;
  for (const auto& v : all) {
    bool any = false;
    for (const auto& g : sweep.groups) any = any || stat_of(g, v.output) != nullptr;
    if (any) shown.push_back(v);
  }
  return shown;
}

namespace {

// The grid's parameters: one or two, the same in every group.
std::vector<std::string> grid_parameters(const SweepDocument& sweep) {
  if (!is_file_name_part(sweep.case_id))
    throw ReportInputError("case id '" + sweep.case_id + "' cannot be a file name");
  if (sweep.groups.empty()) throw ReportInputError("the sweep has no groups");
  const std::size_t nin = sweep.groups.front().inputs.size();
  if (nin < 1 || nin > 2) throw ReportInputError("a design sweep's grid has 1 or 2 parameters");
  for (const auto& g : sweep.groups)
    if (g.inputs.size() != nin) throw ReportInputError("the sweep's groups have different parameters");
  std::vector<std::string> names;
  for (const auto& [k, x] : sweep.groups.front().inputs) names.push_back(k);
  return names;
}

// Every grid point: its parameters, samples, failures, and each output's largest value and 99%
// quantile bound.
Table grid_table(const SweepDocument& sweep, const std::vector<SweepOutputView>& views,
                 const std::vector<std::string>& params, const std::string& csv_name) {
  Table t;
  t.name = csv_name;
  t.header = params;
  t.header.push_back("samples");
  t.header.push_back("failed");
  for (const auto& v : views) {
    t.header.push_back(v.label + " max");
    t.header.push_back(v.label + " p99 <=");
  }
  for (const auto& g : sweep.groups) {
    std::vector<std::string> row;
    for (const auto& [k, x] : g.inputs) row.push_back(fmt::format("{:.6g}", x));
    row.push_back(std::to_string(g.samples));
    row.push_back(std::to_string(g.failed));
    for (const auto& v : views) {
      const SweepStat* s = stat_of(g, v.output);
      row.push_back(num(s, s ? s->max : 0));
      row.push_back(num(s, s ? sweep_quantile_bound(*s, 0.99) : 0));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

// An instrument key with its unit, for an axis: the case file's keys name their unit by suffix
// (damping_time_min, free_period_min), s, k and r are rates (docs/case-files.md).
std::string axis_label(const std::string& key) {
  auto ends = [&](const char* suffix) {
    const std::string x(suffix);
    return key.size() > x.size() && key.compare(key.size() - x.size(), x.size(), x) == 0;
  };
  if (ends("_min")) return key + ", min";
  if (ends("_deg")) return key + ", deg";
  if (ends("_m_s")) return key + ", m/s";
  if (ends("_s")) return key + ", s";
  if (key == "s" || key == "k" || key == "r") return key + ", 1/s";
  return key;
}

// One output over the grid: a heat map of the plane, or a line over one parameter.
void grid_figure(Report& out, const SweepDocument& sweep, const SweepOutputView& v,
                 const std::vector<std::string>& params) {
  const bool plane = params.size() == 2;
  const std::vector<double> xs = axis(sweep, 0), ys = plane ? axis(sweep, 1) : std::vector<double>{0.0};
  Figure f;
  std::optional<HeatMap> heat;
  f.name = v.output;
  f.title = sweep.case_id + ": " + v.label + ", the largest over each point's samples";
  f.xlabel = axis_label(params[0]);
  if (plane) {
    HeatMap h;
    h.x = xs;
    h.y = ys;
    h.z.assign(xs.size() * ys.size(), NAN);
    h.zlabel = v.label;
    for (const auto& g : sweep.groups) {
      const auto ix = static_cast<std::size_t>(std::lower_bound(xs.begin(), xs.end(), g.inputs[0].second) - xs.begin());
      const auto iy = static_cast<std::size_t>(std::lower_bound(ys.begin(), ys.end(), g.inputs[1].second) - ys.begin());
      if (const SweepStat* s = stat_of(g, v.output)) h.z[iy * xs.size() + ix] = s->max;
    }
    f.ylabel = axis_label(params[1]);
    heat = std::move(h);
  } else {
    f.ylabel = v.label;
    Series s{v.label, {}, {}, true};
    for (const auto& g : sweep.groups)
      if (const SweepStat* st = stat_of(g, v.output)) {
        s.x.push_back(g.inputs[0].second);
        s.y.push_back(st->max);
      }
    f.series.push_back(std::move(s));
  }
  const std::string stem = sweep.case_id + "-" + f.name;
  check_figure(f, stem);
  for (const auto& p : out.figures)
    if (p.stem == stem) throw ReportInputError("figure '" + stem + "' is given twice");
  out.figures.push_back({stem, f, std::move(heat)});
  out.doc.image("figures/" + stem + ".png", f.title);
}

}  // namespace

void add_sweep_section(Report& out, const SweepDocument& sweep, const std::vector<SweepOutputView>& views, int level,
                       const std::string& csv_name) {
  Doc& d = out.doc;
  const std::vector<std::string> params = grid_parameters(sweep);
  const std::string grid = params.size() == 2 ? params[0] + " x " + params[1] : params[0];
  d.h(level, "Design sweep: " + sweep.case_id);
  long samples = 0, failed = 0;
  for (const auto& g : sweep.groups) {
    samples += g.samples;
    failed += g.failed;
  }
  d.p(fmt::format(
      "Case `{}` solved by `{}` at {} grid point(s) over {}, {} sample(s) in all ({} per point){}.  Each "
      "sample is one manoeuvre; a point's value below is its largest over its samples, with the 99% "
      "quantile's bound (a histogram bin of 1/50 decade) beside it.",
      sweep.case_id, sweep.solver, sweep.groups.size(), grid, samples, samples / static_cast<long>(sweep.groups.size()),
      failed ? fmt::format(", {} failed (see summary.json)", failed) : std::string()));
  const Table t = grid_table(sweep, views, params, csv_name);
  for (const auto& v : views) grid_figure(out, sweep, v, params);
  d.p("Every grid point (also " + csv_name + ".csv):");
  d.table(t);
  out.files.emplace_back(csv_name + ".csv", csv_table(t));
}

Report build_sweep_report(const SweepDocument& sweep, const std::vector<SweepOutputView>& views,
                          const std::string& renderer_version) {
  Report out;
  out.title = "gyrobench sweep: " + sweep.case_id;
  add_sweep_section(out, sweep, views, 1, "grid");
  Doc& d = out.doc;
  d.h(2, "Environment");
  d.table({"item", "value"}, {{"figures drawn by", renderer_version.empty() ? "unknown" : renderer_version}});
  d.p("Beside this folder: `summary.json` (the sweep in the results schema, gyrobench.sweep: every point's "
      "distributions) and the samples' shards.");
  return out;
}

}  // namespace gyro::report
