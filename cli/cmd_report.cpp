// gyrobench report: every case through every applicable solver and every claim, written as a
// report folder — index.md, a self-contained index.html, results.json, CSV tables, figures
// (PNG and SVG, with the data and gnuplot scripts beside them), the papers' audit.
//
// The report is built in a temporary folder next to the target and moved into place at the
// end, so an error or an interrupted run leaves the previous report as it was.
#include "args.hpp"
#include "output.hpp"
#include "plot.hpp"
#include "report_bench.hpp"
#include "report_doc.hpp"
#include "spawn.hpp"

#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verification/case.hpp"
#include "gyrobench/results/json.hpp"
#include "gyrobench/verification/json_writer.hpp"
#include "gyrobench/verification/text.hpp"
#include "gyrobench/verification/verify.hpp"
#include "gyrobench/verification/verify_run.hpp"

#include <Eigen/Core>
#include <boost/version.hpp>
#ifdef GYRO_HAVE_CVODE
#include <sundials/sundials_config.h>
#endif

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

namespace gyro::cli {

namespace fs = std::filesystem;

namespace {

const char* kHelp = R"(usage: gyrobench report --out DIR [--from FILE] [--bench FILE]

Renders the results of a verification (every case with every applicable solver under the rules
of 'gyrobench verify', and every claim) into DIR/: index.md and a self-contained index.html (figures beside it in
DIR/figures, PNG and SVG, with their data and gnuplot scripts), results.json, accuracy.csv,
ladders.csv, claims.csv and paper_audit.csv (every printed number and claim of the papers
that the cases cover, beside what gyrobench computes).  Needs gnuplot (Debian: gnuplot-nox).

  --from FILE    the stored results of 'gyrobench verify --json FILE' (the results schema):
                 nothing is solved, the report is drawn from them.  Without it the report
                 runs the verification of every case and solver itself first
  --bench FILE   Google Benchmark's JSON (--benchmark_out) of the wp/ benchmarks of
                 build/benchmarks/gyro_benchmarks: adds error against CPU time per case, the
                 time-to-accuracy table (targets 1e-6 and 1e-10), gyrobench against CVODE on
                 the LTI cases, work_time.csv and time_to_accuracy.csv

DIR is replaced only if it does not exist, is empty, or is a report of gyrobench's (it holds
the file .gyrobench-report and nothing a report does not write); a file, a device, a symbolic
link or any other folder is refused before any work, and a file of yours inside a report
(notes.txt, say) stops the run until you move it.  The report is built in a temporary folder
beside DIR and moved into place at the end: an error or an interrupt (Ctrl-C, TERM, HUP)
removes it and leaves the previous DIR intact; the folder a killed run (KILL) leaves is
removed by the next report.

exit codes: 0 written (whatever the verdicts: they are in the report), 1 an error while
writing (disk full, ...), 2 bad usage or bad input (DIR not ours, a bad --bench file),
128 + the signal when interrupted.
)";

// gyro::format with one number, printing tiny values as 0 under "%.2f" (no "-0.00").
std::string fmt(const char* f, double x) {
  return format(f, std::abs(x) < 5e-3 && std::string(f) == "%.2f" ? 0.0 : x);
}

std::string sci(double x) { return fmt("%.2e", x); }

