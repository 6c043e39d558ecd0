// The JSON of the documents beside verify's: a run, a sweep and its shards, the benchmarks, a
// study and the rules' battery.
#include "gyrobench/results/json.hpp"

#include "json_fields.hpp"
#include "read_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <utility>

namespace gyro {

using namespace json_fields;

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

void to_json(json& j, const LimitRow& r) {
  json o = json{{"name", r.name}};
  put(o, "cpu_time_us", r.cpu_time_us);
  put(o, "limit_us", r.limit_us);
  put(o, "ratio_to_limit", r.ratio);
  j = std::move(o);
}

void from_json(const json& j, LimitRow& r) {
  require(j, "name", r.name);
  require(j, "cpu_time_us", r.cpu_time_us);
  require(j, "limit_us", r.limit_us);
  require(j, "ratio_to_limit", r.ratio);
}

void to_json(json& j, const BenchDocument& d) {
  json o = json{{"schema", kBenchSchema}, {"schema_version", kSchemaVersion}, {"source", d.source}};
  json ctx = json::object();
  for (const auto& [k, v] : d.context) ctx[k] = v;
  o["context"] = std::move(ctx);
  o["rows"] = d.rows;
  o["limits"] = d.limits;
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
  if (j.contains("limits")) require_array(j, "limits", d.limits);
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
  if (r.got == Verdict::not_judged)
    throw InternalError("the battery's row " + r.solver + " / " + r.case_id + " / " + r.check + " was never judged");
  json o = json{{"solver", r.solver}, {"role", r.role},         {"what", r.what},     {"case", r.case_id},
                {"check", r.check},   {"expected", r.expected}, {"reason", r.reason}, {"got", verdict_id(r.got)},
                {"detail", r.detail}, {"correct", r.correct}};
  j = std::move(o);
}

void from_json(const json& j, BatteryRow& r) {
  require(j, "solver", r.solver);
  require(j, "role", r.role);
  // "finding": an integrator the rules flag whose cause is not yet known, judged by neither role.
  if (r.role != "honest" && r.role != "wrong" && r.role != "finding")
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

}  // namespace gyro
