// The case registry: cases are values.  The built-in families register first, in their listed
// order; register_case() appends a program's own cases after them.
#include "case_registry.hpp"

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
#define GYRO_CALL_CASE_FAMILY(family) register_##family##_cases(builtin);
    GYRO_BUILTIN_CASE_FAMILIES(GYRO_CALL_CASE_FAMILY)
#undef GYRO_CALL_CASE_FAMILY
    for (auto& c : builtin) add(init, std::move(c));
    return init;
  }();
  return r;
}

}  // namespace

void register_case(std::unique_ptr<Case> c) { add(registry(), std::move(c)); }

const std::vector<std::unique_ptr<Case>>& case_list() { return registry().cases; }

const Case* find_case(std::string_view id) {
  for (const auto& c : case_list())
    if (c->info().id == id) return c.get();
  return nullptr;
}

}  // namespace gyro
