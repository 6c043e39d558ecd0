// The results schema (results/records.hpp, results/json.hpp): every record type survives a
// round trip through its JSON exactly; a bad stored file is refused with one line that names it
// (truncated, another schema or version, a field of the wrong type, an unknown verdict); and the
// files gyrobench itself writes — `verify --json` and a report's results.json — read back as the
// documented schema.
#include "gyrobench/cli/run.hpp"
#include "gyrobench/results/json.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace gyro;
namespace fs = std::filesystem;

namespace {

VerifyDocument sample() {
  VerifyDocument d;
  d.environment = {{"code commit", "abc123"}, {"compiler", "g++ 12"}};
  VerifyRow r;
  r.case_id = "r3-fixed-base";
  r.solver = "rk4";
  r.check = "order";
  r.verdict = Verdict::pass;
  r.rule = "observed order = 4 +- 0.15";
  r.detail = "observed order 4.008";
  r.measure = "order";
  r.measured = 4.008486149230766;  // all 17 digits must come back
  r.expected = 4;
  r.bound_kind = BoundKind::within;
  r.bound = 0.15;
  r.unit = "1";
  r.ladder_parameter = "dt";
  r.ladder = {{6.666666666666667, 3.2882884346281237e-06, 1440}, {3.3333333333333335, 2.0368384723563293e-07, 1920}};
  ErrorMetrics m;
  m.scale = 0.0033114428558303185;
  m.linf_rel = 7.887019845732357e-10;
  m.linf_by_component = {1e-300, 2.5e-12};  // a subnormal-adjacent value: printed and parsed exactly
  r.errors = m;
  r.counters = {5760, 3, 1440, 7, 2};
  d.checks.push_back(r);
  VerifyRow na;  // the minimal row: nothing measured
  na.case_id = "m3-first-order";
  na.solver = "expm";
  na.check = "accuracy";
  na.verdict = Verdict::not_applicable;
  na.detail = "(2.6) is nonlinear in the latitude";
  d.checks.push_back(na);
  ClaimRecord c;
  c.case_id = "r9-short-period";
  c.claim = "B1-order";
  c.source = roitenberg_1943({cite::eq(9, 4)});
  c.statement = "B1 = ...";
  c.status = gyro::ClaimStatus::approximation;
  c.verdict = Verdict::finding;
  c.expected_order = 1;
  c.observed_order = 0.93;
  c.bound = 0.2;
  c.ladder_parameter = "nu/sqrt(kr)";
  c.ladder = {{0.5, 1e-2, 0}, {0.25, 5e-3, 0}};
  c.rel_diff = -0.05;
  d.claims.push_back(c);
  ClaimRecord v;  // a number claim: values, no ladder
  v.case_id = "r7-worst-case";
  v.claim = "T-star";
  v.expected_value = 60;
  v.computed_value = 56.831;
  v.verdict = Verdict::finding;
  // A solver of the claim's panel that failed: stored with the claim (and, by verify, as a
  // failed row of that solver).
  v.solver_failures = {{"dopri5", "manoeuvre 3: step limit reached"}};
  d.claims.push_back(v);
  return d;
}

void expect_same(const VerifyRow& a, const VerifyRow& b) {
  EXPECT_EQ(a.case_id, b.case_id);
  EXPECT_EQ(a.solver, b.solver);
  EXPECT_EQ(a.check, b.check);
  EXPECT_EQ(a.verdict, b.verdict);
  EXPECT_EQ(a.rule, b.rule);
  EXPECT_EQ(a.detail, b.detail);
  EXPECT_EQ(a.measure, b.measure);
  EXPECT_EQ(a.measured, b.measured);  // exact: doubles are written to round-trip
  EXPECT_EQ(a.expected, b.expected);
  EXPECT_EQ(a.bound_kind, b.bound_kind);
  EXPECT_EQ(a.bound, b.bound);
  EXPECT_EQ(a.unit, b.unit);
  EXPECT_EQ(a.ladder_parameter, b.ladder_parameter);
  ASSERT_EQ(a.errors.has_value(), b.errors.has_value());
  if (a.errors) {
    EXPECT_EQ(a.errors->scale, b.errors->scale);
    EXPECT_EQ(a.errors->linf_rel, b.errors->linf_rel);
    EXPECT_EQ(a.errors->linf_by_component, b.errors->linf_by_component);
  }
  EXPECT_EQ(a.counters.rhs_evals, b.counters.rhs_evals);
  EXPECT_EQ(a.counters.jacobian_evals, b.counters.jacobian_evals);
  EXPECT_EQ(a.counters.steps_accepted, b.counters.steps_accepted);
  EXPECT_EQ(a.counters.steps_rejected, b.counters.steps_rejected);
  EXPECT_EQ(a.counters.matrix_exponentials, b.counters.matrix_exponentials);
  ASSERT_EQ(a.ladder.size(), b.ladder.size());
  for (std::size_t i = 0; i < a.ladder.size(); ++i) {
    EXPECT_EQ(a.ladder[i].parameter, b.ladder[i].parameter);
    EXPECT_EQ(a.ladder[i].rel_error, b.ladder[i].rel_error);
    EXPECT_EQ(a.ladder[i].rhs_evals, b.ladder[i].rhs_evals);
  }
}

// The message of the ResultsError that parsing `text` throws ("" if none).
std::string refusal(const std::string& text) {
  try {
    parse_verify_document(text, "stored.json");
  } catch (const ResultsError& e) {
    return e.what();
  }
  return "";
}

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("gyro-schema-" + std::to_string(::getpid()) + "-" + name)).string();
}

}  // namespace

