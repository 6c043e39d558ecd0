#include "args.hpp"

#include "gyrobench/cases/registry.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/listing.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iomanip>
#include <iostream>

namespace gyro::cli {

namespace {

int list(bool json) {
  if (json) {
    nlohmann::ordered_json cases = nlohmann::ordered_json::array(), solvers = nlohmann::ordered_json::array();
    for (const auto& c : case_list()) cases.push_back(case_listing(*c));
    for (const auto& s : solver_list()) solvers.push_back(solver_listing(s));
    std::cout << nlohmann::ordered_json{{"cases", std::move(cases)}, {"solvers", std::move(solvers)}}.dump(1);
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
    std::cout << "  " << std::left << std::setw(cwi) << i.id << std::setw(11) << kind_name(i.kind) << i.paper << ' '
              << i.section << ' ' << i.equations.text_beside(i.paper) << "\n"
              << std::string(static_cast<std::size_t>(cwi) + 13, ' ') << i.title << '\n';
  }
  std::cout << "\nsolvers:\n";
  for (const auto& s : solver_list()) {
    const std::string order = order_text(s);
    std::cout << "  " << std::left << std::setw(swi) << s.id << std::setw(11) << kind_name(s.kind) << std::setw(11)
              << order << std::setw(7) << (s.stiff ? "stiff" : "") << s.description << '\n';
  }
  return kExitOk;
}

}  // namespace

Action add_list(CLI::App& app) {
  auto* cmd = app.add_subcommand("list");
  cmd->description(
      "list the cases and the solvers\n\n"
      "Lists the cases (id, kind, paper and equations, title) and the solvers (id, kind, declared\n"
      "order, what they need).");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json,
                "the same as one JSON object with \"cases\" (each with its parameters: name, "
                "default, unit, domain) and \"solvers\"");
  return [json] { return list(*json); };
}

}  // namespace gyro::cli
