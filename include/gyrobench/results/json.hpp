// The results schema in JSON (nlohmann-json): one to_json/from_json per record type, and the
// documents with their schema name and version.  Every number stored is finite (a non-finite one
// is a bug upstream: writing it throws); an optional field that is absent is "not measured".
//
//   {"schema": "gyrobench.verify", "schema_version": 1, "environment": {...},
//    "solvers": [SolverRecord...], "cases": [CaseRecord...],
//    "checks": [VerifyRow...], "claims": [ClaimRecord...]}
//   {"schema": "gyrobench.sweep", "schema_version": 1, "sweep": ..., "case": ..., "solver": ...,
//    "threads": N, "summary": {...}, "samples": [SweepSample...]}
//
// The README's "Results schema" lists every field with its unit.
#pragma once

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

// Stored results that cannot be read: one line naming the file and the problem.
class ResultsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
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
void to_json(nlohmann::ordered_json& j, const VerifyDocument& d);  // with "schema" and "schema_version"
void from_json(const nlohmann::ordered_json& j, VerifyDocument& d);  // checks both

void to_json(nlohmann::ordered_json& j, const RunDocument& d);  // with "schema" and "schema_version"
void from_json(const nlohmann::ordered_json& j, RunDocument& d);
void to_json(nlohmann::ordered_json& j, const SweepSample& s);
void from_json(const nlohmann::ordered_json& j, SweepSample& s);
void to_json(nlohmann::ordered_json& j, const SweepDocument& d);  // with "schema" and "schema_version"
void from_json(const nlohmann::ordered_json& j, SweepDocument& d);

Verdict parse_verdict(std::string_view id);        // throws ResultsError for an unknown id
BoundKind parse_bound_kind(std::string_view id);   // likewise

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
SweepDocument parse_sweep_document(std::string_view text, const std::string& name);
SweepDocument read_sweep_document(const std::string& path);

}  // namespace gyro