TEST(ResultsSchema, RoundTripIsExact) {
  const VerifyDocument d = sample();
  const std::string text = verify_document_json(d);
  const VerifyDocument e = parse_verify_document(text, "sample");
  ASSERT_EQ(e.checks.size(), d.checks.size());
  for (std::size_t i = 0; i < d.checks.size(); ++i) expect_same(d.checks[i], e.checks[i]);
  ASSERT_EQ(e.claims.size(), 2u);
  EXPECT_EQ(e.claims[0].claim, "B1-order");
  EXPECT_EQ(e.claims[0].verdict, Verdict::finding);
  EXPECT_EQ(e.claims[0].observed_order, 0.93);
  EXPECT_EQ(e.claims[0].bound, 0.2);
  EXPECT_EQ(e.claims[0].ladder.size(), 2u);
  EXPECT_FALSE(e.claims[0].expected_value.has_value());
  EXPECT_EQ(e.claims[1].computed_value, 56.831);
  EXPECT_FALSE(e.claims[1].observed_order.has_value());
  EXPECT_TRUE(e.claims[0].solver_failures.empty());  // none stored, none read
  ASSERT_EQ(e.claims[1].solver_failures.size(), 1u);
  EXPECT_EQ(e.claims[1].solver_failures[0].solver, "dopri5");
  EXPECT_EQ(e.claims[1].solver_failures[0].message, "manoeuvre 3: step limit reached");
  EXPECT_EQ(verify_document_json(d).find("solver_failures"), verify_document_json(d).rfind("solver_failures"));
  EXPECT_EQ(e.environment.size(), 2u);
  // The same text again: writing is deterministic.
  EXPECT_EQ(verify_document_json(e), text);
}

// A non-finite number is a bug upstream: writing refuses it rather than storing null.
// Fail closed: a record no rule judged is not_judged, and no writer stores it as anything (a
// default of pass let a rule that forgot its verdict pass); nor does a reader take the id.
TEST(ResultsSchema, UnjudgedRecordsAreRefused) {
  gyro::VerifyRow row;
  row.case_id = "c";
  row.solver = "s";
  row.check = "accuracy";
  EXPECT_EQ(row.verdict, gyro::Verdict::not_judged);
  nlohmann::ordered_json j;
  EXPECT_THROW(gyro::to_json(j, row), gyro::InternalError);
  gyro::ClaimRecord claim;
  EXPECT_EQ(claim.verdict, gyro::Verdict::not_judged);
  EXPECT_THROW(gyro::to_json(j, claim), gyro::InternalError);
  gyro::BatteryRow battery;
  EXPECT_EQ(battery.got, gyro::Verdict::not_judged);
  gyro::BatteryDocument doc;
  doc.rows.push_back(battery);
  EXPECT_THROW(gyro::battery_document_json(doc), gyro::InternalError);
  EXPECT_THROW(gyro::parse_verdict("not_judged"), gyro::ResultsError);
  row.verdict = gyro::Verdict::pass;  // judged: written
  EXPECT_NO_THROW(gyro::to_json(j, row));
}

