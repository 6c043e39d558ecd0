#include "case_registry.hpp"

namespace gyro {

const std::vector<std::unique_ptr<Case>>& case_list() {
  static const CaseList list = [] {
    CaseList l;
    register_roitenberg_exact_cases(l);
    register_roitenberg_ballistic_cases(l);
    register_roitenberg_short_period_cases(l);
    register_roitenberg_nutation_cases(l);
    register_merkin_cases(l);
    register_merkin_gyroframe_cases(l);
    register_roitenberg_short_manoeuvre_cases(l);
    register_roitenberg_asymptotic_cases(l);
    register_roitenberg_schuler_cases(l);
    return l;
  }();
  return list;
}

const Case* find_case(std::string_view id) {
  for (const auto& c : case_list())
    if (c->info().id == id) return c.get();
  return nullptr;
}

}  // namespace gyro
