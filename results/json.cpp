#include "gyrobench/results/json.hpp"

#include "json_fields.hpp"
#include "read_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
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

void to_json(json& j, const Counters& c) {
  json o = json{{"rhs_evals", c.rhs_evals},
                {"jacobian_evals", c.jacobian_evals},
                {"steps_accepted", c.steps_accepted},
                {"steps_rejected", c.steps_rejected},
                {"matrix_exponentials", c.matrix_exponentials}};
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, Counters& c) {
  get(j, "rhs_evals", c.rhs_evals);
  get(j, "jacobian_evals", c.jacobian_evals);
  get(j, "steps_accepted", c.steps_accepted);
  get(j, "steps_rejected", c.steps_rejected);
  get(j, "matrix_exponentials", c.matrix_exponentials);
}

void to_json(json& j, const ErrorMetrics& m) {
  json o = json::object();
  put(o, "scale", m.scale);
  put(o, "final_abs", m.final_abs);
  put(o, "linf_abs", m.linf_abs);
  put(o, "l2_abs", m.l2_abs);
  put(o, "final_rel", m.final_rel);
  put(o, "linf_rel", m.linf_rel);
  put(o, "l2_rel", m.l2_rel);
  put(o, "scd", m.scd);
  for (double v : m.linf_by_component) finite("linf_by_component", v);
  o["linf_by_component"] = m.linf_by_component;
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, ErrorMetrics& m) {
  require(j, "scale", m.scale);
  require(j, "linf_rel", m.linf_rel);
  get(j, "final_abs", m.final_abs);
  get(j, "linf_abs", m.linf_abs);
  get(j, "l2_abs", m.l2_abs);
  get(j, "final_rel", m.final_rel);
  get(j, "l2_rel", m.l2_rel);
  get(j, "scd", m.scd);
  get(j, "linf_by_component", m.linf_by_component);
}

void to_json(json& j, const LadderPoint& p) {
  json o = json::object();
  put(o, "parameter", p.parameter);
  put(o, "rel_error", p.rel_error);
  o["rhs_evals"] = p.rhs_evals;
  if (p.steps) o["steps"] = p.steps;
  if (p.used) o["used"] = true;
  put(o, "pair_slope", p.pair_slope);
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, LadderPoint& p) {
  require(j, "parameter", p.parameter);
  require(j, "rel_error", p.rel_error);
  get(j, "rhs_evals", p.rhs_evals);
  get(j, "steps", p.steps);
  get(j, "used", p.used);
  get(j, "pair_slope", p.pair_slope);
}

void to_json(json& j, const VerifyRow& r) {
  if (r.verdict == Verdict::not_judged)
    throw InternalError("the check " + r.case_id + " / " + r.solver + " / " + r.check + " was never judged");
  json o = json{{"case", r.case_id}, {"solver", r.solver}, {"check", r.check}, {"verdict", verdict_id(r.verdict)}};
  put(o, "rule", r.rule);
  put(o, "detail", r.detail);
  put(o, "measure", r.measure);
  put(o, "measured", r.measured);
  put(o, "expected", r.expected);
  o["bound_kind"] = bound_kind_id(r.bound_kind);
  put(o, "bound", r.bound);
  put(o, "unit", r.unit);
  if (r.errors) o["errors"] = *r.errors;
  o["counters"] = r.counters;
  if (!r.ladder.empty()) {
    o["ladder_parameter"] = r.ladder_parameter;
    o["ladder"] = r.ladder;
  }
  if (!r.history_t.empty()) {
    for (double v : r.history_rel_error) finite("history_rel_error", v);
    o["history_t"] = r.history_t;
    o["history_rel_error"] = r.history_rel_error;
  }
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, VerifyRow& r) {
  require(j, "case", r.case_id);
  require(j, "solver", r.solver);
  require(j, "check", r.check);
  std::string v;
  require(j, "verdict", v);
  r.verdict = parse_verdict(v);
  get(j, "rule", r.rule);
  get(j, "detail", r.detail);
  get(j, "measure", r.measure);
  get(j, "measured", r.measured);
  get(j, "expected", r.expected);
  std::string bk = "none";
  get(j, "bound_kind", bk);
  r.bound_kind = parse_bound_kind(bk);
  get(j, "bound", r.bound);
  get(j, "unit", r.unit);
  if (j.contains("errors")) r.errors = as<ErrorMetrics>(j.at("errors"), "errors");
  get(j, "counters", r.counters);
  get(j, "ladder_parameter", r.ladder_parameter);
  if (j.contains("ladder")) require_array(j, "ladder", r.ladder);
  get(j, "history_t", r.history_t);
  get(j, "history_rel_error", r.history_rel_error);
  if (r.history_t.size() != r.history_rel_error.size())
    throw ResultsError("history_t and history_rel_error differ in length");
}

