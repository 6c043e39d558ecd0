// The documents beside verify's in the results schema: run --json's trajectory with its nulls and
// options, a sweep statistic's conditional fields, and Google Benchmark's JSON read into the
// schema (the work-precision rows and the runs against their limits), and a sweep summary spliced
// from its groups serialised apart.
#include "gyrobench/cli/run.hpp"
#include "gyrobench/results/json.hpp"
#include "gyrobench/sweeps/sweep.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace gyro;
namespace fs = std::filesystem;

// run --json is the schema's run document: the trajectory beside its reference, one row per time.
TEST(ResultsSchema, RunJsonIsTheSchema) {
  const char* argv[] = {"gyrobench", "run", "r3-fixed-base", "--solver", "rk4", "--json"};
  testing::internal::CaptureStdout();
  const int rc = gyro::cli::run(6, const_cast<char**>(argv));
  const std::string text = testing::internal::GetCapturedStdout();
  ASSERT_EQ(rc, 0);
  const RunDocument d = parse_run_document(text, "stdout");
  EXPECT_EQ(d.case_id, "r3-fixed-base");
  EXPECT_EQ(d.solver, "rk4");
  EXPECT_EQ(d.state_names.size(), 4u);
  ASSERT_EQ(d.states.size(), d.times.size());
  ASSERT_TRUE(d.reference && d.errors);
  EXPECT_EQ(d.reference->size(), d.times.size());
  EXPECT_GT(d.dt, 0);  // the step it ran with is stored
  EXPECT_GT(d.counters.rhs_evals, 0);
}

// The run document's nulls and options, and a sweep statistic's conditional fields, as declared:
// a case without a reference stores null and reads back none; a statistic of no values has no
// extremes, and one of some values without them is refused; a histogram bin given twice counts
// twice; the quantile bounds are written for a reader and not read back.
TEST(ResultsSchema, RunNullsAndSweepStatisticsReadBack) {
  RunDocument d;
  d.case_id = "c";
  d.solver = "s";
  d.rtol = 1e-8;
  d.times = {0, 1};
  d.states = {{0.0}, {1.0}};
  d.state_names = {"x"};
  const std::string text = run_document_json(d);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  EXPECT_TRUE(j.at("reference").is_null());  // null, not absent: the field says the case has none
  EXPECT_TRUE(j.at("errors").is_null());
  EXPECT_EQ(j.at("options").at("rtol"), 1e-8);
  const RunDocument back = parse_run_document(text, "r.json");
  EXPECT_FALSE(back.reference || back.errors);
  EXPECT_EQ(back.rtol, 1e-8);
  EXPECT_EQ(run_document_json(back), text);
  nlohmann::ordered_json bad = j;
  bad["options"] = 3;  // an options that is no object
  EXPECT_THROW(parse_run_document(bad.dump(), "r.json"), ResultsError);
  bad = j;
  bad["states"].push_back({2.0});  // one row more than times
  EXPECT_THROW(parse_run_document(bad.dump(), "r.json"), ResultsError);

  nlohmann::ordered_json none = {
      {"name", "e"}, {"count", 0}, {"non_positive", 0}, {"log10_bins_50", nlohmann::ordered_json::array()}};
  SweepStat s = none.get<SweepStat>();
  EXPECT_EQ(s.count, 0);
  nlohmann::ordered_json some = {
      {"name", "e"}, {"count", 3}, {"non_positive", 0}, {"log10_bins_50", {{-600, 2}, {-600, 1}}}};
  EXPECT_THROW(some.get<SweepStat>(), ResultsError);  // three values, no min or max
  some["min"] = 1e-12;
  some["argmin"] = 0;
  some["max"] = 1.1e-12;
  some["argmax"] = 2;
  s = some.get<SweepStat>();
  EXPECT_EQ(s.histogram.at(-600), 3);
  const nlohmann::ordered_json out = s;
  EXPECT_EQ(out.at("p99_at_most"), sweep_quantile_bound(s, 0.99));
  EXPECT_FALSE(none.get<SweepStat>().count > 0 || nlohmann::ordered_json(none.get<SweepStat>()).contains("min"));
}

