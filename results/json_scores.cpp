// The JSON of a scores document: integrators from outside gyrobench under its rules.
#include "gyrobench/results/json.hpp"

#include "json_fields.hpp"
#include "read_file.hpp"
#include "record_fields.hpp"

#include <nlohmann/json.hpp>

#include <set>
#include <type_traits>

namespace gyro {

using namespace json_fields;

template <class Self, class V>
void fields(Self& d, V& v) requires std::is_same_v<std::remove_const_t<Self>, ScoresDocument> {
  v.schema(kScoresSchema);
  v.strings("environment", d.environment, S);
  v("solvers", d.solvers, R);
  v("checks", d.checks, R);
  v("work", d.work, R);
  // Every row names a solver the document describes: the report shows each with its family.
  v.on_read(d, [](auto& doc) {
    std::set<std::string> ids;
    for (const auto& s : doc.solvers)
      if (!ids.insert(s.id).second) throw ResultsError("solver " + s.id + " is described twice");
    for (const auto& r : doc.checks)
      if (!ids.count(r.solver))
        throw ResultsError("a check of solver " + r.solver + ", which the document does not describe");
    for (const auto& r : doc.work)
      if (!ids.count(r.solver))
        throw ResultsError("work of solver " + r.solver + ", which the document does not describe");
  });
}

void to_json(json& j, const ScoresDocument& d) { write_fields(j, d); }
void from_json(const json& j, ScoresDocument& d) { read_fields(j, d); }

std::string scores_document_json(const ScoresDocument& d) { return json(d).dump(1) + '\n'; }
ScoresDocument parse_scores_document(std::string_view text, const std::string& name) {
  return parse_document<ScoresDocument>(text, name);
}
ScoresDocument read_scores_document(const std::string& path) {
  return parse_scores_document(read_results_file(path), path);
}

}  // namespace gyro