void to_json(json& j, const ClaimRecord& c) {
  if (c.verdict == Verdict::not_judged)
    throw InternalError("the claim " + c.case_id + " / " + c.claim + " was never judged");
  json o = json{{"case", c.case_id}, {"claim", c.claim}, {"verdict", verdict_id(c.verdict)}};
  put(o, "source", c.source);
  put(o, "statement", c.statement);
  put(o, "truth", c.truth);
  put(o, "printed", c.printed);
  put(o, "computed", c.computed);
  put(o, "rel_diff", c.rel_diff);
  put(o, "observed_order", c.observed_order);
  put(o, "expected_order", c.expected_order);
  put(o, "expected_value", c.expected_value);
  put(o, "computed_value", c.computed_value);
  put(o, "bound", c.bound);
  put(o, "status", std::string(claim_status_name(c.status)));
  put(o, "rule", std::string(claim_rule_id(c.rule)));
  put(o, "detail", c.detail);
  if (!c.ladder.empty()) {
    o["ladder_parameter"] = c.ladder_parameter;
    o["ladder"] = c.ladder;
    put(o, "quantity", c.quantity);
    put(o, "interval", c.interval);
    put(o, "scale", c.scale);
    put(o, "order_tolerance", c.order_tolerance);
  }
  if (!c.solver_failures.empty()) {
    json f = json::array();
    for (const auto& s : c.solver_failures) f.push_back(json{{"solver", s.solver}, {"message", s.message}});
    o["solver_failures"] = std::move(f);
  }
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, ClaimRecord& c) {
  require(j, "case", c.case_id);
  require(j, "claim", c.claim);
  std::string v;
  require(j, "verdict", v);
  c.verdict = parse_verdict(v);
  get(j, "source", c.source);
  get(j, "statement", c.statement);
  get(j, "truth", c.truth);
  get(j, "printed", c.printed);
  get(j, "computed", c.computed);
  get(j, "rel_diff", c.rel_diff);
  get(j, "observed_order", c.observed_order);
  get(j, "expected_order", c.expected_order);
  get(j, "expected_value", c.expected_value);
  get(j, "computed_value", c.computed_value);
  get(j, "bound", c.bound);
  std::string status;
  get(j, "status", status);
  c.status = parse_claim_status(status);
  std::string rule;
  get(j, "rule", rule);
  c.rule = parse_claim_rule(rule);
  get(j, "detail", c.detail);
  get(j, "ladder_parameter", c.ladder_parameter);
  if (j.contains("ladder")) require_array(j, "ladder", c.ladder);
  get(j, "quantity", c.quantity);
  get(j, "interval", c.interval);
  get(j, "scale", c.scale);
  get(j, "order_tolerance", c.order_tolerance);
  if (j.contains("solver_failures")) {
    const json& f = j.at("solver_failures");
    if (!f.is_array()) throw ResultsError("solver_failures must be an array");
    for (const json& e : f) {
      ClaimSolverFailure s;
      require(e, "solver", s.solver);
      require(e, "message", s.message);
      c.solver_failures.push_back(std::move(s));
    }
  }
}

void to_json(json& j, const Series& s) {
  for (double v : s.x) finite("x", v);
  for (double v : s.y) finite("y", v);
  json o = json{{"label", s.label}, {"points", s.points}, {"x", s.x}, {"y", s.y}};
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, Series& s) {
  get(j, "label", s.label);
  get(j, "points", s.points);
  require(j, "x", s.x);
  require(j, "y", s.y);
  if (s.x.size() != s.y.size())
    throw ResultsError("a series has " + std::to_string(s.x.size()) + " x and " + std::to_string(s.y.size()) +
                       " y values");
}

void to_json(json& j, const Figure& f) {
  json o = json{{"name", f.name}, {"title", f.title}, {"xlabel", f.xlabel}, {"ylabel", f.ylabel},
                {"logx", f.logx}, {"logy", f.logy},   {"series", f.series}};
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, Figure& f) {
  require(j, "name", f.name);
  get(j, "title", f.title);
  get(j, "xlabel", f.xlabel);
  get(j, "ylabel", f.ylabel);
  get(j, "logx", f.logx);
  get(j, "logy", f.logy);
  require_array(j, "series", f.series);
}

void to_json(json& j, const Table& t) {
  json o = json{{"name", t.name}, {"title", t.title}, {"header", t.header}, {"rows", t.rows}};
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, Table& t) {
  require(j, "name", t.name);
  get(j, "title", t.title);
  require(j, "header", t.header);
  require(j, "rows", t.rows);
}

void to_json(json& j, const CaseRecord& c) {
  json o = json{{"id", c.id},
                {"title", c.title},
                {"paper", c.paper},
                {"section", c.section},
                {"equations", c.equations},
                {"kind", c.kind},
                {"reference", c.reference}};
  put(o, "system", c.system);
  json p = json::object();
  for (const auto& [k, v] : c.parameters) p[k] = finite("parameters", v);
  o["parameters"] = p;
  o["figures"] = c.figures;
  o["tables"] = c.tables;
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, CaseRecord& c) {
  require(j, "id", c.id);
  get(j, "title", c.title);
  get(j, "paper", c.paper);
  get(j, "section", c.section);
  get(j, "equations", c.equations);
  require(j, "kind", c.kind);
  if (c.kind != "exact" && c.kind != "asymptotic" && c.kind != "invariant")
    throw ResultsError("case " + c.id + ": unknown kind '" + c.kind + "'");
  get(j, "reference", c.reference);
  get(j, "system", c.system);
  if (const auto it = j.find("parameters"); it != j.end()) {
    if (!it->is_object()) throw ResultsError("field 'parameters' must be an object of numbers");
    for (const auto& [k, v] : it->items()) c.parameters.emplace_back(k, as<double>(v, "parameters"));
  }
  if (j.contains("figures")) require_array(j, "figures", c.figures);
  if (j.contains("tables")) require_array(j, "tables", c.tables);
}

