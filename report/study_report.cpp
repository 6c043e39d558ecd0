// The study report (gyrobench study): one case file's deviations, the §7 bound beside them and
// the cheapest solver to each accuracy target, rendered from a StudyDocument.  Nothing here
// solves; the cheapest solvers are picked from the document's rows.
#include "gyrobench/report/report.hpp"

#include "report_files.hpp"

#include "gyrobench/results/json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>

namespace gyro::report {

namespace {

std::optional<double> value_of(const StudyDocument& d, const std::string& name) {
  for (const auto& [k, v] : d.summary)
    if (k == name) return v;
  return std::nullopt;
}

std::string num(const std::optional<double>& v, const char* spec = "{:.3g}") {
  return v ? fmt::format(fmt::runtime(spec), *v) : std::string("-");
}

// Per solver, the first rung of its ladder (loose to tight: the least work) within `target` —
// not the fastest-timed one: rungs of the same work differ in time only by the machine's noise;
// sorted by CPU time.
std::vector<const BenchRow*> cheapest(const StudyDocument& d, double target) {
  std::map<std::string, const BenchRow*> best;
  for (const BenchRow& r : d.rows) {
    if (!(r.rel_error <= target)) continue;
    auto& b = best[r.solver];
    if (!b) b = &r;
  }
  std::vector<const BenchRow*> out;
  for (const auto& [id, r] : best) out.push_back(r);
  std::sort(out.begin(), out.end(), [](const BenchRow* a, const BenchRow* b) {
    return a->cpu_time_us != b->cpu_time_us ? a->cpu_time_us < b->cpu_time_us : a->solver < b->solver;
  });
  return out;
}

Table rows_table(const std::string& name, const std::vector<const BenchRow*>& rows) {
  Table t{name,
          {},
          {"solver", "setting", "rel linf error", "RHS evaluations", "matrix exponentials", "steps",
           "CPU time per solve [us]", "cv"},
          {}};
  for (const BenchRow* r : rows)
    t.rows.push_back({r->solver, r->rung, fmt::format("{:.2e}", r->rel_error), std::to_string(r->counters.rhs_evals),
                      std::to_string(r->counters.matrix_exponentials), std::to_string(r->counters.steps_accepted),
                      fmt::format("{:.1f}", r->cpu_time_us), fmt::format("{:.2f}", r->cv)});
  return t;
}

}  // namespace

Report build_study_report(const StudyDocument& study, const std::string& renderer_version) {
  Report out;
  out.title = "gyrobench study: " + study.c.id;
  Doc& d = out.doc;
  const std::string& id = study.c.id;
  if (!is_file_name_part(id)) throw ReportInputError("case id '" + id + "' cannot be a file name");
  d.h(1, "Study: " + study.c.title);
  d.p("Case `" + id + "` from `" + study.c.section + "`: " + study.c.equations.text_beside(study.c.paper) +
      ".  Reference: " + study.c.reference + ".");
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& [k, v] : study.c.parameters) rows.push_back({k, fmt::format("{:.6g}", v)});
    d.table({"parameter", "value"}, rows);
  }
  // ---- the track, the deviations ------------------------------------------------------------------
  // A figure of the case's, drawn where its section is: the track's (track-*) under the track.
  auto draw = [&](bool track_part) {
    for (const Figure& f : study.c.figures) {
      if (f.series.empty() || (f.name.rfind("track-", 0) == 0) != track_part) continue;
      const std::string stem = id + "-" + f.name;
      check_figure(f, stem);
      for (const auto& p : out.figures)
        if (p.stem == stem) throw ReportInputError("figure '" + stem + "' is given twice");
      out.figures.push_back({stem, f});
      d.image("figures/" + stem + ".png", f.title);
    }
  };
  for (const Table& t : study.c.tables)
    if (t.name == "track") {
      d.h(2, "The recorded track");
      d.p("What the log was read as, by the rules of docs/tracks.md (the summary `gyrobench track` prints):");
      d.table(t.header, t.rows);
      draw(true);
    }
  d.h(2, "Deviations");
  draw(false);
  d.table({"quantity", "largest", "at t [s]"},
          {{"tilt |alpha + i beta| [arcmin]", num(value_of(study, "max_tilt_arcmin")),
            num(value_of(study, "t_max_tilt_s"), "{:.6g}")},
           {"|alpha| [arcmin]", num(value_of(study, "max_abs_alpha_arcmin")), ""},
           {"|beta| [arcmin]", num(value_of(study, "max_abs_beta_arcmin")), ""},
           {"|gamma| [arcmin]", num(value_of(study, "max_abs_gamma_arcmin")), ""},
           {"|delta| [arcmin]", num(value_of(study, "max_abs_delta_arcmin")), ""}});
  // ---- §7 ---------------------------------------------------------------------------------------
  d.h(2, "Bulgakov's worst-case bound (Roitenberg section 7)");
  if (const auto wm = value_of(study, "W_m_inf_arcmin")) {
    d.table(
        {"quantity", "value"},
        {{"largest ballistic deviation |W| on this track [arcmin]", num(value_of(study, "max_W_arcmin"))},
         {"at t [s]", num(value_of(study, "t_max_W_s"), "{:.6g}")},
         {"W_m(inf) (7.37) for v_m [arcmin]", num(wm)},
         {"|W| / W_m(inf)", num(value_of(study, "max_W_over_W_m_inf"))},
         {"v_m: the smallest circle holding the track's velocities [m/s]", num(value_of(study, "v_m_m_s"), "{:.4g}")},
         {"largest velocity change [m/s]", num(value_of(study, "largest_velocity_change_m_s"), "{:.4g}")},
         {"largest speed [m/s]", num(value_of(study, "max_speed_m_s"), "{:.4g}")},
         {"|W|, |Theta| at the start [arcmin]", num(value_of(study, "start_W_Theta_arcmin"))}});
  } else {
    d.p("Not evaluated for this case (see the notes).");
  }
  // ---- cost -------------------------------------------------------------------------------------
  d.h(2, "The cheapest solver to each accuracy target");
  std::string csv_cheapest =
      "target,solver,setting,rel_error,rhs_evals,matrix_exponentials,steps_accepted,cpu_time_us,cv\n";
  for (double target : study.targets) {
    const std::vector<const BenchRow*> best = cheapest(study, target);
    d.h(3, fmt::format("Target {:.0e}", target));
    if (best.empty()) {
      d.p("No solver reached it.");
      continue;
    }
    // Fewest right-hand-side evaluations among the integrators: the exact propagator evaluates
    // none (its work is matrix exponentials), so it is not ranked by them.
    const BenchRow* fewest = nullptr;
    for (const BenchRow* r : best)
      if (r->counters.rhs_evals > 0 && (!fewest || r->counters.rhs_evals < fewest->counters.rhs_evals)) fewest = r;
    std::string text = fmt::format("Cheapest in CPU time: `{}` ({}) at {:.1f} us per solve", best.front()->solver,
                                   best.front()->rung, best.front()->cpu_time_us);
    if (fewest)
      text += fmt::format("; fewest right-hand-side evaluations: `{}` ({}) with {}", fewest->solver, fewest->rung,
                          fewest->counters.rhs_evals);
    d.p(text + fmt::format(".  Every solver's cheapest setting within {:.0e} (the exact propagator's work is its "
                           "matrix exponentials):",
                           target));
    d.table(rows_table({}, best));
    for (const BenchRow* r : best)
      csv_cheapest += fmt::format("{:.0e},{},{},{:.6e},{},{},{},{:.3f},{:.3f}\n", target, r->solver, r->rung,
                                  r->rel_error, r->counters.rhs_evals, r->counters.matrix_exponentials,
                                  r->counters.steps_accepted, r->cpu_time_us, r->cv);
  }
  {
    Figure wp{"work-precision",
              id + ": error against CPU time per solve",
              "CPU time per solve [us]",
              "rel linf error",
              true,
              true,
              {}};
    std::map<std::string, Series> by;
    std::vector<std::string> order;
    for (const BenchRow& r : study.rows) {
      if (!by.count(r.solver)) order.push_back(r.solver);
      Series& s = by[r.solver];
      s.label = r.solver;
      s.points = true;
      s.x.push_back(r.cpu_time_us);
      s.y.push_back(std::max(r.rel_error, 1e-17));
    }
    for (const auto& sid : order) wp.series.push_back(by[sid]);
    if (!wp.series.empty()) {
      const std::string stem = id + "-" + wp.name;
      check_figure(wp, stem);
      out.figures.push_back({stem, wp});
      d.image("figures/" + stem + ".png", wp.title);
    }
  }
  // ---- notes, environment, files -----------------------------------------------------------------
  d.h(2, "Notes");
  d.list(study.notes);
  d.h(2, "Environment");
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& [k, v] : study.environment) rows.push_back({k, v});
    rows.push_back({"figures drawn by", renderer_version.empty() ? "unknown" : renderer_version});
    d.table({"item", "value"}, rows);
  }
  d.p("Files: `study.json` (this study in the results schema, gyrobench.study), `deviations.csv`, `costs.csv` (every "
      "rung measured), `cheapest.csv`.");
  out.files.emplace_back("study.json", study_document_json(study));
  {
    std::string csv;
    if (!study.c.figures.empty() && !study.c.figures.front().series.empty()) {
      const Figure& f = study.c.figures.front();
      csv = "t_s";
      std::size_t rows = 0;
      std::vector<const Series*> cols;
      for (const Series& s : f.series)
        if (s.x.size() == f.series.front().x.size()) {  // the time series, not the bound's line
          cols.push_back(&s);
          csv += "," + csv_field(s.label + " [arcmin]");
          rows = s.x.size();
        }
      csv += "\n";
      for (std::size_t i = 0; i < rows; ++i) {
        csv += fmt::format("{:.17g}", cols.front()->x[i]);
        for (const Series* s : cols) csv += fmt::format(",{:.17g}", s->y[i]);
        csv += "\n";
      }
    }
    out.files.emplace_back("deviations.csv", csv);
  }
  {
    std::string csv =
        "solver,setting,parameter,rel_error,rhs_evals,matrix_exponentials,steps_accepted,steps_rejected,cpu_time_us,"
        "cv\n";
    for (const BenchRow& r : study.rows)
      csv += fmt::format("{},{},{:.6g},{:.6e},{},{},{},{},{:.3f},{:.3f}\n", r.solver, r.rung, r.parameter, r.rel_error,
                         r.counters.rhs_evals, r.counters.matrix_exponentials, r.counters.steps_accepted,
                         r.counters.steps_rejected, r.cpu_time_us, r.cv);
    out.files.emplace_back("costs.csv", csv);
  }
  out.files.emplace_back("cheapest.csv", csv_cheapest);
  return out;
}

}  // namespace gyro::report
