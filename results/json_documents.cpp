// The JSON of the documents beside verify's: a run, a sweep and its shards, the benchmarks, a
// study and the rules' battery.
#include "gyrobench/results/json.hpp"

#include "json_fields.hpp"
#include "read_file.hpp"
#include "record_fields.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace gyro {

using namespace json_fields;

// The records' fields and the documents', once each (record_fields.hpp).

template <class Self, class V>
void fields(Self& d, V& v) requires std::is_same_v<std::remove_const_t<Self>, RunDocument> {
  v.schema(kRunSchema);
  v("case", d.case_id, R);
  v("solver", d.solver, R);
  v("form", d.form, A);
  v("parameters", d.parameters, A);
  v.object("options", A, [&](auto& o) {
    o("rtol", d.rtol, A);
    o("atol", d.atol, A);
    o("dt", d.dt, A);
  });
  v("state_names", d.state_names, R);
  v("times", d.times, R);
  v("states", d.states, R);
  v.on_read(d, [](auto& doc) {
    if (doc.states.size() != doc.times.size()) throw ResultsError("states and times differ in length");
  });
  v("reference", d.reference, N);
  v("errors", d.errors, N);
  v("counters", d.counters, A);
}

void to_json(json& j, const RunDocument& d) { write_fields(j, d); }
void from_json(const json& j, RunDocument& d) { read_fields(j, d); }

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

// The extremes where there are values, with upper bounds of three quantiles for a reader (computed
// from the histogram, not read back); the histogram as [bin, count] pairs.
template <class Self, class V>
void fields(Self& s, V& v) requires std::is_same_v<std::remove_const_t<Self>, SweepStat> {
  v("name", s.name, R);
  v("count", s.count, R);
  v.when(s.count > 0, [&] {
    v("min", s.min, R);
    v("argmin", s.argmin, R);
    v("max", s.max, R);
    v("argmax", s.argmax, R);
    v.computed("p50_at_most", [&] { return sweep_quantile_bound(s, 0.5); });
    v.computed("p90_at_most", [&] { return sweep_quantile_bound(s, 0.9); });
    v.computed("p99_at_most", [&] { return sweep_quantile_bound(s, 0.99); });
  });
  v("non_positive", s.non_positive, A);
  v("log10_bins_50", s.histogram, A);
}

void to_json(json& j, const SweepStat& s) { write_fields(j, s); }
void from_json(const json& j, SweepStat& s) { read_fields(j, s); }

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

std::string sweep_group_element(const SweepGroup& g) {
  // As dump(1) writes an element of the document's "groups": two spaces in, its lines two more.
  const std::string one = json(g).dump(1);
  std::string out = "  ";
  out.reserve(one.size() + one.size() / 8);
  for (char c : one) {
    out += c;
    if (c == '\n') out += "  ";  // a line break in the text is always dump's: strings escape theirs
  }
  return out;
}

std::string sweep_document_json(const SweepDocument& d, const std::vector<std::string>& group_elements) {
  if (group_elements.size() != d.groups.size())
    throw std::logic_error("sweep_document_json: one element a group is needed");
  if (d.groups.empty()) return sweep_document_json(d);
  SweepDocument head;  // the document without its groups (not a copy of them)
  head.sweep = d.sweep;
  head.case_id = d.case_id;
  head.solver = d.solver;
  head.samples = d.samples;
  head.summary = d.summary;
  const std::string text = json(head).dump(1);
  const std::string empty = "\n \"groups\": []";
  const std::size_t at = text.rfind(empty);
  if (at == std::string::npos) throw std::logic_error("sweep_document_json: no groups array");
  // Built once at its final size: a megabyte string grown by doubling is copied and faulted in
  // again at every step.
  std::size_t size = text.size() + 32;
  for (const std::string& e : group_elements) size += e.size() + 2;
  std::string out;
  out.reserve(size);
  out.append(text, 0, at);
  out += "\n \"groups\": [\n";
  for (std::size_t i = 0; i < group_elements.size(); ++i) {
    out += group_elements[i];
    out += i + 1 < group_elements.size() ? ",\n" : "\n ]";
  }
  out.append(text, at + empty.size());
  out += '\n';
  return out;
}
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
  v("repetitions", r.repetitions, A);
  v("ratio_min", r.ratio_min, S);
  v("ratio_max", r.ratio_max, S);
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
