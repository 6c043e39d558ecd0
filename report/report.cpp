// The report from stored results: the page, the CSV files and results.json, the figures to draw.
// Every number on the page is one the results hold; nothing is solved or re-measured here.
#include "gyrobench/report/report.hpp"

#include "bench_section.hpp"
#include "case_section.hpp"
#include "equations_section.hpp"
#include "report_files.hpp"

#include "gyrobench/results/json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <optional>
#include <set>

namespace gyro::report {

namespace fs = std::filesystem;

namespace {

// "%.2f" that prints tiny values as 0 (no "-0.00") — orders and slopes in labels.
std::string f2(double x) { return fmt::format("{:.2f}", std::abs(x) < 5e-3 ? 0.0 : x); }
std::string sci(double x) { return fmt::format("{:.2e}", x); }

std::string env_value(const VerifyDocument& d, const std::string& key) {
  for (const auto& [k, v] : d.environment)
    if (k == key) return v;
  return {};
}

// A stored figure as the report will draw it: its series well formed, its stem a file name.
class Builder {
 public:
  Builder(const VerifyDocument& d, Report& r) : doc_(d), out_(r) {}

  // One case's section: its checks and claims, the standard figures drawn from them, and its own.
  CaseSection section(const CaseRecord& rec) {
    CaseSection s;
    s.info = &rec;
    const std::string& id = rec.id;
    if (!is_file_name_part(id)) throw ReportInputError("case id '" + id + "' cannot be a file name");
    for (const auto& row : doc_.checks)
      if (row.case_id == id) s.rows.push_back(&row);
    for (const auto& c : doc_.claims)
      if (c.case_id == id) s.claims.push_back(&c);
    // A figure with no series (a selection of solvers without that kind) is left out, not drawn.
    auto draw = [&](const Figure& f, const std::string& caption) {
      if (f.series.empty()) return;
      const std::string stem = id + "-" + f.name;
      check_figure(f, stem);
      if (!stems_.insert(stem).second) throw ReportInputError("figure '" + stem + "' is given twice");
      out_.figures.push_back({stem, f});
      s.images.emplace_back("figures/" + stem + ".png", caption);
    };
    if (rec.kind != "asymptotic") {
      Figure et{"error-time",
                id + ": error against time (verify settings)",
                "t [s]",
                "max |error| / state scale",
                false,
                true,
                {}};
      Figure conv{"convergence", id + ": fixed-step convergence", "dt [s]", "rel linf error", true, true, {}};
      Figure tol{"tolerance", id + ": tolerance proportionality", "rtol", "rel linf error", true, true, {}};
      Figure work{
          "work-precision", id + ": work against precision", "RHS evaluations", "rel linf error", true, true, {}};
      for (const VerifyRow* row : s.rows) {
        Series ladder, wp;
        ladder.points = wp.points = true;
        wp.label = row->solver;
        for (const auto& p : row->ladder) {
          ladder.x.push_back(p.parameter);
          ladder.y.push_back(p.rel_error);
          wp.x.push_back(static_cast<double>(p.rhs_evals));
          wp.y.push_back(p.rel_error);
        }
        if (row->check == "order") {
          ladder.label = row->solver + " (order " + f2(row->measured.value_or(0)) + ")";
          conv.series.push_back(ladder);
          work.series.push_back(wp);
        } else if (row->check == "tolerance") {
          ladder.label = row->solver + (row->measured ? " (slope " + f2(*row->measured) + ")" : std::string());
          tol.series.push_back(ladder);
          work.series.push_back(wp);
        }
        if (!row->history_t.empty())
          et.series.push_back(Series{row->solver, row->history_t, row->history_rel_error, false});
      }
      draw(et,
           "Relative error against time of every solver at the verification settings (expm; adaptive rtol 1e-10; fixed "
           "step at the finest rung).");
      draw(conv, "Fixed-step solvers: error against step size; the legend gives the fitted order.");
      draw(tol, "Adaptive solvers: error against rtol (atol = rtol x state scale); the legend gives the fitted slope.");
      draw(work,
           "Work against precision: error against right-hand-side evaluations over the dt and rtol ladders (expm needs "
           "none).");
    }
    Figure cl{"claims",
              id + ": approximation error against the small parameter",
              "small parameter",
              "relative error",
              true,
              true,
              {}};
    for (const ClaimRecord* claim : s.claims) {
      if (claim->ladder.size() < 2) continue;
      Series se;
      se.points = true;
      se.label = claim->claim + (claim->observed_order ? " (order " + f2(*claim->observed_order) + ")" : std::string());
      for (const auto& p : claim->ladder) {
        se.x.push_back(p.parameter);
        se.y.push_back(p.rel_error);
      }
      cl.series.push_back(std::move(se));
    }
    draw(cl,
         "Each ladder claim: the printed approximation's error against the exact solution of the model as its small "
         "parameter shrinks; the legend gives the fitted order (three finest rungs).");
    for (const auto& f : rec.figures) draw(f, f.title);
    for (const auto& t : rec.tables)
      if (!is_file_name_part(id + "-" + t.name))
        throw ReportInputError("table '" + t.name + "' of case " + id + ": its name cannot be a file name");
    return s;
  }

