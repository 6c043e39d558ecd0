// The claims of a built-in case at its default parameters, by claim id: what the claim suites
// look up.
#pragma once

#include "gyrobench/cases/registry.hpp"

#include <map>
#include <string>

inline std::map<std::string, gyro::ClaimRecord> claims_of(const char* id) {
  const gyro::Case* c = gyro::find_case(id);
  std::map<std::string, gyro::ClaimRecord> m;
  for (auto& cl : c->claims(gyro::resolve_params(*c, {}))) m[cl.claim] = cl;
  return m;
}
