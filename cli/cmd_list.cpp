#include "args.hpp"

#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verification/case.hpp"
#include "gyrobench/verification/json_writer.hpp"

#include <algorithm>
#include <iomanip>
#include <iostream>

namespace gyro::cli {

namespace {
const char* domain_name(Domain d) {
  switch (d) {
    case Domain::any: return "any";
    case Domain::positive: return "positive";
    case Domain::nonnegative: return "nonnegative";
    case Domain::count: return "count";
    case Domain::whole: return "whole";
    case Domain::flag: return "flag";
  }
  return "?";
}

double domain_max(const ParamSpec& p) {
  if (p.domain == Domain::flag) return 1;
  if (p.domain == Domain::count || p.domain == Domain::whole) return p.max > 0 ? p.max : kDefaultCountMax;
  return 0;
}

const char* kHelp = R"(usage: gyrobench list [--json]

Lists the cases (id, kind, paper and equations, title) and the solvers (id, kind, declared
order, what they need).  --json prints the same as one JSON object with "cases" and "solvers".
)";
}

int cmd_list(Args& args) {
  bool json = false;
  while (!args.done()) {
    const auto a = args.next();
    if (is_help(a)) {
      std::cout << kHelp;
      return kExitOk;
    }
    if (a == "--json") json = true;
    else throw UsageError("list: unknown option '" + std::string(a) + "'");
  }
  if (json) {
    JsonWriter w(std::cout);
    w.begin_object().key("cases").begin_array();
    for (const auto& c : case_list()) {
      const CaseInfo i = c->info();
      w.begin_object()
          .field("id", i.id)
          .field("title", i.title)
          .field("paper", i.paper)
          .field("section", i.section)
          .field("equations", i.equations)
          .field("kind", kind_name(i.kind))
          .field("reference", i.reference);
      w.key("parameters").begin_array();
      for (const auto& p : c->params())
      {
        w.begin_object().field("name", p.name).field("default", p.value).field("unit", p.unit).field("help", p.help)
            .field("domain", domain_name(p.domain));
        if (domain_max(p) > 0) w.field("max", domain_max(p));
        w.end_object();
      }
      w.end_array().end_object();
    }
    w.end_array().key("solvers").begin_array();
    for (const auto& s : solver_list())
      w.begin_object()
          .field("id", s.id)
          .field("kind", kind_name(s.kind))
          .field("order", s.order)
          .field("dense", s.dense)
          .field("needs_jacobian", s.needs_jacobian)
          .field("needs_lti", s.needs_lti)
          .field("stiff", s.stiff)
          .field("description", s.description)
          .end_object();
    w.end_array().end_object();
    std::cout << '\n';
    return kExitOk;
  }
  // Column widths from the longest id, so that no id runs into the next column.
  std::size_t cw = 0, sw = 0;
  for (const auto& c : case_list()) cw = std::max(cw, c->info().id.size());
  for (const auto& s : solver_list()) sw = std::max(sw, s.id.size());
  const int cwi = static_cast<int>(cw) + 2, swi = static_cast<int>(sw) + 2;
  std::cout << "cases:\n";
  for (const auto& c : case_list()) {
    const CaseInfo i = c->info();
    std::cout << "  " << std::left << std::setw(cwi) << i.id << std::setw(11) << kind_name(i.kind)
              << i.paper << ' ' << i.section << ' ' << i.equations << "\n"
              << std::string(static_cast<std::size_t>(cwi) + 13, ' ') << i.title << '\n';
  }
  std::cout << "\nsolvers:\n";
  for (const auto& s : solver_list()) {
    const std::string order = "order " + (s.order ? std::to_string(s.order) : std::string("-"));
    std::cout << "  " << std::left << std::setw(swi) << s.id << std::setw(11) << kind_name(s.kind) << std::setw(10)
              << order << std::setw(7) << (s.stiff ? "stiff" : "") << s.description << '\n';
  }
  return kExitOk;
}

}  // namespace gyro::cli
