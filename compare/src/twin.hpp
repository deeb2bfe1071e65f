// Private to gur::compare: the cross-check of one case on the interval twin
// of the reference (crosscheck.cpp compiled once more with GUR_EXACT_TWIN;
// docs/certification.md, "The interval twin").
#pragma once

#include <optional>

#include "gur/compare/crosscheck.hpp"

namespace gur::compare::detail {

/// The case cross-checked against the interval twin: its result when every
/// comparison was decided there and nothing failed (every tally counted as
/// decided by the interval tier), std::nullopt otherwise (the caller goes
/// on to the 64-bit filter and the exact path).
std::optional<CaseResult> twin_attempt(const Case& c, const CrossCheckOptions& opt);

}  // namespace gur::compare::detail