// Google Benchmark's JSON read into the schema: bare NaN read (as Google Benchmark writes an
// undefined CV), the median aggregate preferred over the repetitions, ns converted to µs, the
// counters under their schema names; a wp/ run without one of them is refused, naming it.
TEST(ResultsSchema, GoogleBenchmarkJsonIsReadIntoTheSchema) {
  const std::string text = R"({"context": {"host_name": "h", "num_cpus": 2},
 "benchmarks": [
  {"name": "wp/c/s/rtol=1e-08_median", "run_name": "wp/c/s/rtol=1e-08", "run_type": "aggregate",
   "aggregate_name": "median", "repetitions": 3, "cpu_time": 2500, "time_unit": "ns", "rel_error": 3e-9,
   "parameter": 1e-8, "rhs_evals": 120, "jacobian_evals": 0, "steps_accepted": 20, "steps_rejected": 1,
   "matrix_exponentials": 0},
  {"name": "wp/c/s/rtol=1e-08_cv", "run_name": "wp/c/s/rtol=1e-08", "run_type": "aggregate",
   "aggregate_name": "cv", "repetitions": 3, "cpu_time": 0.04, "time_unit": "ns", "rel_error": NaN},
  {"name": "wp/c/s/rtol=1e-08", "run_name": "wp/c/s/rtol=1e-08", "run_type": "iteration", "repetitions": 3,
   "cpu_time": 9999, "time_unit": "ns", "rel_error": 3e-9, "parameter": 1e-8, "rhs_evals": 120,
   "jacobian_evals": 0, "steps_accepted": 20, "steps_rejected": 1, "matrix_exponentials": 0},
  {"name": "BM_other", "run_type": "iteration", "cpu_time": -nan, "time_unit": "us"}
 ]})";
  const gyro::BenchDocument b = gyro::parse_google_benchmark(text, "wp.json");
  ASSERT_EQ(b.rows.size(), 1u);
  const gyro::BenchRow& r = b.rows[0];
  EXPECT_EQ(r.case_id, "c");
  EXPECT_EQ(r.solver, "s");
  EXPECT_EQ(r.rung, "rtol=1e-08");
  EXPECT_EQ(r.cpu_time_us, 2.5);  // the median aggregate, 2500 ns
  EXPECT_EQ(r.cv, 0.04);
  EXPECT_EQ(r.repetitions, 3);
  EXPECT_EQ(r.counters.rhs_evals, 120);
  EXPECT_EQ(r.counters.steps_rejected, 1);
  ASSERT_EQ(b.context.size(), 2u);
  EXPECT_EQ(b.context[1], (std::pair<std::string, std::string>{"num_cpus", "2"}));
  // In the schema and back.
  const gyro::BenchDocument back = gyro::parse_bench_document(gyro::bench_document_json(b), "b.json");
  ASSERT_EQ(back.rows.size(), 1u);
  EXPECT_EQ(back.rows[0].cpu_time_us, 2.5);
  EXPECT_EQ(back.rows[0].counters.steps_accepted, 20);
  // The old vocabulary ("steps" for steps_accepted) is not gyrobench's: refused, naming the counter.
  std::string old = text;
  for (std::size_t p; (p = old.find("\"steps_accepted\"")) != std::string::npos;) old.replace(p, 16, "\"steps\"");
  try {
    gyro::parse_google_benchmark(old, "old.json");
    FAIL() << "a wp/ run without steps_accepted was read";
  } catch (const ResultsError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "old.json: wp/c/s/rtol=1e-08 has no counter 'steps_accepted' (gyro_benchmarks writes it on every wp/ run)");
  }
}