 private:
  const VerifyDocument& doc_;
  Report& out_;
  std::set<std::string> stems_;
};

}  // namespace

bool is_file_name_part(const std::string& s) {
  if (s.empty() || s.size() > 96 || s[0] == '.' || s[0] == '-') return false;
  for (char ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_' && ch != '.' && ch != '=') return false;
  return true;
}

namespace {

// The page's opening: where the results come from, and the tally of verdicts and statuses.
void opening(Doc& d, const VerifyDocument& results, const std::vector<CaseSection>& sections) {
  std::map<std::string, int> verdicts, statuses;
  for (const auto& s : sections) {
    for (const VerifyRow* row : s.rows) ++verdicts[std::string(verdict_name(row->verdict))];
    for (const ClaimRecord* c : s.claims) {
      // A claim with no source is the harness's own observation, not a paper's statement: a
      // finding of it is no finding about the papers, and is counted apart.
      const bool observation = c->source.empty() && c->verdict == Verdict::finding;
      ++verdicts[observation ? std::string("observation (no paper's statement)")
                             : std::string(verdict_name(c->verdict))];
      if (!c->source.empty()) ++statuses[std::string(claim_status_name(c->status))];
    }
  }

  std::string commit = env_value(results, "code commit");
  if (commit.empty()) commit = "unknown (not recorded in the results)";
  const std::string version = env_value(results, "gyrobench version");
  d.h(1, "gyrobench report");
  d.p("Generated by `gyrobench report` (the README's main command) from results made by gyrobench " +
      (version.empty() ? std::string("of a version not recorded in them") : version) + " on code commit " + commit +
      ". Every case of Roitenberg (1943) and Merkin (1963) that gyrobench implements, run through every applicable "
      "solver against its reference, and every printed claim measured against the exact solution of the papers' own "
      "models. The numbers are also in results.json and the CSV files beside this page.");
  {
    std::string s = "Checks: ";
    for (const auto& [k, v] : verdicts) s += std::to_string(v) + " " + k + ", ";
    s += "over " + std::to_string(sections.size()) + " cases. Papers' audit: ";
    for (const auto& [k, v] : statuses) s += std::to_string(v) + " " + k + ", ";
    s.resize(s.size() - 2);
    d.p(s + ".");
  }
}

void contents(Doc& d, const std::vector<CaseSection>& sections, bool equations, bool cross_references, bool battery,
              bool bench, const std::vector<SweepDocument>& designs, const ScoresDocument* scores) {
  d.h(2, "Contents");
  {
    std::vector<std::string> items = {"The papers' errors found", "The papers' statements not measured",
                                      "The papers audited"};
    const bool systems = std::any_of(sections.begin(), sections.end(),
                                     [](const CaseSection& s) { return s.info != nullptr && !s.info->system.empty(); });
    if (systems) items.push_back("The papers' systems");
    if (equations) items.push_back("The papers' equations");
    if (cross_references) items.push_back("The papers' cross-references");
    items.push_back("Cases");
    if (battery) items.push_back("The rules' battery");
    if (scores) items.push_back(scores_section_title(*scores));
    if (bench) items.push_back("Work against time (benchmarks)");
    for (const SweepDocument& design : designs) items.push_back("Design sweep: " + design.case_id);
    items.push_back("Environment");
    for (const auto& s : sections) items.push_back(s.info->id + " — " + s.info->title);
    d.contents(items);
  }
}

// The papers' audit: the errors found, the statements not measured, every statement audited.
void audit(Doc& d, const std::vector<CaseSection>& sections) {
  d.h(2, "The papers' errors found");
  d.p("Every printed statement whose status is erratum (a misprint or wrong formula; the corrected form is given) or "
      "deviates (the printed value or approximation does not hold as printed), with the numbers.");
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& s : sections)
      for (const ClaimRecord* c : s.claims)
        if (!c->source.empty() && (c->status == ClaimStatus::erratum || c->status == ClaimStatus::deviates))
          rows.push_back({c->source.text(), c->statement, c->printed, c->computed,
                          std::string(claim_status_name(c->status)), c->detail});
    d.table({"source", "statement", "printed", "gyrobench", "status", "numbers"}, rows);
  }
  d.h(2, "The papers' statements not measured");
  d.p("Statements of the papers that gyrobench does not measure yet, each with the reason (status \"not measured\", "
      "verdict not applicable; also in paper_audit.csv).");
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& s : sections)
      for (const ClaimRecord* c : s.claims)
        if (c->status == ClaimStatus::not_measured)
          rows.push_back({c->source.text(), s.info->id, c->statement, c->detail});
    d.table({"source", "case", "statement", "why not"}, rows);
  }
  d.h(2, "The papers audited");
  d.p("Every number and claim the papers print that the cases cover: printed value, computed value, relative "
      "difference, status (confirmed; deviates beyond the printed rounding; erratum; approximation, with its measured "
      "error and order). Also in paper_audit.csv.");
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& s : sections)
      for (const ClaimRecord* c : s.claims)
        if (!c->source.empty())
          rows.push_back({c->source.text(), s.info->id, c->statement, c->printed, c->computed,
                          c->rel_diff ? sci(*c->rel_diff) : "", std::string(claim_status_name(c->status))});
    d.table({"source", "case", "statement", "printed", "gyrobench", "rel. diff.", "status"}, rows);
  }
}

