// The schema's enumerations by name: verdicts, claim statuses and bound kinds, as stored and as
// printed.
#include "gyrobench/results/json.hpp"

namespace gyro {

std::string_view verdict_name(Verdict v) {
  switch (v) {
    case Verdict::not_judged:
      return "NOT JUDGED";
    case Verdict::pass:
      return "pass";
    case Verdict::fail:
      return "FAIL";
    case Verdict::not_applicable:
      return "not applicable";
    case Verdict::finding:
      return "finding";
  }
  return "?";
}

std::string_view verdict_id(Verdict v) {
  switch (v) {
    case Verdict::not_judged:
      return "not_judged";
    case Verdict::pass:
      return "pass";
    case Verdict::fail:
      return "fail";
    case Verdict::not_applicable:
      return "not_applicable";
    case Verdict::finding:
      return "finding";
  }
  return "?";
}

std::string_view claim_status_name(ClaimStatus s) {
  switch (s) {
    case ClaimStatus::none:
      return "";
    case ClaimStatus::confirmed:
      return "confirmed";
    case ClaimStatus::approximation:
      return "approximation";
    case ClaimStatus::deviates:
      return "deviates";
    case ClaimStatus::erratum:
      return "erratum";
    case ClaimStatus::not_measured:
      return "not measured";
  }
  return "";
}

ClaimStatus parse_claim_status(std::string_view name) {
  for (ClaimStatus s : {ClaimStatus::none, ClaimStatus::confirmed, ClaimStatus::approximation, ClaimStatus::deviates,
                        ClaimStatus::erratum, ClaimStatus::not_measured})
    if (name == claim_status_name(s)) return s;
  throw ResultsError("unknown claim status '" + std::string(name) + "'");
}

std::string_view claim_rule_id(ClaimRule r) {
  switch (r) {
    case ClaimRule::none:
      return "";
    case ClaimRule::ladder:
      return "ladder";
    case ClaimRule::printed_number:
      return "printed-number";
    case ClaimRule::derived_limit:
      return "derived-limit";
    case ClaimRule::worked_example:
      return "worked-example";
    case ClaimRule::residual:
      return "residual";
    case ClaimRule::erratum:
      return "erratum";
    case ClaimRule::unmeasured:
      return "unmeasured";
    case ClaimRule::observation:
      return "observation";
  }
  return "";
}

ClaimRule parse_claim_rule(std::string_view id) {
  for (ClaimRule r : {ClaimRule::none, ClaimRule::ladder, ClaimRule::printed_number, ClaimRule::derived_limit,
                      ClaimRule::worked_example, ClaimRule::residual, ClaimRule::erratum, ClaimRule::unmeasured,
                      ClaimRule::observation})
    if (claim_rule_id(r) == id) return r;
  throw ResultsError("unknown claim rule '" + std::string(id) + "'");
}

Verdict parse_verdict(std::string_view id) {
  for (Verdict v : {Verdict::pass, Verdict::fail, Verdict::not_applicable, Verdict::finding})
    if (verdict_id(v) == id) return v;
  throw ResultsError("unknown verdict '" + std::string(id) + "'");
}

std::string_view bound_kind_id(BoundKind k) {
  switch (k) {
    case BoundKind::none:
      return "none";
    case BoundKind::at_most:
      return "at_most";
    case BoundKind::at_least:
      return "at_least";
    case BoundKind::within:
      return "within";
  }
  return "?";
}

BoundKind parse_bound_kind(std::string_view id) {
  for (BoundKind k : {BoundKind::none, BoundKind::at_most, BoundKind::at_least, BoundKind::within})
    if (bound_kind_id(k) == id) return k;
  throw ResultsError("unknown bound kind '" + std::string(id) + "'");
}

}  // namespace gyro
