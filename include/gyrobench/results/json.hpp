// The results schema in JSON (nlohmann-json): one to_json/from_json per record type, and the
// documents with their schema name and version.  Every number stored is finite (a non-finite one
// is a bug upstream: writing it throws); an optional field that is absent is "not measured".
//
//   {"schema": "gyrobench.verify", "schema_version": 1, "environment": {...},
//    "solvers": [SolverRecord...], "cases": [CaseRecord...],
//    "checks": [VerifyRow...], "claims": [ClaimRecord...], and when every built-in case ran
//    "equations": [EquationRecord...], "cross_references": [CrossReferenceRecord...]}
//   {"schema": "gyrobench.sweep", "schema_version": 1, "sweep": ..., "case": ..., "solver": ...,
//    "samples": N, "summary": {...}, "groups": [SweepGroup...]}
//   a sweep's shards, JSON Lines: one SweepSample per line (samples-R.jsonl), one SweepBlock per
//   line (blocks-R.jsonl)
//   {"schema": "gyrobench.bench", "schema_version": 1, "source": FILE, "context": {...},
//    "rows": [BenchRow...], "limits": [LimitRow...]}
//   {"schema": "gyrobench.study", "schema_version": 1, "environment": {...}, "case": CaseRecord,
//    "summary": {...}, "notes": [...], "targets": [...], "rows": [BenchRow...]}
//
// docs/results-schema.md lists every field with its unit.
#pragma once

#include "gyrobench/ode/error.hpp"
#include "gyrobench/results/records.hpp"

#include <nlohmann/json_fwd.hpp>

#include <stdexcept>
#include <string>
#include <string_view>

