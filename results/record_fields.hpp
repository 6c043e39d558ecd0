// A record's JSON fields, declared once (private to the results layer): each record type has one
// `fields(record, visitor)` that names every field in the order it is written, how it is present
// and, for an enumeration, its codec; the writer and the reader are two visitors of it.
//
//   required  always written; the reader fails without it
//   always    always written; a reader takes it where present (older documents lack it)
//   when_set  written only when set (a non-empty string or array, a true flag, a non-zero count,
//             an optional with a value); a reader takes it where present
//   nullable  an optional written as null where it has no value; read as none from null or absent
//
// A group (visitor.group(condition, ...)) is written only where its condition holds and always
// read field by field; a conditional part (visitor.when(condition, ...)) is written and read only
// where its condition, on the fields before it, holds (so a required field in it is required
// there only).  A nested object (visitor.object(key, presence, f)) holds the fields f declares on
// the visitor it is given.  A computed field (visitor.computed(key, f)) is written from f() and
// not read back (a quantile the reader recomputes).  A reader-only step (visitor.on_read(record,
// f)) sets a default that depends on fields read before it, or checks the record once it is read.
#pragma once

#include "json_fields.hpp"

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace gyro::json_fields {

enum class Presence { required, always, when_set, nullable };
// The short names the records' fields() declarations use.
inline constexpr Presence R = Presence::required, A = Presence::always, S = Presence::when_set, N = Presence::nullable;

template <class T>
struct is_vector : std::false_type {};
template <class T, class A>
struct is_vector<std::vector<T, A>> : std::true_type {};

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};

template <class T>
bool is_set(const T& v) {
  if constexpr (std::is_same_v<T, bool>)
    return v;
  else if constexpr (std::is_arithmetic_v<T>)
    return v != 0;
  else if constexpr (is_optional<T>::value)
    return v.has_value();
  else if constexpr (requires { v.empty(); })
    return !v.empty();
  else
    return true;  // a record: always set
}

// Arrays of records are read as require_array reads them: each error names its place.
template <class T>
constexpr bool is_record_array() {
  if constexpr (is_vector<T>::value)
    return std::is_class_v<typename T::value_type> && !std::is_same_v<typename T::value_type, std::string> &&
           !is_vector<typename T::value_type>::value;
  else
    return false;
}

class FieldWriter {
 public:
  explicit FieldWriter(json& o) : o_(o) {}
  template <class T>
  void operator()(const char* key, const T& v, Presence p) {
    if (p == Presence::when_set && !is_set(v)) return;
    if constexpr (std::is_same_v<T, double>) {
      o_[key] = finite(key, v);
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      if (v) o_[key] = finite(key, *v);
    } else if constexpr (is_optional<T>::value) {
      if (v)
        (*this)(key, *v, Presence::always);
      else if (p == Presence::nullable)
        o_[key] = nullptr;
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      for (double x : v) finite(key, x);
      o_[key] = v;
    } else if constexpr (std::is_same_v<T, std::vector<std::vector<double>>>) {
      for (const auto& row : v)
        for (double x : row) finite(key, x);
      o_[key] = v;
    } else if constexpr (std::is_same_v<T, std::vector<std::pair<std::string, double>>>) {
      o_[key] = named_values(v, key);  // an object of numbers, by name
    } else {
      o_[key] = v;
    }
  }
  // An enumeration as its id (when_set: left out where the id is empty); absent_id is the reader's.
  template <class E, class ToId, class Parse>
  void enumerated(const char* key, const E& v, ToId to_id, Parse, Presence p, const char* /*absent_id*/ = "") {
    const std::string id(to_id(v));
    if (p != Presence::when_set || !id.empty()) o_[key] = id;
  }
  template <class F>
  void group(bool condition, F&& f) {
    if (condition) f();
  }
  template <class F>
  void when(bool condition, F&& f) {
    if (condition) f();
  }
  template <class F>
  void object(const char* key, Presence, F&& f) {
    json sub = json::object();
    FieldWriter w(sub);
    f(w);
    o_[key] = std::move(sub);
  }
  template <class F>
  void computed(const char* key, F&& f) {
    o_[key] = finite(key, f());
  }
  // A document's header: its schema, the schema's version and the version of gyrobench that
  // wrote it (CMake's project version, as `gyrobench --version` prints it).
  void schema(const char* id) {
    o_["schema"] = id;
    o_["schema_version"] = kSchemaVersion;
    o_["gyrobench_version"] = GYRO_VERSION;
  }
  // Name-value pairs of strings as an object (a document's environment, a benchmark's context);
  // when_set leaves an empty one out.
  void strings(const char* key, const std::vector<std::pair<std::string, std::string>>& kv, Presence p) {
    if (p == Presence::when_set && kv.empty()) return;
    json e = json::object();
    for (const auto& [k, x] : kv) e[k] = x;
    o_[key] = std::move(e);
  }
  // Reader-only: `f(record)` is a generic lambda, never instantiated for the writer.
  template <class R, class F>
  void on_read(const R&, F&&) {}