TEST(ResultsSchema, NonFiniteIsNotWritten) {
  VerifyDocument d = sample();
  d.checks[0].measured = NAN;
  EXPECT_THROW(verify_document_json(d), std::logic_error);
  d = sample();
  d.checks[0].errors->linf_by_component.push_back(INFINITY);
  EXPECT_THROW(verify_document_json(d), std::logic_error);
}

// Each refusal names the file, on one line.
TEST(ResultsSchema, BadFilesAreRefusedWithOneLine) {
  const std::string good = verify_document_json(sample());
  const std::vector<std::pair<std::string, std::string>> bad = {
      {good.substr(0, good.size() / 2), "truncated"},
      {"", "empty"},
      {R"({"schema": "gyrobench.sweep", "schema_version": 1, "checks": [], "claims": []})", "another schema"},
      {R"({"schema": "gyrobench.verify", "schema_version": 2, "checks": [], "claims": []})", "a newer version"},
      {R"({"schema": "gyrobench.verify", "checks": [], "claims": []})", "no version"},
      {R"({"schema": "gyrobench.verify", "schema_version": 1, "checks": {}, "claims": []})", "checks not an array"},
      {R"({"schema": "gyrobench.verify", "schema_version": 1, "checks": [{"case": "a", "solver": "b", "check": "c", "verdict": 1}], "claims": []})",
       "verdict a number"},
      {R"({"schema": "gyrobench.verify", "schema_version": 1, "checks": [{"case": "a", "solver": "b", "check": "c", "verdict": "maybe"}], "claims": []})",
       "an unknown verdict"},
      {R"({"schema": "gyrobench.verify", "schema_version": 1, "checks": [{"solver": "b", "check": "c", "verdict": "pass"}], "claims": []})",
       "no case"},
      {R"({"schema": "gyrobench.verify", "schema_version": 1, "checks": [{"case": "a", "solver": "b", "check": "c", "verdict": "pass", "measured": "1e-3"}], "claims": []})",
       "a number as a string"},
      {"[1, 2, 3]", "not an object"},
  };
  for (const auto& [text, why] : bad) {
    const std::string msg = refusal(text);
    EXPECT_EQ(msg.rfind("stored.json: ", 0), 0u) << why << ": '" << msg << "'";
    EXPECT_EQ(msg.find('\n'), std::string::npos) << why << ": " << msg;
  }
  EXPECT_THROW(read_verify_document("/nonexistent/verify.json"), ResultsError);
}

// What gyrobench writes is the schema: verify --json on a solver case and on an asymptotic case
// (claims only) reads back, every check and claim with its ids and verdict.
TEST(ResultsSchema, VerifyJsonIsTheSchema) {
  const std::string path = temp_path("verify.json");
  const char* argv[] = {"gyrobench", "verify", "--case", "r[39]-*", "--solver", "rk4", "--json", path.c_str()};
  testing::internal::CaptureStdout();
  const int rc = gyro::cli::run(8, const_cast<char**>(argv));
  testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, 0);
  const VerifyDocument d = read_verify_document(path);
  fs::remove(path);
  ASSERT_FALSE(d.checks.empty());
  ASSERT_FALSE(d.claims.empty());  // r9-short-period is asymptotic: its claims
  for (const auto& r : d.checks) {
    EXPECT_FALSE(r.case_id.empty());
    EXPECT_EQ(r.solver, "rk4");
    if (r.check == "order" && r.measured) {
      EXPECT_EQ(r.bound_kind, BoundKind::within);
      EXPECT_TRUE(r.bound && r.expected);
    }
  }
  for (const auto& c : d.claims) {
    EXPECT_FALSE(c.claim.empty());
    // A claim holds (pass) or is a finding; a statement listed with its reason instead of
    // measured (status "not measured") is not applicable.
    if (c.status == ClaimStatus::not_measured)
      EXPECT_EQ(c.verdict, Verdict::not_applicable) << c.claim;
    else
      EXPECT_TRUE(c.verdict == Verdict::pass || c.verdict == Verdict::finding) << c.claim;
    if (!c.ladder.empty()) {
      EXPECT_TRUE(c.expected_order.has_value()) << c.claim;
    }
  }
}