namespace gyro {

inline constexpr int kSchemaVersion = 1;
inline constexpr const char* kVerifySchema = "gyrobench.verify";
inline constexpr const char* kSweepSchema = "gyrobench.sweep";
inline constexpr const char* kRunSchema = "gyrobench.run";
inline constexpr const char* kBenchSchema = "gyrobench.bench";
inline constexpr const char* kStudySchema = "gyrobench.study";
inline constexpr const char* kBatterySchema = "gyrobench.battery";
inline constexpr const char* kScoresSchema = "gyrobench.scores";

// Stored results that cannot be read: one line naming the file and the problem.
class ResultsError : public InputError {
 public:
  using InputError::InputError;
};

void to_json(nlohmann::ordered_json& j, const Counters& c);
void from_json(const nlohmann::ordered_json& j, Counters& c);
void to_json(nlohmann::ordered_json& j, const ErrorMetrics& m);
void from_json(const nlohmann::ordered_json& j, ErrorMetrics& m);
void to_json(nlohmann::ordered_json& j, const LadderPoint& p);
void from_json(const nlohmann::ordered_json& j, LadderPoint& p);
void to_json(nlohmann::ordered_json& j, const VerifyRow& r);
void from_json(const nlohmann::ordered_json& j, VerifyRow& r);
void to_json(nlohmann::ordered_json& j, const ClaimRecord& c);
void to_json(nlohmann::ordered_json& j, const EquationRecord& e);
void from_json(const nlohmann::ordered_json& j, EquationRecord& e);
void to_json(nlohmann::ordered_json& j, const CrossReferenceRecord& r);
void from_json(const nlohmann::ordered_json& j, CrossReferenceRecord& r);
void from_json(const nlohmann::ordered_json& j, ClaimRecord& c);
void to_json(nlohmann::ordered_json& j, const Series& s);
void from_json(const nlohmann::ordered_json& j, Series& s);
void to_json(nlohmann::ordered_json& j, const Figure& f);
void from_json(const nlohmann::ordered_json& j, Figure& f);
void to_json(nlohmann::ordered_json& j, const Table& t);
void from_json(const nlohmann::ordered_json& j, Table& t);
void to_json(nlohmann::ordered_json& j, const CaseRecord& c);
void from_json(const nlohmann::ordered_json& j, CaseRecord& c);
void to_json(nlohmann::ordered_json& j, const SolverRecord& s);
void from_json(const nlohmann::ordered_json& j, SolverRecord& s);
void to_json(nlohmann::ordered_json& j, const VerifyDocument& d);    // with "schema" and "schema_version"
void from_json(const nlohmann::ordered_json& j, VerifyDocument& d);  // checks both

void to_json(nlohmann::ordered_json& j, const RunDocument& d);  // with "schema" and "schema_version"
void from_json(const nlohmann::ordered_json& j, RunDocument& d);
void to_json(nlohmann::ordered_json& j, const SweepSample& s);
void from_json(const nlohmann::ordered_json& j, SweepSample& s);
void to_json(nlohmann::ordered_json& j, const SweepStat& s);  // with p50/p90/p99 bounds for readers
void from_json(const nlohmann::ordered_json& j, SweepStat& s);
void to_json(nlohmann::ordered_json& j, const SweepGroup& g);
void from_json(const nlohmann::ordered_json& j, SweepGroup& g);
void to_json(nlohmann::ordered_json& j, const SweepBlock& b);
void from_json(const nlohmann::ordered_json& j, SweepBlock& b);
void to_json(nlohmann::ordered_json& j, const SweepDocument& d);  // with "schema" and "schema_version"
void from_json(const nlohmann::ordered_json& j, SweepDocument& d);

void to_json(nlohmann::ordered_json& j, const BenchRow& r);
void from_json(const nlohmann::ordered_json& j, BenchRow& r);
void to_json(nlohmann::ordered_json& j, const LimitRow& r);
void from_json(const nlohmann::ordered_json& j, LimitRow& r);
void to_json(nlohmann::ordered_json& j, const BenchDocument& d);  // with "schema" and "schema_version"
void from_json(const nlohmann::ordered_json& j, BenchDocument& d);
void to_json(nlohmann::ordered_json& j, const StudyDocument& d);  // with "schema" and "schema_version"
void from_json(const nlohmann::ordered_json& j, StudyDocument& d);
void to_json(nlohmann::ordered_json& j, const BatteryRow& r);
void from_json(const nlohmann::ordered_json& j, BatteryRow& r);
void to_json(nlohmann::ordered_json& j, const BatteryDocument& d);  // with "schema" and "schema_version"
void from_json(const nlohmann::ordered_json& j, BatteryDocument& d);

// nlohmann's exception message without its tag ("[json.exception.parse_error.101] ").
std::string untagged(const std::exception& e);

Verdict parse_verdict(std::string_view id);             // throws ResultsError for an unknown id
ClaimStatus parse_claim_status(std::string_view name);  // likewise ("" is none)
ClaimRule parse_claim_rule(std::string_view id);        // likewise ("" is none)
BoundKind parse_bound_kind(std::string_view id);        // likewise

// The document as text (indented, one trailing newline).
std::string verify_document_json(const VerifyDocument& d);
// From text; `name` (the file) heads every error: "NAME: problem".
VerifyDocument parse_verify_document(std::string_view text, const std::string& name);
// From a file: unreadable, not JSON, another schema or version, a field of the wrong type — each
// a ResultsError "FILE: problem".
VerifyDocument read_verify_document(const std::string& path);

// The same for a run ("gyrobench.run") and a sweep ("gyrobench.sweep").
std::string run_document_json(const RunDocument& d);
RunDocument parse_run_document(std::string_view text, const std::string& name);
std::string sweep_document_json(const SweepDocument& d);
// The same bytes from each group's element made apart (sweep_group_element, one a group in order):
// a large summary's groups serialised on several threads.
std::string sweep_group_element(const SweepGroup& g);
std::string sweep_document_json(const SweepDocument& d, const std::vector<std::string>& group_elements);
SweepDocument parse_sweep_document(std::string_view text, const std::string& name);
SweepDocument read_sweep_document(const std::string& path);
// One line of a shard, without its newline (compact JSON), and back; a line that cannot be read
// is a ResultsError naming `where`.
std::string sweep_sample_line(const SweepSample& s);
SweepSample parse_sweep_sample_line(std::string_view line, const std::string& where);
std::string sweep_block_line(const SweepBlock& b);
SweepBlock parse_sweep_block_line(std::string_view line, const std::string& where);
// The value below which a fraction q of the stat's values lie, at most: the upper edge of the
// histogram bin that holds the q-quantile (within 4.7%, a bin's width), capped by the maximum.
double sweep_quantile_bound(const SweepStat& s, double q);
std::string bench_document_json(const BenchDocument& d);
BenchDocument parse_bench_document(std::string_view text, const std::string& name);
std::string study_document_json(const StudyDocument& d);
StudyDocument parse_study_document(std::string_view text, const std::string& name);
// The rules' battery ("gyrobench.battery"; gyro_battery --json writes it, report --battery reads it).
std::string battery_document_json(const BatteryDocument& d);
BatteryDocument parse_battery_document(std::string_view text, const std::string& name);
BatteryDocument read_battery_document(const std::string& path);
// Integrators from outside scored under the rules ("gyrobench.scores"; the Python module writes
// it for benchmarks/python/score_scipy.py, report --scores reads it).
void to_json(nlohmann::ordered_json& j, const ScoresDocument& d);  // with "schema" and "schema_version"
void from_json(const nlohmann::ordered_json& j, ScoresDocument& d);
std::string scores_document_json(const ScoresDocument& d);
ScoresDocument parse_scores_document(std::string_view text, const std::string& name);
ScoresDocument read_scores_document(const std::string& path);

// Google Benchmark's own JSON (--benchmark_out of gyro_benchmarks) read into the schema: the
// wp/<case>/<solver>/<rung> runs, their median CPU time and CV (Google Benchmark's aggregates
// when present, else computed from the repetitions), the counters under gyrobench's names.
// Bare NaN, Infinity and -nan (Google Benchmark writes undefined statistics so) are read.  A
// file that is not Google Benchmark's, holds no wp/ run, names a part that is not a plain name
// (letters, digits, _ . = + -), or gives a time or count out of range is a ResultsError.
BenchDocument parse_google_benchmark(std::string_view text, const std::string& name);
BenchDocument read_google_benchmark(const std::string& path);

}  // namespace gyro