// One section per case: its solvers' checks, its claims, its tables and figures.
void case_sections(Doc& d, const std::vector<CaseSection>& sections) {
  d.h(2, "Cases");
  d.p("Pass rules (docs/verification-rules.md): expm rel linf <= 1e-12; adaptive rel linf <= max(100 rtol, 2 sqrt(N) "
      "rtol "
      "steps) at rtol 1e-10 (the sum of the local errors over the accepted steps), error falling with rtol over "
      "1e-4..1e-12 (slope >= 0.5), dense output at 100 points within the same bound; fixed-step observed order "
      "= declared +- 0.15. Claims, each by its rule (column 'rule'): a ladder claim judges one quantity on its own "
      "scale (its largest value over the statement's interval) and holds when the observed order (three finest "
      "rungs) is within 0.2 of the expected one and the error at the finest rung x is at most min(0.1, (2 pi N)^2 "
      "x^p) of that scale, N the periods of the interval; a derived limit also has its leading coefficient "
      "measured against the derived one; a printed number holds within its printed precision (to its last digit; "
      "'about' and 'almost' to one significant digit); a worked example is evaluated at the point the paper names; "
      "a claim that does not hold is a finding.");
  for (const auto& s : sections) {
    const CaseRecord& info = *s.info;
    d.h(3, info.id + " — " + info.title);
    d.p(info.paper + " " + info.section + ", equations " + info.equations.text_beside(info.paper) +
        "; kind: " + info.kind + ". Reference: " + info.reference + ".");
    if (!info.parameters.empty()) {
      std::string ps = "Parameters: ";
      for (const auto& [k, v] : info.parameters)
        ps += "`" + k + "` = " + fmt::format("{:.6g}", v) + ", ";  // as --set takes it
      ps.resize(ps.size() - 2);
      d.p(ps + ".");
    }
    std::vector<std::vector<std::string>> solver_rows, claim_rows;
    for (const VerifyRow* row : s.rows) {
      if (row->check == "claim") continue;
      const auto& e = row->errors;
      const auto o = row_observed(*row);
      solver_rows.push_back(
          {row->solver, row->check, std::string(verdict_name(row->verdict)), e ? sci(e->final_rel) : "",
           e ? sci(e->linf_rel) : "", e ? sci(e->l2_rel) : "", e ? fmt::format("{:.1f}", e->scd) : "",
           o ? fmt::format("{:.3f}", *o) : "", row->expected ? fmt::format("{:.0f}", *row->expected) : "",
           std::to_string(row->counters.rhs_evals), std::to_string(row->counters.steps_accepted), row->detail});
    }
    if (!solver_rows.empty())
      d.table({"solver", "check", "verdict", "final rel", "linf rel", "l2 rel", "scd", "observed", "expected",
               "RHS evals", "steps", "measured"},
              solver_rows);
    for (const ClaimRecord* c : s.claims) {
      const auto e = claim_expected(*c), o = claim_observed(*c);
      claim_rows.push_back({c->claim, std::string(verdict_name(c->verdict)), std::string(claim_status_name(c->status)),
                            std::string(claim_rule_id(c->rule)), e ? fmt::format("{:.4g}", *e) : "",
                            o ? fmt::format("{:.4g}", *o) : "", c->statement, c->detail});
    }
    if (!claim_rows.empty())
      d.table({"claim", "verdict", "status", "rule", "expected", "observed", "statement", "measured"}, claim_rows);
    for (const auto& t : info.tables) {
      d.p(t.title + " (also " + info.id + "-" + t.name + ".csv)");
      d.table(t);
    }
    for (const auto& [src, cap] : s.images) d.image(src, cap);
  }
}

