// What the case-file suites share: the largest difference of two trajectories, and the one-line
// refusal a case file's text raises.
#pragma once

#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/verify/case.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

namespace gyro::test {

inline double max_abs_diff(const Trajectory& a, const Trajectory& b) {
  double d = 0;
  EXPECT_EQ(a.states.size(), b.states.size());
  for (std::size_t i = 0; i < a.states.size() && i < b.states.size(); ++i)
    for (std::size_t k = 0; k < a.states[i].size(); ++k) d = std::max(d, std::abs(a.states[i][k] - b.states[i][k]));
  return d;
}

// The message of the CaseFileError `text` raises (empty if none).
inline std::string refusal(const std::string& text,
                           const std::filesystem::path& base = std::filesystem::temp_directory_path()) {
  try {
    parse_case_file(text, "case.toml", base);
  } catch (const CaseFileError& e) {
    return e.what();
  }
  return {};
}

}  // namespace gyro::test
