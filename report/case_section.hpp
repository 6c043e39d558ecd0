// What the report's parts share (private to report/): a case's section of the page — its
// solver checks, its claims, its figures — and the CSV files made from all of them.
#pragma once

#include "gyrobench/report/report.hpp"

#include <fmt/format.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gyro::report {

struct CaseSection {
  const CaseRecord* info = nullptr;
  std::vector<const VerifyRow*> rows;                       // solver checks (and failures inside claims)
  std::vector<const ClaimRecord*> claims;                   // as verify measured them
  std::vector<std::pair<std::string, std::string>> images;  // (png relative path, caption)
};

inline std::string opt(const std::optional<double>& x) { return x ? fmt::format("{:.6g}", *x) : std::string(); }

// The "observed" column of a solver check: an order or a slope (an accuracy row's measure is
// its error, in its own columns).
inline std::optional<double> row_observed(const VerifyRow& r) {
  return r.measure == "order" || r.measure == "slope" ? r.measured : std::nullopt;
}

// The CSV files: every check, every ladder point, every claim, the audit, the cases' tables
// (csv_files.cpp).
void add_csv(Report& out, const std::vector<CaseSection>& sections);

}  // namespace gyro::report
