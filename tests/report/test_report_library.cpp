// The report library (include/gyrobench/report/report.hpp) on small hand-made result sets: what
// the stored results say reaches the page and the CSV files, and results the report cannot
// render are refused.  Nothing here solves; a recording renderer stands in for gnuplot, so the
// tests need no gnuplot and can make a figure go missing.
#include "gyrobench/report/report.hpp"
#include "gyrobench/results/json.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace fs = std::filesystem;
using gyro::report::build_report;
using gyro::report::write_report;

namespace {

// Writes the two files a figure is (or, with draw = false, nothing) and records the stems.
class RecordingRenderer : public gyro::report::FigureRenderer {
 public:
  explicit RecordingRenderer(bool draw) : draw_(draw) {}
  std::string version() const override { return "recording renderer"; }
  void render(const gyro::Figure&, const fs::path& dir, const std::string& stem) override {
    stems.push_back(stem);
    if (!draw_) return;
    for (const char* ext : {".png", ".svg"}) std::ofstream(dir / (stem + ext)) << "figure";
  }
  std::vector<std::string> stems;

 private:
  bool draw_;
};

gyro::CaseRecord a_case(const std::string& id, const std::string& kind) {
  gyro::CaseRecord c;
  c.id = id;
  c.title = "a hand-made case";
  c.paper = "Roitenberg (1943)";
  c.section = "§2";
  c.equations = gyro::roitenberg_1943({gyro::cite::eq(2, 12)});
  c.kind = kind;
  c.reference = "closed form";
  c.parameters = {{"s_nu", 1.5}};
  return c;
}

gyro::ClaimRecord a_claim(const std::string& case_id, const std::string& id, const std::string& status) {
  gyro::ClaimRecord c;
  c.case_id = case_id;
  c.claim = id;
  c.source = gyro::roitenberg_1943({gyro::cite::eq(7, 15)});
  c.statement = "statement of " + id;
  c.truth = "the exact solution";
  c.printed = "23.14";
  c.computed = "23.1407";
  c.rel_diff = 3e-5;
  c.status = gyro::parse_claim_status(status);
  c.verdict = status == "confirmed" ? gyro::Verdict::pass : gyro::Verdict::finding;
  c.detail = "numbers of " + id;
  return c;
}

gyro::VerifyRow a_check(const std::string& case_id, const std::string& solver, gyro::Verdict v) {
  gyro::VerifyRow r;
  r.case_id = case_id;
  r.solver = solver;
  r.check = "accuracy";
  r.verdict = v;
  r.detail = "detail of " + solver;
  r.measure = "rel_linf";
  r.measured = 3e-9;
  r.bound_kind = gyro::BoundKind::at_most;
  r.bound = 1e-12;
  gyro::ErrorMetrics e;
  e.linf_rel = e.final_rel = e.l2_rel = 3e-9;
  r.errors = e;
  r.history_t = {0, 1, 2};
  r.history_rel_error = {1e-17, 1e-10, 3e-9};
  return r;
}

// The text of the page between a level-2 heading and the next one.
std::string section_of(const std::string& md, const std::string& heading) {
  const auto a = md.find("## " + heading + "\n");
  if (a == std::string::npos) return {};
  const auto b = md.find("\n## ", a + 1);
  return md.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

std::string file_of(const gyro::report::Report& r, const std::string& name) {
  for (const auto& [n, text] : r.files)
    if (n == name) return text;
  return {};
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("gyro-report-test-" + std::to_string(::getpid()) + "-" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

}  // namespace

// A claim the paper gets wrong is listed under "The papers' errors found" with its numbers; a
// confirmed one is not (it is in the audit only).
TEST(ReportLibrary, FindingAppearsInErrorsFound) {
  gyro::VerifyDocument d;
  d.cases = {a_case("x-case", "asymptotic")};
  d.claims = {a_claim("x-case", "wrong-one", "deviates"), a_claim("x-case", "right-one", "confirmed")};
  const auto r = build_report(d);
  const std::string md = r.doc.markdown();
  const std::string errors = section_of(md, "The papers' errors found");
  ASSERT_FALSE(errors.empty()) << md;
  EXPECT_NE(errors.find("statement of wrong-one"), std::string::npos) << errors;
  EXPECT_NE(errors.find("numbers of wrong-one"), std::string::npos) << errors;
  EXPECT_EQ(errors.find("right-one"), std::string::npos) << errors;
  const std::string audit = section_of(md, "The papers audited");
  EXPECT_NE(audit.find("statement of right-one"), std::string::npos);
  EXPECT_NE(audit.find("statement of wrong-one"), std::string::npos);
  // And in the CSV files, one row per claim.
  const std::string csv = file_of(r, "paper_audit.csv");
  EXPECT_NE(csv.find("x-case,wrong-one,statement of wrong-one,23.14,23.1407,3e-05,deviates"), std::string::npos) << csv;
  EXPECT_NE(file_of(r, "claims.csv").find("x-case,right-one,pass,confirmed"), std::string::npos);
}

// The tally counts a finding about a paper's statement apart from one about the harness's own
// observation (a claim with no source: no paper states it), so "findings" means the papers'.
TEST(ReportLibrary, ObservationsAreNotCountedAsThePapersFindings) {
  gyro::VerifyDocument d;
  d.cases = {a_case("x-case", "asymptotic")};
  auto own = a_claim("x-case", "own-observation", "deviates");
  own.source = {};
  own.status = gyro::ClaimStatus::none;
  d.claims = {a_claim("x-case", "wrong-one", "deviates"), own};
  const std::string md = build_report(d).doc.markdown();
  EXPECT_NE(md.find("Checks: 1 finding, 1 observation (no paper's statement), over 1 cases."), std::string::npos)
      << md.substr(0, 600);
}

// "The papers' systems" counts a claim under its case's system, or under the system it names
// (a statement about a system no case integrates, as m1-deflection's gyrocompass claims): that
// system gets a row of its own that lists the lending case with the claims' ids, and the case's
// own system no longer counts them.
TEST(ReportLibrary, SystemsCountAClaimWhereItsStatementIs) {
  gyro::VerifyDocument d;
  d.cases = {a_case("x-case", "exact")};
  d.cases[0].system = "system A";
  auto lent = a_claim("x-case", "about-b", "deviates");
  lent.system = "system B";
  d.claims = {a_claim("x-case", "about-a", "confirmed"), lent};
  const std::string systems = section_of(build_report(d).doc.markdown(), "The papers' systems");
  EXPECT_NE(systems.find("| system A | x-case | Roitenberg (1943) §2 (2.12) | 1 | 0 |"), std::string::npos) << systems;
  EXPECT_NE(systems.find("| system B | x-case (its claims about-b) | Roitenberg (1943) (7.15) | 1 | 1 |"),
            std::string::npos)
      << systems;
}

// A failed check reaches the tally, the case's table and accuracy.csv: a failure is never lost
// between the stored results and the page.
TEST(ReportLibrary, FailedRowAppears) {
  gyro::VerifyDocument d;
  d.cases = {a_case("y-case", "exact")};
  d.checks = {a_check("y-case", "good_solver", gyro::Verdict::pass),
              a_check("y-case", "bad_solver", gyro::Verdict::fail)};
  const auto r = build_report(d);
  const std::string md = r.doc.markdown();
  EXPECT_NE(md.find("Checks: 1 FAIL, 1 pass, over 1 cases."), std::string::npos) << md;
  EXPECT_NE(md.find("| bad_solver | accuracy | FAIL |"), std::string::npos) << md;
  const std::string csv = file_of(r, "accuracy.csv");
  EXPECT_NE(csv.find("\ny-case,bad_solver,accuracy,FAIL,3.000000e-09,"), std::string::npos) << csv;
  // The error-against-time figure is planned for the exact case, with both solvers.
  ASSERT_EQ(r.figures.size(), 1u);
  EXPECT_EQ(r.figures[0].stem, "y-case-error-time");
  EXPECT_EQ(r.figures[0].figure.series.size(), 2u);
}

// The page shows a figure the renderer did not write: an error, not a page with a broken image.
TEST(ReportLibrary, MissingFigureIsAnError) {
  gyro::VerifyDocument d;
  d.cases = {a_case("z-case", "exact")};
  d.checks = {a_check("z-case", "s", gyro::Verdict::pass)};
  const auto r = build_report(d);
  TempDir dir;
  RecordingRenderer nothing(false);
  try {
    write_report(r, dir.path, nothing);
    FAIL() << "a missing figure was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("figures/z-case-error-time.png"), std::string::npos) << e.what();
  }
  // With the figures drawn, every file is there.
  TempDir dir2;
  RecordingRenderer draws(true);
  write_report(r, dir2.path, draws, {});
  EXPECT_EQ(draws.stems, std::vector<std::string>{"z-case-error-time"});
  for (const char* f : {"index.md", "index.html", "results.json", "accuracy.csv", "ladders.csv", "claims.csv",
                        "paper_audit.csv", "figures/z-case-error-time.png"})
    EXPECT_TRUE(fs::exists(dir2.path / f)) << f;
}

// Stored results whose figures or names cannot be rendered are refused with one line.
TEST(ReportLibrary, MalformedResultsAreRefused) {
  {  // a series with more x than y values (a truncated or hand-edited file)
    gyro::VerifyDocument d;
    d.cases = {a_case("w-case", "asymptotic")};
    d.cases[0].figures = {
        gyro::Figure{"own", "t", "x", "y", false, false, {gyro::Series{"s", {1, 2, 3}, {1, 2}, false}}}};
    EXPECT_THROW(build_report(d), gyro::report::ReportInputError);
  }
  // Names that become file names: a path, a hidden name, an empty one.
  for (const char* id : {"../escape", "a/b", ".hidden", ""}) {
    gyro::VerifyDocument d;
    d.cases = {a_case(id, "asymptotic")};
    EXPECT_THROW(build_report(d), gyro::report::ReportInputError) << id;
  }
  {
    gyro::VerifyDocument d;
    d.cases = {a_case("v-case", "asymptotic")};
    d.cases[0].tables = {gyro::Table{"../t", "title", {"a"}, {{"1"}}}};
    EXPECT_THROW(build_report(d), gyro::report::ReportInputError);
  }
  {  // two figures of one stem would overwrite each other
    gyro::VerifyDocument d;
    d.cases = {a_case("u-case", "asymptotic")};
    const gyro::Figure f{"own", "t", "x", "y", false, false, {gyro::Series{"s", {1}, {1}, false}}};
    d.cases[0].figures = {f, f};
    EXPECT_THROW(build_report(d), gyro::report::ReportInputError);
  }
}

// One table type, three renderings; one CSV quoting rule (RFC 4180).
TEST(ReportLibrary, OneTableThreeRenderings) {
  using gyro::report::csv_field;
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("cr\r"), "\"cr\r\"");
  EXPECT_EQ(csv_field(""), "");
  const gyro::Table t{"t", "title", {"name", "omega^2"}, {{"a|b", "1,5"}, {"`s_nu`", "x <= y"}}};
  EXPECT_EQ(gyro::report::csv_table(t), "name,omega^2\na|b,\"1,5\"\n`s_nu`,x <= y\n");  // data as stored
  EXPECT_EQ(gyro::report::markdown_table(t), "| name | ω² |\n|---|---|\n| a\\|b | 1,5 |\n| `s_nu` | x ≤ y |\n");
  EXPECT_EQ(gyro::report::html_table(t),
            "<table>\n<tr><th>name</th><th>ω²</th></tr>\n<tr><td>a|b</td><td>1,5</td></tr>\n"
            "<tr><td><code>s_nu</code></td><td>x ≤ y</td></tr>\n</table>\n");
}

// The benchmarks' rows: the section, the CSV files under the one vocabulary, the rows stored in
// the schema, and the CVODE comparison made only where the results' solver records say CVODE.
TEST(ReportLibrary, BenchmarkSection) {
  gyro::VerifyDocument d;
  d.cases = {a_case("b-case", "exact")};
  d.solvers = {
      gyro::SolverRecord{"expm", "exact", 0, false, "Eigen", ""},
      gyro::SolverRecord{"rk4", "fixed-step", 4, false, "Boost.Odeint", ""},
      gyro::SolverRecord{"cvode_bdf", "adaptive", 5, true, "SUNDIALS CVODE", "", "variable", "built-in", true}};
  d.checks = {a_check("b-case", "expm", gyro::Verdict::pass)};
  gyro::BenchDocument b;
  b.source = "wp.json";
  b.context = {{"num_cpus", "2"}};
  auto row = [](std::string solver, double err, double us, long rhs) {
    gyro::BenchRow r;
    r.case_id = "b-case";
    r.solver = std::move(solver);
    r.rung = "rtol=1e-08";
    r.parameter = 1e-8;
    r.rel_error = err;
    r.cpu_time_us = us;
    r.counters.rhs_evals = rhs;
    r.counters.steps_accepted = rhs / 4;
    return r;
  };
  b.rows = {row("expm", 1e-15, 10, 0), row("rk4", 1e-7, 40, 400), row("cvode_bdf", 1e-11, 200, 900)};
  const auto r = build_report(d, &b, "v");
  const std::string md = r.doc.markdown();
  EXPECT_NE(md.find("## Work against time (benchmarks)"), std::string::npos);
  EXPECT_NE(md.find("gyrobench against CVODE on the LTI cases"), std::string::npos);
  // 1e-6: expm fastest (10 µs), CVODE 200 µs: ratio 20.0.
  EXPECT_NE(md.find("| b-case | 1e-06 | expm (rtol=1e-08) 10 µs | rk4 (rtol=1e-08) 40 µs | cvode_bdf (rtol=1e-08) 200 "
                    "µs | 20.0 | 5.0 |"),
            std::string::npos)
      << md;
  const std::string wt = file_of(r, "work_time.csv");
  EXPECT_EQ(wt.substr(0, wt.find('\n')),
            "case,solver,rung,parameter,rel_error,cpu_time_us,cv,repetitions,rhs_evals,steps_accepted,steps_rejected");
  const auto back = gyro::parse_bench_document(file_of(r, "benchmarks.json"), "benchmarks.json");
  ASSERT_EQ(back.rows.size(), 3u);
  EXPECT_EQ(back.rows[1].counters.rhs_evals, 400);
  EXPECT_EQ(r.figures.back().stem, "b-case-work-time");
  // Without a CVODE record, no comparison.
  d.solvers.pop_back();
  EXPECT_EQ(build_report(d, &b).doc.markdown().find("gyrobench against CVODE"), std::string::npos);
}

// The environment shown is the one the results carry, plus what drew the figures.
TEST(ReportLibrary, EnvironmentFromTheResults) {
  gyro::VerifyDocument d;
  d.cases = {a_case("e-case", "asymptotic")};
  d.environment = {{"gyrobench version", "0.9.1"}, {"compiler", "GNU 12.2.0"}, {"code commit", "abc1234"}};
  const std::string md = build_report(d, nullptr, "gnuplot 5.4").doc.markdown();
  EXPECT_NE(md.find("results made by gyrobench 0.9.1 on code commit abc1234."), std::string::npos);
  // Results of a build before the version was recorded say so.
  d.environment.erase(d.environment.begin());
  EXPECT_NE(build_report(d, nullptr, "gnuplot 5.4").doc.markdown().find("a version not recorded in them"),
            std::string::npos);
  EXPECT_NE(md.find("| compiler | GNU 12.2.0 |"), std::string::npos);
  EXPECT_NE(md.find("| figures drawn by | gnuplot 5.4 |"), std::string::npos);
}

namespace {

gyro::BatteryRow battery_row(const std::string& solver, const std::string& role, const std::string& case_id,
                             const std::string& expected, gyro::Verdict got, bool correct) {
  gyro::BatteryRow r;
  r.solver = solver;
  r.role = role;
  r.what = "what " + solver + " is";
  r.case_id = case_id;
  r.check = "order";
  r.expected = expected;
  r.reason = expected == "fail" ? "observed order" : "";
  r.got = got;
  r.detail = "observed order 2.011";
  r.correct = correct;
  return r;
}

}  // namespace

// The battery's rows reach the page (a wrong verdict marked as such, the count in the text),
// battery.csv (every row) and battery.json, which reads back to the same rows.
TEST(ReportLibrary, BatterySectionShowsEveryVerdictAndMarksTheWrongOnes) {
  gyro::VerifyDocument results;
  results.cases.push_back(a_case("r3-fixed-base", "exact"));
  gyro::BatteryDocument battery;
  battery.rows = {battery_row("wrong_heun_as_4", "wrong", "r3-fixed-base", "fail", gyro::Verdict::fail, true),
                  battery_row("wrong_heun_as_4", "wrong", "m2-kinematics", "any", gyro::Verdict::pass, true),
                  battery_row("honest_loop", "honest", "r3-fixed-base", "pass", gyro::Verdict::fail, false)};
  const auto rep = build_report(results, nullptr, "test", {}, &battery);
  const std::string md = rep.doc.markdown();
  EXPECT_NE(md.find("## The rules' battery"), std::string::npos);
  EXPECT_NE(md.find("3 rows, 1 verdict not the one the rules must give"), std::string::npos) << md;
  EXPECT_NE(md.find("FAIL — WRONG VERDICT"), std::string::npos);
  EXPECT_NE(md.find("pass (not judged)"), std::string::npos);
  EXPECT_NE(md.find("fail (r3-fixed-base)"), std::string::npos);
  const std::string* csv = nullptr;
  const std::string* json = nullptr;
  for (const auto& [name, text] : rep.files) {
    if (name == "battery.csv") csv = &text;
    if (name == "battery.json") json = &text;
  }
  ASSERT_TRUE(csv && json);
  EXPECT_EQ(std::count(csv->begin(), csv->end(), '\n'), 4);  // header and three rows
  const gyro::BatteryDocument back = gyro::parse_battery_document(*json, "battery.json");
  ASSERT_EQ(back.rows.size(), 3u);
  EXPECT_EQ(back.rows[2].got, gyro::Verdict::fail);
  EXPECT_FALSE(back.rows[2].correct);
  EXPECT_EQ(back.rows[0].reason, "observed order");
  // A row whose expectation is not one of the three is refused when read.
  std::string bad = *json;
  bad.replace(bad.find("\"any\""), 5, "\"maybe\"");
  EXPECT_THROW(gyro::parse_battery_document(bad, "battery.json"), gyro::ResultsError);
}

// The calibration reaches the page as the battery counted it, and every defect is listed with the
// checks and cases it failed on — or as missed, with the rule's reason and the numbers it left.
TEST(ReportLibrary, BatterySectionListsTheCalibrationAndEveryDefect) {
  gyro::VerifyDocument results;
  results.cases.push_back(a_case("r3-fixed-base", "exact"));
  gyro::BatteryDocument battery;
  battery.environment = {{"cases", "r3-fixed-base, m2-kinematics"}, {"false failures", "0"}};
  battery.rows = {battery_row("wrong_heun_as_4", "wrong", "r3-fixed-base", "fail", gyro::Verdict::fail, true),
                  battery_row("wrong_heun_as_4", "wrong", "m2-kinematics", "fail", gyro::Verdict::fail, true),
                  battery_row("lib_one_order", "wrong", "r3-fixed-base", "any", gyro::Verdict::pass, true)};
  battery.rows[2].reason = "not required (one order lost): observed order";
  battery.rows[2].detail = "observed order 6.99";
  const std::string md = build_report(results, nullptr, "test", {}, &battery).doc.markdown();
  EXPECT_NE(md.find("| false failures | 0 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| cases |"), std::string::npos);  // the cases are the table's columns already
  EXPECT_NE(md.find("| `wrong_heun_as_4` | order on r3-fixed-base, m2-kinematics | r3-fixed-base | observed order "
                    "2.011 |"),
            std::string::npos);
  EXPECT_NE(md.find("| `lib_one_order` | missed: not required (one order lost): observed order | r3-fixed-base | "
                    "observed order 6.99 |"),
            std::string::npos);
}
