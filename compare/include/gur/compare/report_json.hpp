// The files of a certification campaign (docs/certification.md):
//   * the report as JSON ("format": "gur-certify-report/1"), written by
//     `gur certify --json` / `--report FILE` and read back by `--merge`;
//   * a case as a `gur eval` estimate query (docs/eval.md), the reproducer
//     `gur certify` writes for a failed case, and read back by `--replay`
//     and by the fuzz target.
// Text in, text out: the JSON library stays inside gur::compare.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "gur/compare/campaign.hpp"
#include "gur/compare/crosscheck.hpp"

namespace gur::compare {

/// The report as a JSON document. Counts, worst ratios and findings are the
/// deterministic content; "timing" holds the wall and CPU times.
std::string report_to_json(const Report& r, int indent = 2);

/// A report read back from report_to_json's output; nullopt with a message
/// in `error` for anything else.
std::optional<Report> report_from_json(std::string_view text, std::string& error);

/// The `gur eval` estimate query of a case: {"task": …, "estimate":
/// {"contact": …, "observations": [[x, y, phi], …]}}. (The C-space extras and
/// the actual geometry of a generated case are not part of the query: the
/// case is regenerated whole by `gur certify --seed S --case I`.)
std::string case_to_query(const Case& c, int indent = 2);

/// A case from a `gur eval` estimate query (validated as `gur eval` does);
/// nullopt with the first error as "path: message" in `error`.
std::optional<Case> case_from_query(std::string_view text, std::string& error);

/// The `gur eval` query of a slice or partition case: {"task": …, "slice":
/// {"t": "p/q"}} (the exact orientation) or {"task": …, "partition": {}}.
/// `gur eval` answers it with the exact and float results and their check;
/// `gur certify --replay` runs the case's whole check again.
std::string slice_case_to_query(const SliceCampaignCase& c, int indent = 2);

/// A slice or partition case from such a query ("phi" with an optional
/// "tolerance" is accepted as gur eval does; Minkowski sums are checked);
/// nullopt with "path: message" in `error` for anything else.
std::optional<SliceCampaignCase> slice_case_from_query(std::string_view text, std::string& error);

}  // namespace gur::compare
