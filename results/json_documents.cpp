// The JSON of the documents beside verify's: a run, a sweep and its shards, the benchmarks, a
// study and the rules' battery.
#include "gyrobench/results/json.hpp"

#include "json_fields.hpp"
#include "read_file.hpp"
#include "record_fields.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <type_traits>
#include <utility>

namespace gyro {

using namespace json_fields;

// The records' fields, once each (record_fields.hpp); the documents around them, with their
// schema headers, are written by hand below.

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

template <class Self, class V>
void fields(Self& s, V& v) requires std::is_same_v<std::remove_const_t<Self>, SweepSample> {
  v("index", s.index, R);
  v("group", s.group, S);
  v("inputs", s.inputs, A);
  v("outputs", s.outputs, A);
  v("counters", s.counters, A);
  v("failure", s.failure, S);
}

void to_json(json& j, const SweepSample& s) { write_fields(j, s); }
void from_json(const json& j, SweepSample& s) { read_fields(j, s); }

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

template <class Self, class V>
void fields(Self& g, V& v) requires std::is_same_v<std::remove_const_t<Self>, SweepGroup> {
  v("group", g.group, R);
  v("inputs", g.inputs, A);
  v("samples", g.samples, R);
  v("failed", g.failed, R);
  v.group(g.failed > 0, [&] {
    v("first_failed", g.first_failed, A);
    v("first_failure", g.first_failure, A);
  });
  v("outputs", g.outputs, R);
  v("work", g.work, A);
}

void to_json(json& j, const SweepGroup& g) { write_fields(j, g); }
void from_json(const json& j, SweepGroup& g) { read_fields(j, g); }

template <class Self, class V>
void fields(Self& b, V& v) requires std::is_same_v<std::remove_const_t<Self>, SweepBlock> {
  v("block", b.block, R);
  v("first", b.first, R);
  v("count", b.count, R);
  v("samples_begin", b.samples_begin, R);
  v("samples_end", b.samples_end, R);
  v("samples_digest", b.samples_digest, R);
  v("sweep", b.sweep, R);
  v("digest", b.digest, R);
  v("groups", b.groups, R);
}

void to_json(json& j, const SweepBlock& b) { write_fields(j, b); }
void from_json(const json& j, SweepBlock& b) { read_fields(j, b); }

template <class Self, class V>
void fields(Self& d, V& v) requires std::is_same_v<std::remove_const_t<Self>, SweepDocument> {
  v.schema(kSweepSchema);
  v("sweep", d.sweep, R);
  v("case", d.case_id, S);
  v("solver", d.solver, S);
  v("samples", d.samples, R);
  v("summary", d.summary, A);
  v("groups", d.groups, R);
}

void to_json(json& j, const SweepDocument& d) { write_fields(j, d); }
void from_json(const json& j, SweepDocument& d) { read_fields(j, d); }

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

template <class Self, class V>
void fields(Self& r, V& v) requires std::is_same_v<std::remove_const_t<Self>, BenchRow> {
  v("case", r.case_id, R);
  v("solver", r.solver, R);
  v("rung", r.rung, R);
  v("parameter", r.parameter, R);
  v("rel_error", r.rel_error, R);
  v("counters", r.counters, R);
  v("cpu_time_us", r.cpu_time_us, R);
  v("cv", r.cv, A);
  v("repetitions", r.repetitions, A);
}

void to_json(json& j, const BenchRow& r) { write_fields(j, r); }
void from_json(const json& j, BenchRow& r) { read_fields(j, r); }

template <class Self, class V>
void fields(Self& r, V& v) requires std::is_same_v<std::remove_const_t<Self>, LimitRow> {
  v("name", r.name, R);
  v("cpu_time_us", r.cpu_time_us, R);
  v("limit_us", r.limit_us, R);
  v("ratio_to_limit", r.ratio, R);
}

void to_json(json& j, const LimitRow& r) { write_fields(j, r); }
void from_json(const json& j, LimitRow& r) { read_fields(j, r); }

template <class Self, class V>
void fields(Self& d, V& v) requires std::is_same_v<std::remove_const_t<Self>, BenchDocument> {
  v.schema(kBenchSchema);
  v("source", d.source, A);
  v.strings("context", d.context, A);
  v("rows", d.rows, R);
  v("limits", d.limits, A);
}

void to_json(json& j, const BenchDocument& d) { write_fields(j, d); }
void from_json(const json& j, BenchDocument& d) { read_fields(j, d); }

std::string bench_document_json(const BenchDocument& d) { return json(d).dump(1) + '\n'; }
BenchDocument parse_bench_document(std::string_view text, const std::string& name) {
  return parse_document<BenchDocument>(text, name);
}

template <class Self, class V>
void fields(Self& d, V& v) requires std::is_same_v<std::remove_const_t<Self>, StudyDocument> {
  v.schema(kStudySchema);
  v.strings("environment", d.environment, S);
  v("case", d.c, R);
  v("summary", d.summary, A);
  v("notes", d.notes, A);
  v("targets", d.targets, A);
  v("rows", d.rows, R);
}

void to_json(json& j, const StudyDocument& d) { write_fields(j, d); }
void from_json(const json& j, StudyDocument& d) { read_fields(j, d); }

std::string study_document_json(const StudyDocument& d) { return json(d).dump(1) + '\n'; }
StudyDocument parse_study_document(std::string_view text, const std::string& name) {
  return parse_document<StudyDocument>(text, name);
}

template <class Self, class V>
void fields(Self& r, V& v) requires std::is_same_v<std::remove_const_t<Self>, BatteryRow> {
  v("solver", r.solver, R);
  v("role", r.role, R);
  // "finding": an integrator the rules flag whose cause is not yet known, judged by neither role.
  v.on_read(r, [](auto& row) {
    if (row.role != "honest" && row.role != "wrong" && row.role != "finding")
      throw ResultsError("battery row " + row.solver + ": unknown role '" + row.role + "'");
  });
  v("what", r.what, A);
  v("case", r.case_id, R);
  v("check", r.check, R);
  v("expected", r.expected, R);
  v.on_read(r, [](auto& row) {
    if (row.expected != "pass" && row.expected != "fail" && row.expected != "any")
      throw ResultsError("battery row " + row.solver + ": unknown expectation '" + row.expected + "'");
  });
  v("reason", r.reason, A);
  v.enumerated("got", r.got, verdict_id, parse_verdict, R);
  v("detail", r.detail, A);
  v("correct", r.correct, R);
}

void to_json(json& j, const BatteryRow& r) {
  if (r.got == Verdict::not_judged)
    throw InternalError("the battery's row " + r.solver + " / " + r.case_id + " / " + r.check + " was never judged");
  write_fields(j, r);
}
void from_json(const json& j, BatteryRow& r) { read_fields(j, r); }

template <class Self, class V>
void fields(Self& d, V& v) requires std::is_same_v<std::remove_const_t<Self>, BatteryDocument> {
  v.schema(kBatterySchema);
  v.strings("environment", d.environment, S);
  v("rows", d.rows, R);
}

void to_json(json& j, const BatteryDocument& d) { write_fields(j, d); }
void from_json(const json& j, BatteryDocument& d) { read_fields(j, d); }

std::string battery_document_json(const BatteryDocument& d) { return json(d).dump(1) + '\n'; }
BatteryDocument parse_battery_document(std::string_view text, const std::string& name) {
  return parse_document<BatteryDocument>(text, name);
}
BatteryDocument read_battery_document(const std::string& path) {
  return parse_battery_document(read_results_file(path), path);
}

}  // namespace gyro