// The benchmarks, with the cases the exact propagator passed on: where the CVODE comparison is made.
void bench_part(Report& out, const VerifyDocument& results, const BenchDocument& bench) {
  std::vector<std::string> lti;
  std::set<std::string> exact, cvode;
  for (const auto& sr : results.solvers) {
    if (sr.kind == "exact") exact.insert(sr.id);
    if (sr.peer) cvode.insert(sr.id);
  }
  for (const auto& row : results.checks)
    if (exact.count(row.solver) && row.check == "accuracy" && row.verdict == Verdict::pass) lti.push_back(row.case_id);
  add_bench_section(out, bench, lti, exact, cvode);
}

void design_parts(Report& out, const std::vector<SweepDocument>& designs) {
  Doc& d = out.doc;
  std::set<std::string> swept;
  for (const SweepDocument& design : designs) {
    if (design.sweep != "case")
      throw ReportInputError("the design sweep is a '" + design.sweep + "' sweep, not 'case'");
    if (!swept.insert(design.case_id).second)
      throw ReportInputError("two design sweeps of case '" + design.case_id + "'");
    const std::string stem = design.case_id + "-design";
    add_sweep_section(out, design, design_sweep_views(design), 2, stem);
    d.p("The sweep's summary, every point's distributions in the results schema: " + stem + ".json.");
    out.files.emplace_back(stem + ".json", sweep_document_json(design));
  }
}

void environment(Doc& d, const VerifyDocument& results, const std::string& renderer_version) {
  d.h(2, "Environment");
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& [k, v] : results.environment) rows.push_back({k, v});
    if (rows.empty()) rows.push_back({"results", "made without a recorded environment"});
    rows.push_back({"figures drawn by", renderer_version.empty() ? "unknown" : renderer_version});
    d.table({"item", "value"}, rows);
  }
}

}  // namespace

Report build_report(const VerifyDocument& results, const BenchDocument* bench, const std::string& renderer_version,
                    const std::vector<SweepDocument>& designs, const BatteryDocument* battery,
                    const ScoresDocument* scores) {
  Report out;
  Builder builder(results, out);
  std::vector<CaseSection> sections;
  for (const auto& c : results.cases) sections.push_back(builder.section(c));
  add_csv(out, sections);
  // results.json: the results schema, as verify --json wrote it (environment included).
  out.files.emplace_back("results.json", verify_document_json(results));
  Doc& d = out.doc;
  opening(d, results, sections);
  contents(d, sections, !results.equations.empty(), !results.cross_references.empty(), battery != nullptr,
           bench != nullptr, designs, scores);
  audit(d, sections);
  add_systems_section(out, results);
  add_equations_section(out, results);
  add_cross_references_section(out, results);
  case_sections(d, sections);
  if (battery) add_battery_section(out, *battery, 2);
  if (scores) add_scores_section(out, *scores, 2);
  if (bench) bench_part(out, results, *bench);
  design_parts(out, designs);
  environment(d, results, renderer_version);
  return out;
}

void write_report(const Report& report, const fs::path& dir, FigureRenderer& renderer, const FigureProgress& progress) {
  fs::create_directories(dir / "figures");
  for (std::size_t i = 0; i < report.figures.size(); ++i) {
    if (progress) progress(i, report.figures.size(), report.figures[i].stem);
    if (report.figures[i].heat)
      renderer.render_heat_map(report.figures[i].figure, *report.figures[i].heat, dir / "figures",
                               report.figures[i].stem);
    else
      renderer.render(report.figures[i].figure, dir / "figures", report.figures[i].stem);
  }
  for (const auto& [name, text] : report.files) write_file(dir / name, text);
  write_file(dir / "index.md", report.doc.markdown());
  write_file(dir / "index.html", report.doc.html(report.title));
  for (const auto& ref : report.doc.references())
    if (!fs::exists(dir / ref)) throw InternalError("figure " + ref + " is on the page but was not drawn");
}

}  // namespace gyro::report
