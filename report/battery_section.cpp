// The rules' battery in the report: what gyro_battery table measured, read from its document.
#include "gyrobench/report/report.hpp"
#include "gyrobench/results/json.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace gyro::report {

namespace {

std::string cell(const BatteryRow& r) {
  std::string s(verdict_name(r.got));
  if (r.expected == "any") s += " (not judged)";
  if (!r.correct) s += " — WRONG VERDICT";
  return s;
}

// Calibration: what the battery counted (its document's environment, beside the cases it ran), then
// every wrong integrator with the checks and cases it failed on and the first failure's numbers.
void add_calibration(Doc& d, const BatteryDocument& battery) {
  std::vector<std::vector<std::string>> cal;
  for (const auto& [k, v] : battery.environment)
    if (k != "cases") cal.push_back({k, v});
  if (!cal.empty()) {
    d.p("Calibration: the honest configurations and their false failures, the defects caught and missed, by family "
        "(a library, or the battery's own integrators).");
    d.table({"", "count"}, cal);
  }
  std::vector<std::string> order;
  std::map<std::string, std::vector<const BatteryRow*>> of;  // wrong solver -> its rows
  for (const auto& r : battery.rows) {
    if (r.role != "wrong") continue;
    if (!of.count(r.solver)) order.push_back(r.solver);
    of[r.solver].push_back(&r);
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& id : order) {
    std::vector<std::string> checks;
    std::map<std::string, std::string> cases;  // check -> the cases it failed on
    const BatteryRow *first = nullptr, *reason = nullptr;
    for (const BatteryRow* r : of[id]) {
      if (!reason && !r->reason.empty()) reason = r;
      if (r->got != Verdict::fail) continue;
      if (!first) first = r;
      if (!cases.count(r->check)) checks.push_back(r->check);
      cases[r->check] += (cases[r->check].empty() ? "" : ", ") + r->case_id;
    }
    if (!first) {
      if (reason)
        rows.push_back({"`" + id + "`", "missed: " + reason->reason, reason->case_id, reason->detail});
      else
        rows.push_back({"`" + id + "`", "missed", "", ""});
      continue;
    }
    std::string where;
    for (const auto& c : checks) where += (where.empty() ? "" : "; ") + c + " on " + cases[c];
    rows.push_back({"`" + id + "`", where, first->case_id, first->detail});
  }
  if (!rows.empty()) {
    d.p("The defects, each with the checks that caught it (or missed), and the numbers of the first:");
    d.table({"integrator", "failed", "first case", "its detail"}, rows);
  }
}

}  // namespace

void add_battery_section(Report& out, const BatteryDocument& battery, int level) {
  Doc& d = out.doc;
  std::vector<std::string> cases, keys;
  std::map<std::string, std::map<std::string, const BatteryRow*>> by_key;  // solver/check -> case -> row
  long wrong = 0;
  for (const auto& r : battery.rows) {
    if (std::find(cases.begin(), cases.end(), r.case_id) == cases.end()) cases.push_back(r.case_id);
    const std::string key = r.solver + "\n" + r.check;
    if (!by_key.count(key)) keys.push_back(key);
    by_key[key][r.case_id] = &r;
    wrong += r.correct ? 0 : 1;
  }
  d.h(level, "The rules' battery");
  d.p("Integrators whose verdicts are known before they run, written on the public API as a user's own would be, "
      "through the rules of `gyrobench verify` (`gyro_battery table`; docs/verification-rules.md). An honest one must "
      "pass, or be not measurable where the case cannot show its order; a wrong one must fail the rule it breaks, for "
      "the reason it breaks it, on every case where its flaw shows (elsewhere its verdict is shown, not judged). " +
      std::to_string(battery.rows.size()) + " rows, " + std::to_string(wrong) +
      (wrong == 1 ? " verdict" : " verdicts") + " not the one the rules must give.");
  std::vector<std::string> header = {"integrator", "role", "what it is", "check", "expected"};
  header.insert(header.end(), cases.begin(), cases.end());
  std::vector<std::vector<std::string>> rows;
  for (const auto& key : keys) {
    const auto& per_case = by_key[key];
    const BatteryRow& first = *per_case.begin()->second;
    std::string expected = first.role == "honest"    ? "pass"
                           : first.role == "finding" ? "recorded: " + first.reason
                                                     : "fail: " + first.reason;
    if (first.role == "wrong") {
      std::string on;
      for (const auto& c : cases)
        if (per_case.count(c) && per_case.at(c)->expected == "fail") on += (on.empty() ? "" : ", ") + c;
      expected = on.empty() ? first.reason : "fail (" + on + ")";
    }
    std::vector<std::string> row = {"`" + first.solver + "`", first.role, first.what, first.check, expected};
    for (const auto& c : cases) row.push_back(per_case.count(c) ? cell(*per_case.at(c)) : "");
    rows.push_back(std::move(row));
  }
  d.table(header, rows);
  add_calibration(d, battery);
  d.p("Every row with its detail: battery.csv; in the results schema: battery.json.");
  Table csv{"battery",
            "The rules' battery",
            {"solver", "role", "what", "case", "check", "expected", "reason", "got", "correct", "detail"},
            {}};
  for (const auto& r : battery.rows)
    csv.rows.push_back({r.solver, r.role, r.what, r.case_id, r.check, r.expected, r.reason,
                        std::string(verdict_id(r.got)), r.correct ? "yes" : "no", r.detail});
  out.files.emplace_back("battery.csv", csv_table(csv));
  out.files.emplace_back("battery.json", battery_document_json(battery));
}

}  // namespace gyro::report