// A program's output, trailing newlines and spaces dropped; empty if it failed.
std::string program_output(const std::vector<std::string>& argv) {
  std::string out;
  if (run_program(argv, {}, &out) != 0) return {};
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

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

struct Environment {
  std::vector<std::pair<std::string, std::string>> items;
};

Environment environment() {
  Environment e;
  auto add = [&](std::string k, std::string v) { e.items.emplace_back(std::move(k), std::move(v)); };
  add("compiler", std::string("g++ ") + __VERSION__);
  add("build type", GYRO_BUILD_TYPE);
  add("compiler flags", GYRO_CXX_FLAGS);
  add("Boost", BOOST_LIB_VERSION);
  add("Eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                   std::to_string(EIGEN_MINOR_VERSION));
#ifdef GYRO_HAVE_CVODE
  add("SUNDIALS (CVODE)", SUNDIALS_VERSION);
#else
  add("SUNDIALS (CVODE)", "not built (cvode_adams and cvode_bdf absent)");
#endif
  add("gnuplot", gnuplot_version());
  const std::string cpu = cpu_model();
  add("CPU", (cpu.empty() ? std::string("unknown") : cpu) + ", " +
                 std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " cores online");
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  add("date", date);
  const std::string src = GYRO_SOURCE_DIR;
  std::string commit = program_output({"git", "-C", src, "rev-parse", "--short", "HEAD"});
  if (commit.empty()) commit = "unknown (not a git checkout)";
  else if (!program_output({"git", "-C", src, "status", "--porcelain", "--", "reference", "solvers", "verification", "cli"}).empty())
    commit += " + uncommitted changes";
  add("code commit", commit);
  return e;
}

// A claim's expected and observed numbers as the tables print them: the orders of a ladder claim,
// else the printed and the computed value.
std::optional<double> claim_expected(const ClaimRecord& c) { return c.expected_order ? c.expected_order : c.expected_value; }
std::optional<double> claim_observed(const ClaimRecord& c) { return c.observed_order ? c.observed_order : c.computed_value; }

// The "observed" column of a solver check: an order or a slope (an accuracy row's measure is
// its error, in its own columns).
std::optional<double> row_observed(const VerifyRow& r) {
  return r.measure == "order" || r.measure == "slope" ? r.measured : std::nullopt;
}

struct CaseReport {
  CaseRecord info;
  std::vector<VerifyRow> rows;       // solver checks (and failures inside claims)
  std::vector<ClaimRecord> claims;   // measured once, by verify_claims
  std::vector<std::pair<std::string, std::string>> figures;  // (png relative path, caption)
  std::vector<Table> tables;
};

// One case's section from the stored results: its checks and claims, and the figures drawn from
// them (nothing is solved here).
CaseReport collect(const CaseRecord& rec, const VerifyDocument& doc, const fs::path& figdir) {
  CaseReport r;
  r.info = rec;
  const std::string id = rec.id;
  for (const auto& row : doc.checks)
    if (row.case_id == id) r.rows.push_back(row);
  for (const auto& c : doc.claims)
    if (c.case_id == id) r.claims.push_back(c);
  // A figure with no series (a selection of solvers without that kind) is left out, not drawn.
  auto draw = [&](const Figure& f, const std::string& caption) {
    if (f.series.empty()) return;
    const std::string stem = id + "-" + f.name;
    render(f, figdir, stem);
    r.figures.emplace_back("figures/" + stem + ".png", caption);
  };
  if (rec.kind != "asymptotic") {
    Figure et{"error-time", id + ": error against time (verify settings)", "t [s]", "max |error| / state scale", false, true, {}};
    Figure conv{"convergence", id + ": fixed-step convergence", "dt [s]", "rel linf error", true, true, {}};
    Figure tol{"tolerance", id + ": tolerance proportionality", "rtol", "rel linf error", true, true, {}};
    Figure work{"work-precision", id + ": work against precision", "RHS evaluations", "rel linf error", true, true, {}};
    for (const auto& row : r.rows) {
      Series ladder;
      ladder.points = true;
      for (const auto& p : row.ladder) {
        ladder.x.push_back(p.parameter);
        ladder.y.push_back(p.rel_error);
      }
      Series wp;
      wp.points = true;
      wp.label = row.solver;
      for (const auto& p : row.ladder) {
        wp.x.push_back(static_cast<double>(p.rhs_evals));
        wp.y.push_back(p.rel_error);
      }
      if (row.check == "order") {
        ladder.label = row.solver + " (order " + fmt("%.2f", row.measured.value_or(0)) + ")";
        conv.series.push_back(ladder);
        work.series.push_back(wp);
      } else if (row.check == "tolerance") {
        ladder.label = row.solver + (row.measured ? " (slope " + fmt("%.2f", *row.measured) + ")" : std::string());
        tol.series.push_back(ladder);
        work.series.push_back(wp);
      }
      if (!row.history_t.empty()) et.series.push_back(Series{row.solver, row.history_t, row.history_rel_error, false});
    }
    draw(et, "Relative error against time of every solver at the verification settings (expm; adaptive rtol 1e-10; fixed step at the finest rung).");
    draw(conv, "Fixed-step solvers: error against step size; the legend gives the fitted order.");
    draw(tol, "Adaptive solvers: error against rtol (atol = rtol x state scale); the legend gives the fitted slope.");
    draw(work, "Work against precision: error against right-hand-side evaluations over the dt and rtol ladders (expm needs none).");
  }
  Figure cl{"claims", id + ": approximation error against the small parameter", "small parameter", "relative error", true, true, {}};
  for (const auto& claim : r.claims) {
    if (claim.ladder.size() < 2) continue;
    Series s;
    s.points = true;
    s.label = claim.claim + (claim.observed_order ? " (order " + fmt("%.2f", *claim.observed_order) + ")" : std::string());
    for (const auto& p : claim.ladder) {
      s.x.push_back(p.parameter);
      s.y.push_back(p.rel_error);
    }
    cl.series.push_back(std::move(s));
  }
  if (!cl.series.empty())
    draw(cl, "Each ladder claim: the printed approximation's error against the exact solution of the model as its small parameter shrinks; the legend gives the fitted order (three finest rungs).");
  for (const auto& f : rec.figures) draw(f, f.title);
  r.tables = rec.tables;
  return r;
}

std::string csv(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

void write_file(const fs::path& p, const std::string& text) { write_output_file(p.string(), text); }

std::string opt(const std::optional<double>& x) { return x ? fmt("%.6g", *x) : std::string(); }

}  // namespace

int cmd_report(Args& args) {
  std::string out_dir, bench_file, from_file;
  while (!args.done()) {
    const auto a = args.next();
    if (is_help(a)) {
      std::cout << kHelp;
      return kExitOk;
    }
    if (a == "--out") out_dir = args.option(a);
    else if (a == "--bench") bench_file = args.option(a);
    else if (a == "--from") from_file = args.option(a);
    else throw UsageError("report: unknown option '" + std::string(a) + "'");
  }
  if (out_dir.empty()) throw UsageError("report: --out DIR is required");
  if (gnuplot_version().empty())
    throw std::runtime_error("gnuplot is not installed (Debian: apt-get install gnuplot-nox)");
  // Read first: a bad benchmark file is an error before any work, and leaves DIR untouched.
  std::optional<BenchData> bench;
  if (!bench_file.empty()) bench = read_bench(bench_file);
  // The results: a stored verify document (read whole and checked before DIR is touched), or
  // this run's verification (the same rules, the cases' figures and tables included).
  std::optional<VerifyDocument> stored;
  if (!from_file.empty()) {
    try {
      stored = read_verify_document(from_file);
    } catch (const ResultsError& e) {
      throw UsageError(std::string("report: --from ") + e.what());
    }
    if (stored->cases.empty()) throw UsageError("report: --from " + from_file + ": no cases in it");
  }
  // Validates DIR (only an empty folder or a report of ours is replaced), cleans up after
  // killed runs, and arms the interrupt cleanup of the temporary folder.
  ReportTarget out(out_dir);
  const fs::path tmp = out.tmp();

  const Environment env = environment();
  VerifyDocument doc;
  if (stored) {
    doc = std::move(*stored);
  } else {
    std::vector<const Case*> cases;
    for (const auto& c : case_list()) cases.push_back(c.get());
    std::vector<const SolverInfo*> solvers;
    for (const auto& s : solver_list()) solvers.push_back(&s);
    VerifyCallbacks cb;
    std::string last;
    cb.on_progress = [&](const std::string& c, const std::string&, std::size_t, std::size_t) {
      if (c != last) std::fprintf(stderr, "report: verifying %s\n", (last = c).c_str());
    };
    doc = run_verification(cases, solvers, true, cb);
  }
  std::vector<CaseReport> reports;
  for (std::size_t i = 0; i < doc.cases.size(); ++i) {
    std::fprintf(stderr, "report: [%zu/%zu] %s\n", i + 1, doc.cases.size(), doc.cases[i].id.c_str());
    reports.push_back(collect(doc.cases[i], doc, tmp / "figures"));
  }

  // ---- tallies -------------------------------------------------------------------------
  std::map<std::string, int> verdicts, statuses;
  for (const auto& r : reports) {
    for (const auto& row : r.rows) ++verdicts[std::string(verdict_name(row.verdict))];
    for (const auto& c : r.claims) {
      ++verdicts[std::string(verdict_name(c.verdict))];
      if (!c.source.empty()) ++statuses[c.status];
    }
  }

  // ---- CSV -------------------------------------------------------------------------------
  {
    std::ostringstream a, l, c, au;
    a << "case,solver,check,verdict,final_rel,linf_rel,l2_rel,scd,final_abs,linf_abs,l2_abs,rhs_evals,jacobian_evals,steps_accepted,steps_rejected,matrix_exponentials,observed,expected,detail\n";
    l << "case,solver,check,parameter,rel_error,rhs_evals\n";
    c << "case,claim,verdict,status,source,expected,observed,statement,truth,detail\n";
    au << "paper,source,case,claim,statement,printed,computed,rel_diff,status,detail\n";
    for (const auto& r : reports) {
      for (const auto& row : r.rows) {
        if (row.check == "claim") continue;
        a << csv(row.case_id) << ',' << csv(row.solver) << ',' << row.check << ',' << verdict_name(row.verdict);
        if (row.errors)
          a << ',' << fmt("%.6e", row.errors->final_rel) << ',' << fmt("%.6e", row.errors->linf_rel) << ','
            << fmt("%.6e", row.errors->l2_rel) << ',' << fmt("%.3f", row.errors->scd) << ','
            << fmt("%.6e", row.errors->final_abs) << ',' << fmt("%.6e", row.errors->linf_abs) << ','
            << fmt("%.6e", row.errors->l2_abs);
        else
          a << ",,,,,,,";
        a << ',' << row.counters.rhs_evals << ',' << row.counters.jacobian_evals << ',' << row.counters.steps_accepted
          << ',' << row.counters.steps_rejected << ',' << row.counters.matrix_exponentials << ',' << opt(row_observed(row))
          << ',' << opt(row.expected) << ',' << csv(row.detail) << '\n';
        for (const auto& p : row.ladder)
          l << row.case_id << ',' << row.solver << ',' << row.check << ',' << fmt("%.6e", p.parameter) << ','
            << fmt("%.6e", p.rel_error) << ',' << p.rhs_evals << '\n';
      }
      for (const auto& cl : r.claims) {
        c << r.info.id << ',' << csv(cl.claim) << ',' << verdict_name(cl.verdict) << ',' << csv(cl.status) << ','
          << csv(cl.source) << ',' << opt(claim_expected(cl)) << ',' << opt(claim_observed(cl)) << ','
          << csv(cl.statement) << ',' << csv(cl.truth) << ',' << csv(cl.detail) << '\n';
        for (const auto& p : cl.ladder)
          l << r.info.id << ',' << csv(cl.claim) << ",claim," << fmt("%.6e", p.parameter) << ',' << fmt("%.6e", p.rel_error)
            << ",0\n";
        if (!cl.source.empty())
          au << csv(r.info.paper) << ',' << csv(cl.source) << ',' << r.info.id << ',' << csv(cl.claim) << ','
             << csv(cl.statement) << ',' << csv(cl.printed) << ',' << csv(cl.computed) << ',' << opt(cl.rel_diff) << ','
             << cl.status << ',' << csv(cl.detail) << '\n';
      }
    }
    for (const auto& r : reports)
      for (const auto& t : r.tables) {
        std::ostringstream tc;
        for (std::size_t i = 0; i < t.header.size(); ++i) tc << (i ? "," : "") << csv(t.header[i]);
        tc << '\n';
        for (const auto& row : t.rows) {
          for (std::size_t i = 0; i < row.size(); ++i) tc << (i ? "," : "") << csv(row[i]);
          tc << '\n';
        }
        write_file(tmp / (r.info.id + "-" + t.name + ".csv"), tc.str());
      }
    write_file(tmp / "accuracy.csv", a.str());
    write_file(tmp / "ladders.csv", l.str());
    write_file(tmp / "claims.csv", c.str());
    write_file(tmp / "paper_audit.csv", au.str());
  }

  // ---- results.json: the results schema, as verify --json writes it ----------------------
  {
    doc.environment = env.items;  // this report's build, beside the stored results
    write_file(tmp / "results.json", verify_document_json(doc));
  }

  // ---- the document ----------------------------------------------------------------------
  Doc d;
  d.h(1, "gyrobench report");
  d.p("Generated by `gyrobench report` (the README's main command) on code commit " + env.items.back().second +
      ". Every case of Roitenberg (1943) and Merkin (1963) that gyrobench implements, run through every applicable "
      "solver against its reference, and every printed claim measured against the exact solution of the papers' own "
      "models. The numbers are also in results.json and the CSV files beside this page.");
  {
    std::string s = "Checks: ";
    for (const auto& [k, v] : verdicts) s += std::to_string(v) + " " + k + ", ";
    s += "over " + std::to_string(reports.size()) + " cases. Papers' audit: ";
    for (const auto& [k, v] : statuses) s += std::to_string(v) + " " + k + ", ";
    s.resize(s.size() - 2);
    d.p(s + ".");
  }
  d.h(2, "Contents");
  {
    std::vector<std::string> items = {"The papers' errors found", "The papers audited", "Cases"};
    if (bench) items.push_back("Work against time (benchmarks)");
    items.push_back("Environment");
    for (const auto& r : reports) items.push_back(r.info.id + " — " + r.info.title);
    d.contents(items);
  }
  d.h(2, "The papers' errors found");
  d.p("Every printed statement whose status is erratum (a misprint or wrong formula; the corrected form is given) or "
      "deviates (the printed value or approximation does not hold as printed), with the numbers.");
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& r : reports)
      for (const auto& c : r.claims)
        if (!c.source.empty() && (c.status == "erratum" || c.status == "deviates"))
          rows.push_back({c.source, c.statement, c.printed, c.computed, c.status, c.detail});
    d.table({"source", "statement", "printed", "gyrobench", "status", "numbers"}, rows);
  }
  d.h(2, "The papers audited");
  d.p("Every number and claim the papers print that the cases cover: printed value, computed value, relative "
      "difference, status (confirmed; deviates beyond the printed rounding; erratum; approximation, with its measured "
      "error and order). Also in paper_audit.csv.");
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& r : reports)
      for (const auto& c : r.claims)
        if (!c.source.empty())
          rows.push_back({c.source, r.info.id, c.statement, c.printed, c.computed, c.rel_diff ? sci(*c.rel_diff) : "", c.status});
    d.table({"source", "case", "statement", "printed", "gyrobench", "rel. diff.", "status"}, rows);
  }
  d.h(2, "Cases");
  d.p("Pass rules (verification/verify.hpp): expm rel linf <= 1e-12; adaptive rel linf <= max(100 rtol, 2 sqrt(N) rtol "
      "steps) at rtol 1e-10 (the sum of the local errors over the accepted steps), error falling with rtol over "
      "1e-4..1e-12 (slope >= 0.5), dense output at 100 points within the same bound; fixed-step observed order "
      "= declared +- 0.15. Claims: a ladder claim holds when the observed order (three finest rungs) is within 0.2 of "
      "the expected one; a printed number holds within its printed rounding; a claim that does not hold is a finding.");
  for (const auto& r : reports) {
    d.h(3, r.info.id + " — " + r.info.title);
    d.p(r.info.paper + " " + r.info.section + ", equations " + r.info.equations + "; kind: " +
        r.info.kind + ". Reference: " + r.info.reference + ".");
    {
      std::string ps = "Parameters: ";
      for (const auto& [k, v] : r.info.parameters) ps += "`" + k + "` = " + fmt("%.6g", v) + ", ";  // as --set takes it
      ps.resize(ps.size() - 2);
      d.p(ps + ".");
    }
    std::vector<std::vector<std::string>> solver_rows, claim_rows;
    for (const auto& row : r.rows) {
      if (row.check == "claim") continue;
      solver_rows.push_back({row.solver, row.check, std::string(verdict_name(row.verdict)),
                             row.errors ? sci(row.errors->final_rel) : "", row.errors ? sci(row.errors->linf_rel) : "",
                             row.errors ? sci(row.errors->l2_rel) : "", row.errors ? fmt("%.1f", row.errors->scd) : "",
                             row_observed(row) ? fmt("%.3f", *row_observed(row)) : "", row.expected ? fmt("%.0f", *row.expected) : "",
                             std::to_string(row.counters.rhs_evals), std::to_string(row.counters.steps_accepted),
                             row.detail});
    }
    if (!solver_rows.empty())
      d.table({"solver", "check", "verdict", "final rel", "linf rel", "l2 rel", "scd", "observed", "expected",
               "RHS evals", "steps", "measured"},
              solver_rows);
    for (const auto& c : r.claims) {
      const auto e = claim_expected(c), o = claim_observed(c);
      claim_rows.push_back({c.claim, std::string(verdict_name(c.verdict)), c.status, e ? fmt("%.4g", *e) : "",
                            o ? fmt("%.4g", *o) : "", c.statement, c.detail});
    }
    if (!claim_rows.empty())
      d.table({"claim", "verdict", "status", "expected", "observed", "statement", "measured"}, claim_rows);
    for (const auto& t : r.tables) {
      d.p(t.title + " (also " + r.info.id + "-" + t.name + ".csv)");
      d.table(t.header, t.rows);
    }
    for (const auto& [src, cap] : r.figures) d.image(src, cap);
  }
  if (bench) {
    std::vector<std::string> lti;
    for (const auto& r : reports)
      for (const auto& row : r.rows)
        for (const auto& s : doc.solvers)
          if (s.id == row.solver && s.kind == "exact" && row.check == "accuracy" && row.verdict == Verdict::pass)
            lti.push_back(r.info.id);
    add_bench_section(d, *bench, tmp, lti);
  }
  d.h(2, "Environment");
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& [k, v] : env.items) rows.push_back({k, v});
    d.table({"item", "value"}, rows);
  }
  write_file(tmp / "index.md", d.markdown());
  write_file(tmp / "index.html", d.html("gyrobench report"));
  for (const auto& ref : d.references())
    if (!fs::exists(tmp / ref)) throw std::runtime_error("report: figure " + ref + " was not written");

  out.commit();
  std::fprintf(stderr, "report: written to %s\n", out.target().string().c_str());
  return kExitOk;
}

}  // namespace gyro::cli