// A run timed against its limit (counters limit_us and ratio_to_limit): its median aggregate
// read, with the solve's own (manual) time, and Google Benchmark's suffixes taken off its name;
// without aggregates its first repetition; a non-positive ratio refused.
TEST(ResultsSchema, RunsAgainstTheirLimitAreRead) {
  const std::string row = R"({"context": {}, "benchmarks": [
  {"name": "wp/c/s/exact", "run_name": "wp/c/s/exact", "run_type": "iteration", "cpu_time": 10, "time_unit": "us",
   "rel_error": 1e-16, "parameter": 0, "rhs_evals": 0, "jacobian_evals": 0, "steps_accepted": 5,
   "steps_rejected": 0, "matrix_exponentials": 2},
  {"name": "rec/x/expm/iterations:30/manual_time", "run_name": "rec/x/expm/iterations:30/manual_time",
   "run_type": "iteration", "real_time": 80, "cpu_time": 900, "time_unit": "us", "limit_us": 60,
   "ratio_to_limit": RATIO},
  {"name": "rec/x/expm/iterations:30/manual_time", "run_name": "rec/x/expm/iterations:30/manual_time",
   "run_type": "iteration", "real_time": 99, "cpu_time": 900, "time_unit": "us", "limit_us": 61,
   "ratio_to_limit": 1.5}AGGREGATE
 ]})";
  auto with = [&](const std::string& ratio, const std::string& aggregate) {
    std::string t = row;
    t.replace(t.find("RATIO"), 5, ratio);
    t.replace(t.find("AGGREGATE"), 9, aggregate);
    return t;
  };
  gyro::BenchDocument b = gyro::parse_google_benchmark(with("1.25", ""), "wp.json");
  ASSERT_EQ(b.limits.size(), 1u);
  EXPECT_EQ(b.limits[0].name, "rec/x/expm");
  EXPECT_EQ(b.limits[0].cpu_time_us, 80);  // the first repetition, its manual time
  EXPECT_EQ(b.limits[0].limit_us, 60);
  EXPECT_EQ(b.limits[0].ratio, 1.25);
  b = gyro::parse_google_benchmark(with("1.25", R"(, {"name": "rec/x/expm/iterations:30/manual_time_median", "run_name":
      "rec/x/expm/iterations:30/manual_time", "run_type": "aggregate", "aggregate_name": "median",
      "real_time": 85000, "cpu_time": 1, "time_unit": "ns", "limit_us": 62, "ratio_to_limit": 1.3})"),
                                   "wp.json");
  ASSERT_EQ(b.limits.size(), 1u);
  EXPECT_EQ(b.limits[0].cpu_time_us, 85);  // the median, in µs
  EXPECT_EQ(b.limits[0].ratio, 1.3);
  const gyro::BenchDocument back = gyro::parse_bench_document(gyro::bench_document_json(b), "b.json");
  ASSERT_EQ(back.limits.size(), 1u);
  EXPECT_EQ(back.limits[0].limit_us, 62);
  EXPECT_THROW(gyro::parse_google_benchmark(with("-1", ""), "wp.json"), gyro::ResultsError);
  EXPECT_THROW(gyro::parse_google_benchmark(with("NaN", ""), "wp.json"), gyro::ResultsError);
  EXPECT_FALSE(back.limits[0].ratio_min);  // no min and max aggregates: no range
}

// The ratio's range over the repetitions: the min and max aggregates (benchmarks' range_min and
// range_max statistics) beside the median, kept through the schema's round trip; a median outside
// its own range is a damaged file, refused.
TEST(ResultsSchema, ALimitsRangeOverItsRepetitionsIsRead) {
  auto doc = [](const std::string& lo, const std::string& hi) {
    // A wp/ row: a benchmark file holds one at least.
    std::string t = R"({"context": {}, "benchmarks": [
  {"name": "wp/c/s/exact", "run_name": "wp/c/s/exact", "run_type": "iteration", "cpu_time": 10, "time_unit": "us",
   "rel_error": 1e-16, "parameter": 0, "rhs_evals": 0, "jacobian_evals": 0, "steps_accepted": 5,
   "steps_rejected": 0, "matrix_exponentials": 2},)";
    for (const auto& [agg, ratio] : {std::pair<std::string, std::string>{"median", "1.3"}, {"min", lo}, {"max", hi}})
      t += std::string(agg == "median" ? "" : ",") + R"({"name": "mc/sample/iterations:15/manual_time_)" + agg +
           R"(", "run_name": "mc/sample/iterations:15/manual_time", "run_type": "aggregate", "repetitions": 3,
           "aggregate_name": ")" +
           agg + R"(", "real_time": 11, "cpu_time": 1, "time_unit": "ms", "limit_us": 4800,
           "ratio_to_limit": )" +
           ratio + "}";
    return t + "]}";
  };
  const gyro::BenchDocument b = gyro::parse_google_benchmark(doc("1.25", "1.41"), "wp.json");
  ASSERT_EQ(b.limits.size(), 1u);
  EXPECT_EQ(b.limits[0].name, "mc/sample");
  EXPECT_EQ(b.limits[0].repetitions, 3);
  ASSERT_TRUE(b.limits[0].ratio_min && b.limits[0].ratio_max);
  EXPECT_EQ(*b.limits[0].ratio_min, 1.25);
  EXPECT_EQ(*b.limits[0].ratio_max, 1.41);
  const gyro::BenchDocument back = gyro::parse_bench_document(gyro::bench_document_json(b), "b.json");
  ASSERT_EQ(back.limits.size(), 1u);
  EXPECT_EQ(back.limits[0].repetitions, 3);
  EXPECT_EQ(back.limits[0].ratio_min, b.limits[0].ratio_min);
  EXPECT_EQ(back.limits[0].ratio_max, b.limits[0].ratio_max);
  EXPECT_THROW(gyro::parse_google_benchmark(doc("1.35", "1.41"), "wp.json"), gyro::ResultsError);  // 1.3 < min
  EXPECT_THROW(gyro::parse_google_benchmark(doc("1.25", "-2"), "wp.json"), gyro::ResultsError);
}