// Sweeps store the same way: both sweep kinds' summaries read back as gyrobench.sweep, and the
// shards' lines as its samples, one per index; a verify document is not a sweep.
TEST(ResultsSchema, SweepJsonIsTheSchema) {
  const std::string grid = temp_path("grid.json"), dir = temp_path("mc-sweep");
  fs::remove_all(dir);
  const char* g[] = {"gyrobench", "sweep", "ballistic-grid", "--points",  "16",
                     "--threads", "2",     "--json",         grid.c_str()};
  const char* m[] = {"gyrobench", "sweep", "monte-carlo", "--case",   "r6-schuler",
                     "--samples", "6",     "--out",       dir.c_str()};
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int rg = gyro::cli::run(9, const_cast<char**>(g)), rm = gyro::cli::run(9, const_cast<char**>(m));
  testing::internal::GetCapturedStderr();
  testing::internal::GetCapturedStdout();
  ASSERT_EQ(rg, 0);
  ASSERT_EQ(rm, 0);
  const SweepDocument dg = read_sweep_document(grid), dm = read_sweep_document(dir + "/summary.json");
  EXPECT_EQ(dg.sweep, "ballistic-grid");
  EXPECT_EQ(dg.samples, 16);
  ASSERT_EQ(dg.groups.size(), 4u);  // one per s: a 4 x 4 grid
  for (const auto& gr : dg.groups) {
    EXPECT_EQ(gr.samples, 4);
    ASSERT_EQ(gr.inputs.size(), 1u);
    EXPECT_EQ(gr.inputs[0].first, "s_nu");
  }
  EXPECT_EQ(dm.sweep, "monte-carlo");
  EXPECT_EQ(dm.case_id, "r6-schuler");
  ASSERT_EQ(dm.groups.size(), 1u);
  EXPECT_EQ(dm.groups[0].samples, 6);
  EXPECT_GT(dm.groups[0].work.matrix_exponentials, 0);  // expm's work, counted
  // The shard's lines: every index once, with its seed.
  std::ifstream shard(dir + "/samples-00000.jsonl");
  std::vector<bool> seen(6, false);
  for (std::string line; std::getline(shard, line);) {
    const SweepSample x = parse_sweep_sample_line(line, "shard");
    ASSERT_GE(x.index, 0);
    ASSERT_LT(x.index, 6);
    EXPECT_FALSE(seen[static_cast<std::size_t>(x.index)]) << x.index;
    seen[static_cast<std::size_t>(x.index)] = true;
    ASSERT_EQ(x.inputs.size(), 1u);
    EXPECT_EQ(x.inputs[0], (std::pair<std::string, double>{"seed", static_cast<double>(x.index + 1)}));
    EXPECT_GT(x.counters.matrix_exponentials, 0);
  }
  for (bool b : seen) EXPECT_TRUE(b);
  // Round trip of what was read, to the same text.
  EXPECT_EQ(sweep_document_json(parse_sweep_document(sweep_document_json(dm), "again")), sweep_document_json(dm));
  // A verify document is not a sweep, and the message says which schema it is.
  const std::string msg = [&] {
    try {
      parse_sweep_document(verify_document_json(sample()), "v.json");
    } catch (const ResultsError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_EQ(msg, "v.json: schema 'gyrobench.verify', not 'gyrobench.sweep'");
  fs::remove(grid);
  fs::remove_all(dir);
}
