// The case registry: cases are values.  The built-in families register first, in the order
// below (the order `gyrobench list` shows); register_case() appends a program's own cases
// after them.  A new family is its own file in cases/roitenberg/ or cases/merkin/, declared in
// that paper's header and called here once.
#include "gyrobench/cases/registry.hpp"

#include "gyrobench/cases/merkin.hpp"
#include "gyrobench/cases/roitenberg.hpp"

namespace gyro {

namespace {

struct Registry {
  CaseList cases;
};

void add(Registry& r, std::unique_ptr<Case> c) {
  if (!c) throw CaseInputError("register_case: no case given");
  const CaseInfo info = c->info();
  const std::string& id = info.id;
  bool plain = !id.empty() && id.front() != '-';
  for (char ch : id) plain &= (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '-';
  if (!plain) throw CaseInputError("register_case: the id '" + id + "' is not [a-z0-9-]+");
  for (const auto& t : r.cases)
    if (t->info().id == id) throw CaseInputError("register_case: a case '" + id + "' is registered already");
  // Every default must lie in its own domain, and names must be distinct: a case that cannot run
  // at its defaults is refused here, not at its first run.
  const auto specs = c->params();
  ParamMap defaults;
  for (const auto& p : specs)
    if (!defaults.emplace(p.name, p.value).second)
      throw CaseInputError("register_case: case '" + id + "' has two parameters named '" + p.name + "'");
  try {
    (void)resolve_params(*c, defaults);
  } catch (const CaseInputError& e) {
    throw CaseInputError("register_case: case '" + id + "' default: " + e.what());
  }
  r.cases.push_back(std::move(c));
}

Registry& registry() {
  static Registry r = [] {
    Registry init;
    CaseList builtin;
    register_roitenberg_exact_cases(builtin);
    register_roitenberg_ballistic_cases(builtin);
    register_roitenberg_short_period_cases(builtin);
    register_roitenberg_nutation_cases(builtin);
    register_merkin_kinematics_cases(builtin);
    register_merkin_gravity_cases(builtin);
    register_merkin_gyroframe_cases(builtin);
    register_merkin_ishlinsky_cases(builtin);
    register_roitenberg_short_manoeuvre_cases(builtin);
    register_roitenberg_fast_circulation_cases(builtin);
    register_roitenberg_asymptotic_cases(builtin);
    register_roitenberg_schuler_cases(builtin);
    register_roitenberg_one_gyro_cases(builtin);
    for (auto& c : builtin) add(init, std::move(c));
    return init;
  }();
  return r;
}

}  // namespace

void register_case(std::unique_ptr<Case> c) { add(registry(), std::move(c)); }

const CaseList& case_list() { return registry().cases; }

const Case* find_case(std::string_view id) {
  for (const auto& c : case_list())
    if (c->info().id == id) return c.get();
  return nullptr;
}

}  // namespace gyro
