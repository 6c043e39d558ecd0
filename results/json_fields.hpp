// What the results' JSON readers and writers share (private to the results layer): a value
// checked finite before it is written, optional fields left out when empty, readers whose errors
// name the field ("field 'verdict': type must be string"), the environment, the schema check and
// the parse of a whole document with the file's name in its one-line message.
#pragma once

#include "gyrobench/results/json.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gyro::json_fields {

// ordered_json: fields in the order written (schema first; case and solver before the numbers).
using json = nlohmann::ordered_json;

inline double finite(const char* key, double v) {
  if (!std::isfinite(v)) throw std::logic_error(std::string("results: non-finite value for '") + key + "'");
  return v;
}

inline void put(json& j, const char* key, double v) { j[key] = finite(key, v); }
inline void put(json& j, const char* key, const std::optional<double>& v) {
  if (v) j[key] = finite(key, *v);
}
inline void put(json& j, const char* key, const std::string& s) {
  if (!s.empty()) j[key] = s;
}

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
inline void get(const json& j, const char* key, T& out) {
  const auto it = j.find(key);
  if (it != j.end()) out = as<T>(*it, key);
}
inline void get(const json& j, const char* key, std::optional<double>& out) {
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

// The environment a document was made in: an object of strings, absent when empty.
inline void put_environment(json& o, const std::vector<std::pair<std::string, std::string>>& env) {
  if (env.empty()) return;
  json e = json::object();
  for (const auto& [k, v] : env) e[k] = v;
  o["environment"] = e;
}
inline void get_environment(const json& j, std::vector<std::pair<std::string, std::string>>& env) {
  const auto it = j.find("environment");
  if (it == j.end()) return;
  if (!it->is_object()) throw ResultsError("field 'environment' must be an object of strings");
  for (const auto& [k, v] : it->items()) env.emplace_back(k, as<std::string>(v, "environment"));
}

inline json named_values(const std::vector<std::pair<std::string, double>>& v, const char* what) {
  json o = json::object();
  for (const auto& [k, x] : v) o[k] = finite(what, x);
  return o;
}

inline void get_named_values(const json& j, const char* key, std::vector<std::pair<std::string, double>>& out) {
  const auto it = j.find(key);
  if (it == j.end()) return;
  if (!it->is_object()) throw ResultsError(std::string("field '") + key + "' must be an object of numbers");
  for (const auto& [k, v] : it->items()) out.emplace_back(k, as<double>(v, key));
}

inline void check_schema(const json& j, const char* want) {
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

}  // namespace gyro::json_fields
