#include "gyrobench/verify/listing.hpp"

namespace gyro {

namespace {

const char* domain_name(Domain d) {
  switch (d) {
    case Domain::any:
      return "any";
    case Domain::positive:
      return "positive";
    case Domain::nonnegative:
      return "nonnegative";
    case Domain::count:
      return "count";
    case Domain::whole:
      return "whole";
    case Domain::flag:
      return "flag";
  }
  return "?";
}

double domain_max(const ParamSpec& p) {
  if (p.domain == Domain::flag) return 1;
  if (p.domain == Domain::count || p.domain == Domain::whole) return p.max > 0 ? p.max : kDefaultCountMax;
  return 0;
}

}  // namespace

nlohmann::ordered_json case_listing(const Case& c) {
  const CaseInfo i = c.info();
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (const auto& p : c.params()) {
    nlohmann::ordered_json e = {
        {"name", p.name}, {"default", p.value}, {"unit", p.unit}, {"help", p.help}, {"domain", domain_name(p.domain)}};
    if (domain_max(p) > 0) e["max"] = domain_max(p);
    params.push_back(std::move(e));
  }
  return {{"id", i.id},
          {"title", i.title},
          {"paper", i.paper},
          {"section", i.section},
          {"equations", i.equations.text_beside(i.paper)},
          {"kind", kind_name(i.kind)},
          {"reference", i.reference},
          {"system", i.system},
          {"parameters", std::move(params)}};
}

nlohmann::ordered_json solver_listing(const SolverInfo& s) {
  return {{"id", s.id},
          {"kind", kind_name(s.kind)},
          {"order", s.order},
          {"order_kind", order_kind_name(s.order_kind)},
          {"dense", s.dense},
          {"needs_jacobian", s.needs_jacobian},
          {"needs_lti", s.needs_lti},
          {"stiff", s.stiff},
          {"family", s.family},
          {"origin", origin_name(s.origin)},
          {"description", s.description}};
}

}  // namespace gyro
