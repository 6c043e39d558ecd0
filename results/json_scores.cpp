// The JSON of a scores document: integrators from outside gyrobench under its rules.
#include "gyrobench/results/json.hpp"

#include "json_fields.hpp"
#include "read_file.hpp"

#include <nlohmann/json.hpp>

#include <set>

namespace gyro {

using namespace json_fields;

void to_json(json& j, const ScoresDocument& d) {
  json o = json{{"schema", kScoresSchema}, {"schema_version", kSchemaVersion}};
  put_environment(o, d.environment);
  o["solvers"] = d.solvers;
  o["checks"] = d.checks;
  o["work"] = d.work;
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

void from_json(const json& j, ScoresDocument& d) {
  check_schema(j, kScoresSchema);
  get_environment(j, d.environment);
  require_array(j, "solvers", d.solvers);
  require_array(j, "checks", d.checks);
  require_array(j, "work", d.work);
  // Every row names a solver the document describes: the report shows each with its family.
  std::set<std::string> ids;
  for (const auto& s : d.solvers)
    if (!ids.insert(s.id).second) throw ResultsError("solver " + s.id + " is described twice");
  for (const auto& r : d.checks)
    if (!ids.count(r.solver))
      throw ResultsError("a check of solver " + r.solver + ", which the document does not describe");
  for (const auto& r : d.work)
    if (!ids.count(r.solver))
      throw ResultsError("work of solver " + r.solver + ", which the document does not describe");
}

std::string scores_document_json(const ScoresDocument& d) { return json(d).dump(1) + '\n'; }
ScoresDocument parse_scores_document(std::string_view text, const std::string& name) {
  return parse_document<ScoresDocument>(text, name);
}
ScoresDocument read_scores_document(const std::string& path) {
  return parse_scores_document(read_results_file(path), path);
}

}  // namespace gyro
