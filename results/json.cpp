#include "gyrobench/results/json.hpp"

#include "read_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

namespace gyro {

// ordered_json: fields in the order written (schema first; case and solver before the numbers).
using json = nlohmann::ordered_json;

namespace {

double finite(const char* key, double v) {
  if (!std::isfinite(v)) throw std::logic_error(std::string("results: non-finite value for '") + key + "'");
  return v;
}

void put(json& j, const char* key, double v) { j[key] = finite(key, v); }
void put(json& j, const char* key, const std::optional<double>& v) {
  if (v) j[key] = finite(key, *v);
}
void put(json& j, const char* key, const std::string& s) {
  if (!s.empty()) j[key] = s;
}

}  // namespace

// nlohmann's message without its tag ("[json.exception.parse_error.101] ").
std::string untagged(const std::exception& e) {
  std::string what = e.what();
  if (what.rfind("[json.exception.", 0) == 0)
    if (const auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
  return what;
}

namespace {

// The value of a field as T, or a ResultsError that names the field ("field 'verdict': type must
// be string, but is number": nlohmann's message without its tag).
template <class T>
T as(const json& v, const char* key) {
  try {
    return v.template get<T>();
  } catch (const ResultsError& e) {
    throw ResultsError(std::string("field '") + key + "': " + e.what());
  } catch (const json::exception& e) {
    throw ResultsError(std::string("field '") + key + "': " + untagged(e));
  }
}

// Readers: a missing optional field is "not measured"; a present field must have its type.
template <class T>
void get(const json& j, const char* key, T& out) {
  const auto it = j.find(key);
  if (it != j.end()) out = as<T>(*it, key);
}
void get(const json& j, const char* key, std::optional<double>& out) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return;
  if (!it->is_number()) throw ResultsError(std::string("field '") + key + "' must be a number");
  out = it->get<double>();
}
template <class T>
void require(const json& j, const char* key, T& out) {
  const auto it = j.find(key);
  if (it == j.end()) throw ResultsError(std::string("missing field '") + key + "'");
  out = as<T>(*it, key);
}
// An array of records, each error prefixed with its place: "checks[3]: missing field 'case'".
template <class T>
void require_array(const json& j, const char* key, std::vector<T>& out) {
  const auto it = j.find(key);
  if (it == j.end()) throw ResultsError(std::string("missing field '") + key + "'");
  if (!it->is_array()) throw ResultsError(std::string("field '") + key + "' must be an array");
  out.clear();
  for (std::size_t i = 0; i < it->size(); ++i) {
    const auto& e = (*it)[i];
    if (!e.is_object()) throw ResultsError(std::string(key) + "[" + std::to_string(i) + "]: not an object");
    try {
      out.push_back(e.template get<T>());
    } catch (const ResultsError& err) {
      throw ResultsError(std::string(key) + "[" + std::to_string(i) + "]: " + err.what());
    }
  }
}

}  // namespace

namespace {

// The environment a document was made in: an object of strings, absent when empty.
void put_environment(json& o, const std::vector<std::pair<std::string, std::string>>& env) {
  if (env.empty()) return;
  json e = json::object();
  for (const auto& [k, v] : env) e[k] = v;
  o["environment"] = e;
}
void get_environment(const json& j, std::vector<std::pair<std::string, std::string>>& env) {
  const auto it = j.find("environment");
  if (it == j.end()) return;
  if (!it->is_object()) throw ResultsError("field 'environment' must be an object of strings");
  for (const auto& [k, v] : it->items()) env.emplace_back(k, as<std::string>(v, "environment"));
}

json named_values(const std::vector<std::pair<std::string, double>>& v, const char* what) {
  json o = json::object();
  for (const auto& [k, x] : v) o[k] = finite(what, x);
  return o;
}

void get_named_values(const json& j, const char* key, std::vector<std::pair<std::string, double>>& out) {
  const auto it = j.find(key);
  if (it == j.end()) return;
  if (!it->is_object()) throw ResultsError(std::string("field '") + key + "' must be an object of numbers");
  for (const auto& [k, v] : it->items()) out.emplace_back(k, as<double>(v, key));
}

void check_schema(const json& j, const char* want) {
  if (!j.is_object()) throw ResultsError("not a JSON object");
  std::string schema;
  get(j, "schema", schema);
  if (schema != want) throw ResultsError("schema '" + schema + "', not '" + want + "'");
  int version = 0;
  require(j, "schema_version", version);
  if (version != kSchemaVersion)
    throw ResultsError("schema_version " + std::to_string(version) + "; this gyrobench reads version " +
                       std::to_string(kSchemaVersion));
}

template <class Doc>
Doc parse_document(std::string_view text, const std::string& name) {
  try {
    return json::parse(text.begin(), text.end()).get<Doc>();
  } catch (const ResultsError& e) {
    throw ResultsError(name + ": " + e.what());
  } catch (const json::exception& e) {
    throw ResultsError(name + ": " + untagged(e));  // nlohmann's messages are one line
  }
}

}  // namespace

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

std::string_view verdict_name(Verdict v) {
  switch (v) {
    case Verdict::pass:
      return "pass";
    case Verdict::fail:
      return "FAIL";
    case Verdict::not_applicable:
      return "not applicable";
    case Verdict::finding:
      return "finding";
  }
  return "?";
}

std::string_view verdict_id(Verdict v) {
  switch (v) {
    case Verdict::pass:
      return "pass";
    case Verdict::fail:
      return "fail";
    case Verdict::not_applicable:
      return "not_applicable";
    case Verdict::finding:
      return "finding";
  }
  return "?";
}

std::string_view claim_status_name(ClaimStatus s) {
  switch (s) {
    case ClaimStatus::none:
      return "";
    case ClaimStatus::confirmed:
      return "confirmed";
    case ClaimStatus::approximation:
      return "approximation";
    case ClaimStatus::deviates:
      return "deviates";
    case ClaimStatus::erratum:
      return "erratum";
    case ClaimStatus::not_measured:
      return "not measured";
  }
  return "";
}

ClaimStatus parse_claim_status(std::string_view name) {
  for (ClaimStatus s : {ClaimStatus::none, ClaimStatus::confirmed, ClaimStatus::approximation, ClaimStatus::deviates,
                        ClaimStatus::erratum, ClaimStatus::not_measured})
    if (name == claim_status_name(s)) return s;
  throw ResultsError("unknown claim status '" + std::string(name) + "'");
}

Verdict parse_verdict(std::string_view id) {
  for (Verdict v : {Verdict::pass, Verdict::fail, Verdict::not_applicable, Verdict::finding})
    if (verdict_id(v) == id) return v;
  throw ResultsError("unknown verdict '" + std::string(id) + "'");
}

std::string_view bound_kind_id(BoundKind k) {
  switch (k) {
    case BoundKind::none:
      return "none";
    case BoundKind::at_most:
      return "at_most";
    case BoundKind::at_least:
      return "at_least";
    case BoundKind::within:
      return "within";
  }
  return "?";
}

BoundKind parse_bound_kind(std::string_view id) {
  for (BoundKind k : {BoundKind::none, BoundKind::at_most, BoundKind::at_least, BoundKind::within})
    if (bound_kind_id(k) == id) return k;
  throw ResultsError("unknown bound kind '" + std::string(id) + "'");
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
  put(o, "detail", c.detail);
  if (!c.ladder.empty()) {
    o["ladder_parameter"] = c.ladder_parameter;
    o["ladder"] = c.ladder;
    put(o, "quantity", c.quantity);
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
  get(j, "detail", c.detail);
  get(j, "ladder_parameter", c.ladder_parameter);
  if (j.contains("ladder")) require_array(j, "ladder", c.ladder);
  get(j, "quantity", c.quantity);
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
                {"description", s.description}};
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
}

void to_json(json& j, const VerifyDocument& d) {
  json o = json{{"schema", kVerifySchema}, {"schema_version", kSchemaVersion}};
  put_environment(o, d.environment);
  o["solvers"] = d.solvers;
  o["cases"] = d.cases;
  o["checks"] = d.checks;
  o["claims"] = d.claims;
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, VerifyDocument& d) {
  check_schema(j, kVerifySchema);
  get_environment(j, d.environment);
  if (j.contains("solvers")) require_array(j, "solvers", d.solvers);
  if (j.contains("cases")) require_array(j, "cases", d.cases);
  require_array(j, "checks", d.checks);
  require_array(j, "claims", d.claims);
}

void to_json(json& j, const RunDocument& d) {
  json o = json{{"schema", kRunSchema}, {"schema_version", kSchemaVersion},
                {"case", d.case_id},    {"solver", d.solver},
                {"form", d.form},       {"parameters", named_values(d.parameters, "parameters")}};
  o["options"] = json{{"rtol", finite("rtol", d.rtol)}, {"atol", finite("atol", d.atol)}, {"dt", finite("dt", d.dt)}};
  o["state_names"] = d.state_names;
  for (double t : d.times) finite("times", t);
  o["times"] = d.times;
  for (const auto& x : d.states)
    for (double v : x) finite("states", v);
  o["states"] = d.states;
  if (d.reference) {
    for (const auto& x : *d.reference)
      for (double v : x) finite("reference", v);
    o["reference"] = *d.reference;
  } else {
    o["reference"] = nullptr;
  }
  if (d.errors)
    o["errors"] = *d.errors;
  else
    o["errors"] = nullptr;
  o["counters"] = d.counters;
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, RunDocument& d) {
  check_schema(j, kRunSchema);
  require(j, "case", d.case_id);
  require(j, "solver", d.solver);
  get(j, "form", d.form);
  get_named_values(j, "parameters", d.parameters);
  if (const auto it = j.find("options"); it != j.end()) {
    get(*it, "rtol", d.rtol);
    get(*it, "atol", d.atol);
    get(*it, "dt", d.dt);
  }
  require(j, "state_names", d.state_names);
  require(j, "times", d.times);
  require(j, "states", d.states);
  if (d.states.size() != d.times.size()) throw ResultsError("states and times differ in length");
  if (const auto it = j.find("reference"); it != j.end() && !it->is_null())
    d.reference = as<std::vector<std::vector<double>>>(*it, "reference");
  if (const auto it = j.find("errors"); it != j.end() && !it->is_null()) d.errors = as<ErrorMetrics>(*it, "errors");
  get(j, "counters", d.counters);
}

std::string run_document_json(const RunDocument& d) { return json(d).dump(1) + '\n'; }
RunDocument parse_run_document(std::string_view text, const std::string& name) {
  return parse_document<RunDocument>(text, name);
}

void to_json(json& j, const SweepSample& s) {
  json o = json{{"index", s.index}};
  if (s.group != 0) o["group"] = s.group;
  o["inputs"] = named_values(s.inputs, "inputs");
  o["outputs"] = named_values(s.outputs, "outputs");
  o["counters"] = s.counters;
  put(o, "failure", s.failure);
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, SweepSample& s) {
  require(j, "index", s.index);
  get(j, "group", s.group);
  get_named_values(j, "inputs", s.inputs);
  get_named_values(j, "outputs", s.outputs);
  get(j, "counters", s.counters);
  get(j, "failure", s.failure);
}

double sweep_quantile_bound(const SweepStat& s, double q) {
  if (s.count <= 0) return 0;
  // The rank of the q-quantile among the count values (1-based, the nearest-rank definition).
  const long rank = std::max(1L, static_cast<long>(std::ceil(q * static_cast<double>(s.count))));
  long seen = s.non_positive;
  if (seen >= rank) return std::min(0.0, s.max);
  for (const auto& [bin, n] : s.histogram) {
    seen += n;
    if (seen >= rank) return std::min(std::pow(10.0, (bin + 1) / 50.0), s.max);
  }
  return s.max;
}

void to_json(json& j, const SweepStat& s) {
  json o = json{{"name", s.name}, {"count", s.count}};
  if (s.count > 0) {
    put(o, "min", s.min);
    o["argmin"] = s.argmin;
    put(o, "max", s.max);
    o["argmax"] = s.argmax;
    put(o, "p50_at_most", sweep_quantile_bound(s, 0.5));
    put(o, "p90_at_most", sweep_quantile_bound(s, 0.9));
    put(o, "p99_at_most", sweep_quantile_bound(s, 0.99));
  }
  o["non_positive"] = s.non_positive;
  json h = json::array();
  for (const auto& [bin, n] : s.histogram) h.push_back(json::array({bin, n}));
  o["log10_bins_50"] = std::move(h);
  j = std::move(o);
}

void from_json(const json& j, SweepStat& s) {
  require(j, "name", s.name);
  require(j, "count", s.count);
  if (s.count > 0) {
    require(j, "min", s.min);
    require(j, "argmin", s.argmin);
    require(j, "max", s.max);
    require(j, "argmax", s.argmax);
  }
  get(j, "non_positive", s.non_positive);
  s.histogram.clear();
  std::vector<std::pair<int, long>> h;
  get(j, "log10_bins_50", h);
  for (const auto& [bin, n] : h) s.histogram[bin] += n;
}

void to_json(json& j, const SweepGroup& g) {
  json o = json{{"group", g.group}};
  o["inputs"] = named_values(g.inputs, "inputs");
  o["samples"] = g.samples;
  o["failed"] = g.failed;
  if (g.failed > 0) {
    o["first_failed"] = g.first_failed;
    o["first_failure"] = g.first_failure;
  }
  o["outputs"] = g.outputs;
  o["work"] = g.work;
  j = std::move(o);
}

void from_json(const json& j, SweepGroup& g) {
  require(j, "group", g.group);
  get_named_values(j, "inputs", g.inputs);
  require(j, "samples", g.samples);
  require(j, "failed", g.failed);
  get(j, "first_failed", g.first_failed);
  get(j, "first_failure", g.first_failure);
  require_array(j, "outputs", g.outputs);
  get(j, "work", g.work);
}

void to_json(json& j, const SweepBlock& b) {
  j = json{{"block", b.block},
           {"first", b.first},
           {"count", b.count},
           {"samples_begin", b.samples_begin},
           {"samples_end", b.samples_end},
           {"samples_digest", b.samples_digest},
           {"sweep", b.sweep},
           {"digest", b.digest},
           {"groups", b.groups}};
}

void from_json(const json& j, SweepBlock& b) {
  require(j, "block", b.block);
  require(j, "first", b.first);
  require(j, "count", b.count);
  require(j, "samples_begin", b.samples_begin);
  require(j, "samples_end", b.samples_end);
  require(j, "samples_digest", b.samples_digest);
  require(j, "sweep", b.sweep);
  require(j, "digest", b.digest);
  require_array(j, "groups", b.groups);
}

void to_json(json& j, const SweepDocument& d) {
  json o = json{{"schema", kSweepSchema}, {"schema_version", kSchemaVersion}, {"sweep", d.sweep}};
  put(o, "case", d.case_id);
  put(o, "solver", d.solver);
  o["samples"] = d.samples;
  o["summary"] = named_values(d.summary, "summary");
  o["groups"] = d.groups;
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, SweepDocument& d) {
  check_schema(j, kSweepSchema);
  require(j, "sweep", d.sweep);
  get(j, "case", d.case_id);
  get(j, "solver", d.solver);
  require(j, "samples", d.samples);
  get_named_values(j, "summary", d.summary);
  require_array(j, "groups", d.groups);
}

std::string sweep_document_json(const SweepDocument& d) { return json(d).dump(1) + '\n'; }
SweepDocument parse_sweep_document(std::string_view text, const std::string& name) {
  return parse_document<SweepDocument>(text, name);
}
SweepDocument read_sweep_document(const std::string& path) {
  return parse_sweep_document(read_results_file(path), path);
}

std::string sweep_sample_line(const SweepSample& s) { return json(s).dump(); }
SweepSample parse_sweep_sample_line(std::string_view line, const std::string& where) {
  return parse_document<SweepSample>(line, where);
}
std::string sweep_block_line(const SweepBlock& b) { return json(b).dump(); }
SweepBlock parse_sweep_block_line(std::string_view line, const std::string& where) {
  return parse_document<SweepBlock>(line, where);
}

void to_json(json& j, const BenchRow& r) {
  json o = json{{"case", r.case_id}, {"solver", r.solver}, {"rung", r.rung}};
  put(o, "parameter", r.parameter);
  put(o, "rel_error", r.rel_error);
  o["counters"] = r.counters;
  put(o, "cpu_time_us", r.cpu_time_us);
  put(o, "cv", r.cv);
  o["repetitions"] = r.repetitions;
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, BenchRow& r) {
  require(j, "case", r.case_id);
  require(j, "solver", r.solver);
  require(j, "rung", r.rung);
  require(j, "parameter", r.parameter);
  require(j, "rel_error", r.rel_error);
  require(j, "counters", r.counters);
  require(j, "cpu_time_us", r.cpu_time_us);
  get(j, "cv", r.cv);
  get(j, "repetitions", r.repetitions);
}

void to_json(json& j, const BenchDocument& d) {
  json o = json{{"schema", kBenchSchema}, {"schema_version", kSchemaVersion}, {"source", d.source}};
  json ctx = json::object();
  for (const auto& [k, v] : d.context) ctx[k] = v;
  o["context"] = std::move(ctx);
  o["rows"] = d.rows;
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, BenchDocument& d) {
  check_schema(j, kBenchSchema);
  get(j, "source", d.source);
  if (const auto it = j.find("context"); it != j.end()) {
    if (!it->is_object()) throw ResultsError("field 'context' must be an object of strings");
    for (const auto& [k, v] : it->items()) d.context.emplace_back(k, as<std::string>(v, "context"));
  }
  require_array(j, "rows", d.rows);
}

std::string bench_document_json(const BenchDocument& d) { return json(d).dump(1) + '\n'; }
BenchDocument parse_bench_document(std::string_view text, const std::string& name) {
  return parse_document<BenchDocument>(text, name);
}

void to_json(json& j, const StudyDocument& d) {
  json o = json{{"schema", kStudySchema}, {"schema_version", kSchemaVersion}};
  put_environment(o, d.environment);
  o["case"] = d.c;
  o["summary"] = named_values(d.summary, "summary");
  o["notes"] = d.notes;
  json t = json::array();
  for (double x : d.targets) t.push_back(finite("targets", x));
  o["targets"] = t;
  o["rows"] = d.rows;
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, StudyDocument& d) {
  check_schema(j, kStudySchema);
  get_environment(j, d.environment);
  require(j, "case", d.c);
  get_named_values(j, "summary", d.summary);
  get(j, "notes", d.notes);
  get(j, "targets", d.targets);
  require_array(j, "rows", d.rows);
}

std::string study_document_json(const StudyDocument& d) { return json(d).dump(1) + '\n'; }
StudyDocument parse_study_document(std::string_view text, const std::string& name) {
  return parse_document<StudyDocument>(text, name);
}

void to_json(json& j, const BatteryRow& r) {
  json o = json{{"solver", r.solver}, {"role", r.role},         {"what", r.what},     {"case", r.case_id},
                {"check", r.check},   {"expected", r.expected}, {"reason", r.reason}, {"got", verdict_id(r.got)},
                {"detail", r.detail}, {"correct", r.correct}};
  j = std::move(o);
}

void from_json(const json& j, BatteryRow& r) {
  require(j, "solver", r.solver);
  require(j, "role", r.role);
  if (r.role != "honest" && r.role != "wrong")
    throw ResultsError("battery row " + r.solver + ": unknown role '" + r.role + "'");
  get(j, "what", r.what);
  require(j, "case", r.case_id);
  require(j, "check", r.check);
  require(j, "expected", r.expected);
  if (r.expected != "pass" && r.expected != "fail" && r.expected != "any")
    throw ResultsError("battery row " + r.solver + ": unknown expectation '" + r.expected + "'");
  get(j, "reason", r.reason);
  std::string v;
  require(j, "got", v);
  r.got = parse_verdict(v);
  get(j, "detail", r.detail);
  require(j, "correct", r.correct);
}

void to_json(json& j, const BatteryDocument& d) {
  json o = json{{"schema", kBatterySchema}, {"schema_version", kSchemaVersion}};
  put_environment(o, d.environment);
  o["rows"] = d.rows;
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, BatteryDocument& d) {
  check_schema(j, kBatterySchema);
  get_environment(j, d.environment);
  require_array(j, "rows", d.rows);
}

std::string battery_document_json(const BatteryDocument& d) { return json(d).dump(1) + '\n'; }
BatteryDocument parse_battery_document(std::string_view text, const std::string& name) {
  return parse_document<BatteryDocument>(text, name);
}
BatteryDocument read_battery_document(const std::string& path) {
  return parse_battery_document(read_results_file(path), path);
}

std::string verify_document_json(const VerifyDocument& d) { return json(d).dump(1) + '\n'; }

VerifyDocument parse_verify_document(std::string_view text, const std::string& name) {
  return parse_document<VerifyDocument>(text, name);
}

VerifyDocument read_verify_document(const std::string& path) {
  return parse_verify_document(read_results_file(path), path);
}

}  // namespace gyro