#ifdef GYRO_BENCH_BIN
// What gyro_benchmarks writes is what the reader reads: one fixed-step and the exact solver on
// one case, one repetition each, every counter present and under its schema name; and a run
// timed against its limit, with its ratio.
TEST(ResultsSchema, BenchmarkJsonIsTheSchema) {
  const fs::path out = fs::temp_directory_path() / ("gyro-wp-" + std::to_string(::getpid()) + ".json");
  const std::string cmd = std::string("'") + GYRO_BENCH_BIN +
                          "' --benchmark_filter='^(wp/r3-fixed-base/(expm|rk4)/|BM_expm_solve/240)'"
                          " --benchmark_min_time=0.001"
                          " --benchmark_repetitions=1 --benchmark_format=json --benchmark_out='" +
                          out.string() + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const gyro::BenchDocument b = gyro::read_google_benchmark(out.string());
  fs::remove(out);
  ASSERT_GE(b.rows.size(), 2u);  // expm's one rung and rk4's ladder
  bool expm = false;
  for (const auto& r : b.rows) {
    EXPECT_EQ(r.case_id, "r3-fixed-base");
    EXPECT_GT(r.cpu_time_us, 0);
    if (r.solver == "expm") {
      expm = true;
      EXPECT_GT(r.counters.matrix_exponentials, 0);
      EXPECT_EQ(r.counters.rhs_evals, 0);
    } else {
      EXPECT_GT(r.counters.rhs_evals, 0) << r.rung;
      EXPECT_GT(r.parameter, 0) << r.rung;  // rk4's dt
    }
  }
  EXPECT_TRUE(expm);
  ASSERT_EQ(b.limits.size(), 1u);
  EXPECT_EQ(b.limits[0].name, "BM_expm_solve/240");
  EXPECT_GT(b.limits[0].ratio, 0);
  EXPECT_GT(b.limits[0].limit_us, 0);
}
#endif

// A summary spliced from its groups' elements made apart (the sweep's threads) is the bytes of
// one serialisation: random documents with random groups, statistics and failures, and the edge
// cases of no group and one.
TEST(ResultsSchema, SweepSummarySplicedFromItsGroupsIsTheSameBytes) {
  std::mt19937 rng(11);
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  for (int trial = 0; trial < 40; ++trial) {
    SweepDocument d;
    d.sweep = trial % 2 ? "monte-carlo" : "ballistic-grid";
    if (trial % 2) d.case_id = "r6-schuler", d.solver = "expm";
    d.samples = 1000 + trial;
    d.summary = {{"points", 1000.0 + trial}, {"max_rel", u(0, 1e-12)}};
    const int ngroups = trial == 0 ? 0 : trial == 1 ? 1 : static_cast<int>(u(2, 30));
    for (int g = 0; g < ngroups; ++g) {
      SweepGroup grp;
      grp.group = g;
      grp.inputs = {{"s_nu", u(0.3, 3)}};
      grp.samples = static_cast<long>(u(1, 200));
      if (g % 7 == 3) grp.failed = 2, grp.first_failed = 5, grp.first_failure = "a \"quoted\"\nmessage";
      for (const char* name : {"B", "rel_linf"}) {
        SweepStat s;
        s.name = name;
        for (long i = 0; i < grp.samples; ++i) add_value(s, std::pow(10.0, u(-14, 2)), i);
        grp.outputs.push_back(s);
      }
      grp.work.rhs_evals = g * 17;
      d.groups.push_back(grp);
    }
    std::vector<std::string> elements;
    for (const SweepGroup& g : d.groups) elements.push_back(sweep_group_element(g));
    ASSERT_EQ(sweep_document_json(d, elements), sweep_document_json(d)) << "trial " << trial;
  }
  SweepDocument one;
  one.sweep = "case";
  one.groups.resize(2);
  EXPECT_THROW(sweep_document_json(one, {"x"}), std::logic_error);  // one element a group
}