 private:
  json& o_;
};

class FieldReader {
 public:
  explicit FieldReader(const json& j) : j_(j) {}
  template <class T>
  void operator()(const char* key, T& v, Presence p) {
    if constexpr (std::is_same_v<T, std::vector<std::pair<std::string, double>>>) {
      get_named_values(j_, key, v);
    } else if constexpr (std::is_same_v<T, std::map<int, long>>) {
      // Counts by bin, as [bin, count] pairs: a bin given twice counts twice.
      std::vector<std::pair<int, long>> pairs;
      if (p == Presence::required)
        require(j_, key, pairs);
      else
        get(j_, key, pairs);
      v.clear();
      for (const auto& [bin, n] : pairs) v[bin] += n;
    } else if constexpr (is_record_array<T>()) {
      if (p == Presence::required || j_.contains(key)) require_array(j_, key, v);
    } else if constexpr (is_optional<T>::value && !std::is_same_v<T, std::optional<double>>) {
      // An optional record: read where present (and not null), its errors naming the field.
      if (const auto it = find(key, p); it != j_.end() && !it->is_null()) v = as<typename T::value_type>(*it, key);
    } else if constexpr (std::is_class_v<T> && !std::is_same_v<T, std::string> && !is_vector<T>::value &&
                         !std::is_same_v<T, std::optional<double>>) {
      // A record: read where present, its errors naming the field.
      if (const auto it = find(key, p); it != j_.end()) v = as<T>(*it, key);
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      get(j_, key, v);  // a number or absent (null reads as absent)
      if (p == Presence::required && !v) throw ResultsError(std::string("missing field '") + key + "'");
    } else if (p == Presence::required) {
      require(j_, key, v);
    } else {
      get(j_, key, v);
    }
  }
  template <class E, class ToId, class Parse>
  void enumerated(const char* key, E& v, ToId, Parse parse, Presence p, const char* absent_id = "") {
    std::string id = absent_id;
    if (p == Presence::required)
      require(j_, key, id);
    else
      get(j_, key, id);
    v = parse(id);
  }
  template <class F>
  void group(bool, F&& f) {
    f();
  }
  template <class F>
  void when(bool condition, F&& f) {
    if (condition) f();
  }
  template <class F>
  void object(const char* key, Presence p, F&& f) {
    const auto it = find(key, p);
    if (it == j_.end()) return;
    if (!it->is_object()) throw ResultsError(std::string("field '") + key + "' must be an object");
    FieldReader r(*it);
    f(r);
  }
  template <class F>
  void computed(const char*, F&&) {}
  void schema(const char* id) { check_schema(j_, id); }
  void strings(const char* key, std::vector<std::pair<std::string, std::string>>& kv, Presence p) {
    const auto it = j_.find(key);
    if (it == j_.end()) {
      if (p == Presence::required) throw ResultsError(std::string("missing field '") + key + "'");
      return;
    }
    if (!it->is_object()) throw ResultsError(std::string("field '") + key + "' must be an object of strings");
    for (const auto& [k, x] : it->items()) kv.emplace_back(k, as<std::string>(x, key));
  }
  template <class R, class F>
  void on_read(R& r, F&& f) {
    f(r);
  }

 private:
  // The field, or end() where it is absent and may be; a required one absent is an error.
  json::const_iterator find(const char* key, Presence p) const {
    const auto it = j_.find(key);
    if (it == j_.end() && p == Presence::required) throw ResultsError(std::string("missing field '") + key + "'");
    return it;
  }
  const json& j_;
};

// to_json and from_json of a record from its one fields() declaration.
template <class R>
void write_fields(json& j, const R& r) {
  json o = json::object();
  FieldWriter w(o);
  fields(r, w);
  j = std::move(o);  // assigned last: a throw above leaves j untouched (no leak)
}

template <class R>
void read_fields(const json& j, R& r) {
  FieldReader rd(j);
  fields(r, rd);
}

}  // namespace gyro::json_fields
