// The report's section of integrators scored from outside (a scores document, gyrobench.scores):
// their verdicts per case with the failed checks' details, their cheapest rung to each accuracy
// target beside gyrobench's cheapest, and the files beside the page; the document's reader
// refuses rows of solvers it does not describe.
#include "gyrobench/report/report.hpp"
#include "gyrobench/results/json.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace {

// A scored solver (its library outside gyrobench) or one of gyrobench's own, by its origin.
gyro::SolverRecord solver(const std::string& id, const std::string& family) {
  gyro::SolverRecord s;
  s.id = id;
  s.kind = "adaptive";
  s.order_kind = "variable";
  s.family = family;
  s.origin = family.rfind("SciPy", 0) == 0 ? "third-party" : "built-in";
  return s;
}

gyro::VerifyRow check(const std::string& solver, const std::string& check, gyro::Verdict v, const std::string& detail) {
  gyro::VerifyRow r;
  r.case_id = "r3-fixed-base";
  r.solver = solver;
  r.check = check;
  r.verdict = v;
  r.detail = detail;
  r.measured = 0.5;
  return r;
}

gyro::BenchRow rung(const std::string& solver, double err, double us) {
  gyro::BenchRow r;
  r.case_id = "r3-fixed-base";
  r.solver = solver;
  r.rung = "rtol=1e-08";
  r.parameter = 1e-8;
  r.rel_error = err;
  r.cpu_time_us = us;
  r.repetitions = 3;
  return r;
}

// Two scored solvers (one failing a check, one never reaching 1e-6) and two of gyrobench's: an
// adaptive one and the exact propagator, the cheapest.
gyro::ScoresDocument scores() {
  gyro::ScoresDocument s;
  s.environment = {
      {"python", "3.11.2"}, {"numpy", "1.24.2"}, {"scipy", "1.10.1"}, {"host", "h"}, {"rtol_ladder", "1e-04, 1e-08"},
      {"repetitions", "3"}};
  s.solvers = {solver("scipy_rk45", "SciPy 1.10.1"), solver("scipy_bdf", "SciPy 1.10.1"),
               solver("dopri5", "Boost.Odeint"), solver("expm", "gyrobench (Eigen)")};
  s.solvers.back().kind = "exact";
  s.solvers.back().order_kind = "exact";
  s.checks = {check("scipy_rk45", "accuracy", gyro::Verdict::pass, "rel linf 2e-10"),
              check("scipy_bdf", "tolerance", gyro::Verdict::fail, "slope 0.41 over 5 rungs")};
  s.work = {rung("dopri5", 1e-7, 100),        rung("dopri5", 1e-11, 300),   rung("scipy_rk45", 1e-7, 10000),
            rung("scipy_rk45", 1e-11, 50000), rung("scipy_bdf", 1e-5, 900), rung("expm", 1e-15, 2)};
  return s;
}

const std::string* file(const gyro::report::Report& r, const std::string& name) {
  for (const auto& [n, text] : r.files)
    if (n == name) return &text;
  return nullptr;
}

}  // namespace

TEST(ScoresSection, ShowsVerdictsAndWorkBesideGyrobenchs) {
  gyro::VerifyDocument results;
  const gyro::ScoresDocument s = scores();
  const auto rep = gyro::report::build_report(results, nullptr, "test", {}, nullptr, &s);
  const std::string md = rep.doc.markdown();
  EXPECT_NE(md.find("## SciPy under the same rules"), std::string::npos) << md;
  EXPECT_NE(md.find("Python 3.11.2, NumPy 1.24.2"), std::string::npos);
  // The failed check in the verdicts and with its detail below them.
  EXPECT_NE(md.find("| `scipy_bdf` | tolerance | FAIL |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `scipy_bdf` | r3-fixed-base | tolerance | slope 0.41 over 5 rungs |"), std::string::npos);
  // At 1e-6: RK45's 10 ms against expm's 2 µs (5000x) and dopri5's 100 µs (100x); at 1e-10: 50 ms
  // against 2 µs (25000x) and 300 µs (167x); BDF's only rung (1e-5) reaches neither.
  EXPECT_NE(md.find("| r3-fixed-base | 1e-06 | `expm` 2 µs | `dopri5` 100 µs | 10 ms (5000× / 100×) | does not "
                    "reach it |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| r3-fixed-base | 1e-10 | `expm` 2 µs | `dopri5` 300 µs | 50 ms (25000× / 167×) | does not "
                    "reach it |"),
            std::string::npos);
  const std::string *checks = file(rep, "scores_checks.csv"), *work = file(rep, "scores_work.csv"),
                    *json = file(rep, "scores.json");
  ASSERT_TRUE(checks && work && json);
  EXPECT_EQ(std::count(checks->begin(), checks->end(), '\n'), 3);  // header and two checks
  EXPECT_EQ(std::count(work->begin(), work->end(), '\n'), 7);      // header and six rungs
  const gyro::ScoresDocument back = gyro::parse_scores_document(*json, "scores.json");
  ASSERT_EQ(back.work.size(), 6u);
  EXPECT_EQ(back.checks[1].verdict, gyro::Verdict::fail);
  EXPECT_EQ(back.solvers[0].family, "SciPy 1.10.1");
}

TEST(ScoresSection, ReaderRefusesRowsOfUndescribedSolvers) {
  gyro::ScoresDocument s = scores();
  s.work.push_back(rung("lsoda", 1e-7, 1));
  EXPECT_THROW(gyro::parse_scores_document(gyro::scores_document_json(s), "s.json"), gyro::ResultsError);
  s = scores();
  s.checks.push_back(check("lsoda", "accuracy", gyro::Verdict::pass, ""));
  EXPECT_THROW(gyro::parse_scores_document(gyro::scores_document_json(s), "s.json"), gyro::ResultsError);
  s = scores();
  s.solvers.push_back(solver("dopri5", "Boost.Odeint"));
  EXPECT_THROW(gyro::parse_scores_document(gyro::scores_document_json(s), "s.json"), gyro::ResultsError);
}