void to_json(json& j, const SolverRecord& s) {
  json o = json{{"id", s.id},
                {"kind", s.kind},
                {"order", s.order},
                {"order_kind", s.order_kind},
                {"stiff", s.stiff},
                {"family", s.family},
                {"description", s.description},
                {"origin", s.origin},
                {"peer", s.peer}};
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, SolverRecord& s) {
  require(j, "id", s.id);
  require(j, "kind", s.kind);
  if (s.kind != "fixed-step" && s.kind != "adaptive" && s.kind != "exact")
    throw ResultsError("solver " + s.id + ": unknown kind '" + s.kind + "'");
  get(j, "order", s.order);
  // Absent in results written before it was stored: an exact solver's is exact, an order of 0
  // was a variable order without a bound, any other a fixed one.
  s.order_kind = s.kind == "exact" ? "exact" : s.order == 0 ? "variable" : "fixed";
  get(j, "order_kind", s.order_kind);
  if (s.order_kind != "fixed" && s.order_kind != "variable" && s.order_kind != "exact")
    throw ResultsError("solver " + s.id + ": unknown order_kind '" + s.order_kind + "'");
  get(j, "stiff", s.stiff);
  get(j, "family", s.family);
  get(j, "description", s.description);
  // Absent in results written before it was stored: those held the built-in solvers only.
  get(j, "origin", s.origin);
  if (s.origin != "built-in" && s.origin != "third-party" && s.origin != "user")
    throw ResultsError("solver " + s.id + ": unknown origin '" + s.origin + "'");
  get(j, "peer", s.peer);
}

void to_json(json& j, const EquationRecord& e) {
  json o = json{
      {"paper", e.paper}, {"equation", e.equation}, {"section", e.section}, {"claims", e.claims}, {"cases", e.cases}};
  if (e.text) o["text"] = true;
  put(o, "reason", e.reason);
  put(o, "problem", e.problem);
  j = std::move(o);
}

void from_json(const json& j, EquationRecord& e) {
  require(j, "paper", e.paper);
  require(j, "equation", e.equation);
  require(j, "section", e.section);
  get(j, "text", e.text);
  require(j, "claims", e.claims);
  require(j, "cases", e.cases);
  get(j, "reason", e.reason);
  get(j, "problem", e.problem);
}

void to_json(json& j, const CrossReferenceRecord& r) {
  json o = json{{"paper", r.paper},     {"id", r.id},   {"section", r.section}, {"reference", r.reference},
                {"verdict", r.verdict}, {"use", r.use}, {"context", r.context}};
  put(o, "should_be", r.should_be);
  put(o, "problem", r.problem);
  j = std::move(o);
}

void from_json(const json& j, CrossReferenceRecord& r) {
  require(j, "paper", r.paper);
  require(j, "id", r.id);
  require(j, "section", r.section);
  require(j, "reference", r.reference);
  require(j, "verdict", r.verdict);
  require(j, "use", r.use);
  require(j, "context", r.context);
  get(j, "should_be", r.should_be);
  get(j, "problem", r.problem);
}

void to_json(json& j, const VerifyDocument& d) {
  json o = json{{"schema", kVerifySchema}, {"schema_version", kSchemaVersion}};
  put_environment(o, d.environment);
  o["solvers"] = d.solvers;
  o["cases"] = d.cases;
  o["checks"] = d.checks;
  o["claims"] = d.claims;
  if (!d.equations.empty()) o["equations"] = d.equations;
  if (!d.cross_references.empty()) o["cross_references"] = d.cross_references;
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, VerifyDocument& d) {
  check_schema(j, kVerifySchema);
  get_environment(j, d.environment);
  if (j.contains("solvers")) require_array(j, "solvers", d.solvers);
  if (j.contains("cases")) require_array(j, "cases", d.cases);
  require_array(j, "checks", d.checks);
  require_array(j, "claims", d.claims);
  if (j.contains("equations")) require_array(j, "equations", d.equations);
  if (j.contains("cross_references")) require_array(j, "cross_references", d.cross_references);
}

std::string verify_document_json(const VerifyDocument& d) { return json(d).dump(1) + '\n'; }

VerifyDocument parse_verify_document(std::string_view text, const std::string& name) {
  return parse_document<VerifyDocument>(text, name);
}

VerifyDocument read_verify_document(const std::string& path) {
  return parse_verify_document(read_results_file(path), path);
}

}  // namespace gyro
