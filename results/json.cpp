#include "gyrobench/results/json.hpp"

#include "json_fields.hpp"
#include "read_file.hpp"
#include "record_fields.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <utility>

namespace gyro {

using namespace json_fields;

// nlohmann's message without its tag ("[json.exception.parse_error.101] ").
std::string untagged(const std::exception& e) {
  std::string what = e.what();
  if (what.rfind("[json.exception.", 0) == 0)
    if (const auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
  return what;
}

std::string read_results_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ResultsError(path + " is a folder; give the JSON file");
  // A regular file only (a device such as /dev/zero is read until memory runs out, a FIFO blocks),
  // and at most 4 GiB: the results of every case with their figures are a few MB.
  const auto st = std::filesystem::status(path, ec);
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw ResultsError(path + ": is not a regular file (a device, a pipe or a socket); give the JSON file");
  if (std::filesystem::exists(st) && std::filesystem::file_size(path, ec) > (std::uintmax_t{4} << 30))
    throw ResultsError(path + ": larger than 4 GiB, which no results file of gyrobench is");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ResultsError(path + ": cannot be read");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ResultsError(path + ": read error");
  return ss.str();
}

// Each record's fields, once (record_fields.hpp): to_json and from_json below are its two visitors.
// `Self` is the record, const for the writer.

template <class Self, class V>
void fields(Self& c, V& v) requires std::is_same_v<std::remove_const_t<Self>, Counters> {
  v("rhs_evals", c.rhs_evals, A);
  v("jacobian_evals", c.jacobian_evals, A);
  v("steps_accepted", c.steps_accepted, A);
  v("steps_rejected", c.steps_rejected, A);
  v("matrix_exponentials", c.matrix_exponentials, A);
}

template <class Self, class V>
void fields(Self& m, V& v) requires std::is_same_v<std::remove_const_t<Self>, ErrorMetrics> {
  v("scale", m.scale, R);
  v("final_abs", m.final_abs, A);
  v("linf_abs", m.linf_abs, A);
  v("l2_abs", m.l2_abs, A);
  v("final_rel", m.final_rel, A);
  v("linf_rel", m.linf_rel, R);
  v("l2_rel", m.l2_rel, A);
  v("scd", m.scd, A);
  v("linf_by_component", m.linf_by_component, A);
}

template <class Self, class V>
void fields(Self& p, V& v) requires std::is_same_v<std::remove_const_t<Self>, LadderPoint> {
  v("parameter", p.parameter, R);
  v("rel_error", p.rel_error, R);
  v("rhs_evals", p.rhs_evals, A);
  v("steps", p.steps, S);
  v("used", p.used, S);
  v("pair_slope", p.pair_slope, S);
}

template <class Self, class V>
void fields(Self& r, V& v) requires std::is_same_v<std::remove_const_t<Self>, VerifyRow> {
  v("case", r.case_id, R);
  v("solver", r.solver, R);
  v("check", r.check, R);
  v.enumerated("verdict", r.verdict, verdict_id, parse_verdict, R);
  v("rule", r.rule, S);
  v("detail", r.detail, S);
  v("measure", r.measure, S);
  v("measured", r.measured, S);
  v("expected", r.expected, S);
  v.enumerated("bound_kind", r.bound_kind, bound_kind_id, parse_bound_kind, A, "none");
  v("bound", r.bound, S);
  v("unit", r.unit, S);
  v("errors", r.errors, S);
  v("counters", r.counters, A);
  v.group(!r.ladder.empty(), [&] {
    v("ladder_parameter", r.ladder_parameter, A);
    v("ladder", r.ladder, A);
  });
  v.group(!r.history_t.empty(), [&] {
    v("history_t", r.history_t, A);
    v("history_rel_error", r.history_rel_error, A);
  });
  v.on_read(r, [](auto& row) {
    if (row.history_t.size() != row.history_rel_error.size())
      throw ResultsError("history_t and history_rel_error differ in length");
  });
}

template <class Self, class V>
void fields(Self& f, V& v) requires std::is_same_v<std::remove_const_t<Self>, ClaimSolverFailure> {
  v("solver", f.solver, R);
  v("message", f.message, R);
}

std::string_view status_id(ClaimStatus s) { return claim_status_name(s); }
std::string source_id(const Source& s) { return s.text(); }
Source read_source(const std::string& text, Paper paper = Paper::none) {
  try {
    return parse_source(text, paper);
  } catch (const std::invalid_argument& e) {
    throw ResultsError(e.what());
  }
}
std::string_view rule_id(ClaimRule r) { return claim_rule_id(r); }

template <class Self, class V>
void fields(Self& c, V& v) requires std::is_same_v<std::remove_const_t<Self>, ClaimRecord> {
  v("case", c.case_id, R);
  v("claim", c.claim, R);
  v.enumerated("verdict", c.verdict, verdict_id, parse_verdict, R);
  v.enumerated(
      "source", c.source, source_id, [](const std::string& t) { return read_source(t); }, S);
  v("statement", c.statement, S);
  v("truth", c.truth, S);
  v("system", c.system, S);
  v("printed", c.printed, S);
  v("computed", c.computed, S);
  v("rel_diff", c.rel_diff, S);
  v("observed_order", c.observed_order, S);
  v("expected_order", c.expected_order, S);
  v("expected_value", c.expected_value, S);
  v("computed_value", c.computed_value, S);
  v("bound", c.bound, S);
  v.enumerated("status", c.status, status_id, parse_claim_status, S);
  v.enumerated("rule", c.rule, rule_id, parse_claim_rule, S);
  v("detail", c.detail, S);
  v.group(!c.ladder.empty(), [&] {
    v("ladder_parameter", c.ladder_parameter, A);
    v("ladder", c.ladder, A);
    v("quantity", c.quantity, S);
    v("interval", c.interval, S);
    v("scale", c.scale, S);
    v("order_tolerance", c.order_tolerance, S);
  });
  v("solver_failures", c.solver_failures, S);
}

template <class Self, class V>
void fields(Self& s, V& v) requires std::is_same_v<std::remove_const_t<Self>, Series> {
  v("label", s.label, A);
  v("points", s.points, A);
  v("x", s.x, R);
  v("y", s.y, R);
  v.on_read(s, [](auto& series) {
    if (series.x.size() != series.y.size())
      throw ResultsError("a series has " + std::to_string(series.x.size()) + " x and " +
                         std::to_string(series.y.size()) + " y values");
  });
}

template <class Self, class V>
void fields(Self& f, V& v) requires std::is_same_v<std::remove_const_t<Self>, Figure> {
  v("name", f.name, R);
  v("title", f.title, A);
  v("xlabel", f.xlabel, A);
  v("ylabel", f.ylabel, A);
  v("logx", f.logx, A);
  v("logy", f.logy, A);
  v("series", f.series, R);
}

template <class Self, class V>
void fields(Self& t, V& v) requires std::is_same_v<std::remove_const_t<Self>, Table> {
  v("name", t.name, R);
  v("title", t.title, A);
  v("header", t.header, R);
  v("rows", t.rows, R);
}

template <class Self, class V>
void fields(Self& c, V& v) requires std::is_same_v<std::remove_const_t<Self>, CaseRecord> {
  v("id", c.id, R);
  v("title", c.title, A);
  v("paper", c.paper, A);
  v("section", c.section, A);
  v.enumerated(
      "equations", c.equations, [&c](const Source& s) { return s.text_beside(c.paper); },
      [&c](const std::string& t) { return read_source(t, paper_named(c.paper)); }, A);
  v("kind", c.kind, R);
  v.on_read(c, [](auto& rec) {
    if (rec.kind != "exact" && rec.kind != "asymptotic" && rec.kind != "invariant")
      throw ResultsError("case " + rec.id + ": unknown kind '" + rec.kind + "'");
  });
  v("reference", c.reference, A);
  v("system", c.system, S);
  v("parameters", c.parameters, A);
  v("figures", c.figures, A);
  v("tables", c.tables, A);
}

template <class Self, class V>
void fields(Self& s, V& v) requires std::is_same_v<std::remove_const_t<Self>, SolverRecord> {
  v("id", s.id, R);
  v("kind", s.kind, R);
  v.on_read(s, [](auto& rec) {
    if (rec.kind != "fixed-step" && rec.kind != "adaptive" && rec.kind != "exact")
      throw ResultsError("solver " + rec.id + ": unknown kind '" + rec.kind + "'");
  });
  v("order", s.order, A);
  // Absent in results written before it was stored: an exact solver's is exact, an order of 0
  // was a variable order without a bound, any other a fixed one.
  v.on_read(s, [](auto& rec) {
    rec.order_kind = rec.kind == "exact" ? "exact" : rec.order == 0 ? "variable" : "fixed";
  });
  v("order_kind", s.order_kind, A);
  v.on_read(s, [](auto& rec) {
    if (rec.order_kind != "fixed" && rec.order_kind != "variable" && rec.order_kind != "exact")
      throw ResultsError("solver " + rec.id + ": unknown order_kind '" + rec.order_kind + "'");
  });
  v("stiff", s.stiff, A);
  v("family", s.family, A);
  v("description", s.description, A);
  // Absent in results written before it was stored: those held the built-in solvers only.
  v("origin", s.origin, A);
  v.on_read(s, [](auto& rec) {
    if (rec.origin != "built-in" && rec.origin != "third-party" && rec.origin != "user")
      throw ResultsError("solver " + rec.id + ": unknown origin '" + rec.origin + "'");
  });
  v("peer", s.peer, A);
}

template <class Self, class V>
void fields(Self& e, V& v) requires std::is_same_v<std::remove_const_t<Self>, EquationRecord> {
  v("paper", e.paper, R);
  v("equation", e.equation, R);
  v("section", e.section, R);
  v("claims", e.claims, R);
  v("cases", e.cases, R);
  v("text", e.text, S);
  v("reason", e.reason, S);
  v("problem", e.problem, S);
}

template <class Self, class V>
void fields(Self& r, V& v) requires std::is_same_v<std::remove_const_t<Self>, CrossReferenceRecord> {
  v("paper", r.paper, R);
  v("id", r.id, R);
  v("section", r.section, R);
  v("reference", r.reference, R);
  v("verdict", r.verdict, R);
  v("use", r.use, R);
  v("context", r.context, R);
  v("should_be", r.should_be, S);
  v("problem", r.problem, S);
}

void to_json(json& j, const ClaimSolverFailure& f) { write_fields(j, f); }
void from_json(const json& j, ClaimSolverFailure& f) { read_fields(j, f); }
void to_json(json& j, const Counters& c) { write_fields(j, c); }
void from_json(const json& j, Counters& c) { read_fields(j, c); }
void to_json(json& j, const ErrorMetrics& m) { write_fields(j, m); }
void from_json(const json& j, ErrorMetrics& m) { read_fields(j, m); }
void to_json(json& j, const LadderPoint& p) { write_fields(j, p); }
void from_json(const json& j, LadderPoint& p) { read_fields(j, p); }
void to_json(json& j, const VerifyRow& r) {
  if (r.verdict == Verdict::not_judged)
    throw InternalError("the check " + r.case_id + " / " + r.solver + " / " + r.check + " was never judged");
  write_fields(j, r);
}
void from_json(const json& j, VerifyRow& r) { read_fields(j, r); }
void to_json(json& j, const ClaimRecord& c) {
  if (c.verdict == Verdict::not_judged)
    throw InternalError("the claim " + c.case_id + " / " + c.claim + " was never judged");
  write_fields(j, c);
}
void from_json(const json& j, ClaimRecord& c) { read_fields(j, c); }
void to_json(json& j, const Series& s) { write_fields(j, s); }
void from_json(const json& j, Series& s) { read_fields(j, s); }
void to_json(json& j, const Figure& f) { write_fields(j, f); }
void from_json(const json& j, Figure& f) { read_fields(j, f); }
void to_json(json& j, const Table& t) { write_fields(j, t); }
void from_json(const json& j, Table& t) { read_fields(j, t); }
void to_json(json& j, const CaseRecord& c) { write_fields(j, c); }
void from_json(const json& j, CaseRecord& c) { read_fields(j, c); }
void to_json(json& j, const SolverRecord& s) { write_fields(j, s); }
void from_json(const json& j, SolverRecord& s) { read_fields(j, s); }
void to_json(json& j, const EquationRecord& e) { write_fields(j, e); }
void from_json(const json& j, EquationRecord& e) { read_fields(j, e); }
void to_json(json& j, const CrossReferenceRecord& r) { write_fields(j, r); }
void from_json(const json& j, CrossReferenceRecord& r) { read_fields(j, r); }

template <class Self, class V>
void fields(Self& d, V& v) requires std::is_same_v<std::remove_const_t<Self>, VerifyDocument> {
  v.schema(kVerifySchema);
  v.strings("environment", d.environment, S);
  v("solvers", d.solvers, A);
  v("cases", d.cases, A);
  v("checks", d.checks, R);
  v("claims", d.claims, R);
  v("equations", d.equations, S);
  v("cross_references", d.cross_references, S);
}

void to_json(json& j, const VerifyDocument& d) { write_fields(j, d); }
void from_json(const json& j, VerifyDocument& d) { read_fields(j, d); }

std::string verify_document_json(const VerifyDocument& d) { return json(d).dump(1) + '\n'; }

VerifyDocument parse_verify_document(std::string_view text, const std::string& name) {
  return parse_document<VerifyDocument>(text, name);
}

VerifyDocument read_verify_document(const std::string& path) {
  return parse_verify_document(read_results_file(path), path);
}

}  // namespace gyro
