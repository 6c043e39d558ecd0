// The case registry: the built-in cases of both papers, in the order `gyrobench list` shows
// them, then those a program registers.  Above the case families and below what runs them (the
// sweeps, the command line): generic verification takes its cases as arguments, never from here.
#pragma once

#include "gyrobench/verify/case.hpp"

#include <memory>
#include <string_view>
#include <vector>

namespace gyro {

// register_case() throws CaseInputError for an id that is empty or not [a-z0-9-]+, one
// registered already, two parameters of one name, or a default outside its domain.  Register
// before listing or running: the references case_list() and find_case() return stay valid until
// the next one.
void register_case(std::unique_ptr<Case> c);
const CaseList& case_list();
const Case* find_case(std::string_view id);  // nullptr if unknown

}  // namespace gyro
