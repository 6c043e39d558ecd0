// The built-in case families.  Each family's file defines register_<family>_cases(out), which
// appends its cases; the family is listed once, in GYRO_BUILTIN_CASE_FAMILIES.  A new case goes
// into its family's function; a new family is its own file plus one entry in the list (and its
// line in CMake's source list).  A program of its own calls gyro::register_case() instead.
#pragma once

#include "gyrobench/verification/case.hpp"

namespace gyro {

using CaseList = std::vector<std::unique_ptr<Case>>;

// In the order `gyrobench list` shows them.
// clang-format off
#define GYRO_BUILTIN_CASE_FAMILIES(X) \
  X(roitenberg_exact)                 \
  X(roitenberg_ballistic)             \
  X(roitenberg_short_period)          \
  X(roitenberg_nutation)              \
  X(merkin)                           \
  X(merkin_gyroframe)                 \
  X(merkin_ishlinsky)                 \
  X(roitenberg_short_manoeuvre)       \
  X(roitenberg_asymptotic)            \
  X(roitenberg_schuler)
// clang-format on

#define GYRO_DECLARE_CASE_FAMILY(family) void register_##family##_cases(CaseList& out);
GYRO_BUILTIN_CASE_FAMILIES(GYRO_DECLARE_CASE_FAMILY)
#undef GYRO_DECLARE_CASE_FAMILY

}  // namespace gyro
