// The plan file format gur-plan/1 (docs/plan.md): a C-path (SPEC §7) as
// JSON, read into gur::motion::Plan with diagnostics that name the JSON path
// and what is wrong (the conventions of the task format), and written back.
//
// The reader checks the document on its own: its shape, the types, finite
// numbers, contact labels that parse, at least one segment, consecutive
// segments that meet (n_g of segment k is n_i of segment k+1, bitwise) and
// "start"/"goal" equal to the first n_i and the last n_g. Whether the plan
// fits a task (its labels exist, its C-arcs are C-items of the task, its
// free motions stay out of the C-obstacle) is gur::motion::check_plan's.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gur/fast/validate.hpp"
#include "gur/io/json.hpp"
#include "gur/motion/plan.hpp"

namespace gur::io {

/// Most segments a plan may hold (longer plans are refused, not attempted).
inline constexpr std::size_t kMaxPlanSegments = 100'000;
/// Most contact labels in one of a segment's lists.
inline constexpr std::size_t kMaxSegmentContacts = 64;

/// The outcome of reading a plan: the plan when there is no error, and every
/// diagnostic in document order.
struct PlanParse {
  std::optional<gur::motion::Plan> plan;
  std::vector<gur::fast::Diagnostic> diagnostics;

  bool ok() const noexcept { return plan.has_value(); }
};

/// Parses a gur-plan/1 document (JSON text).
PlanParse parse_plan(std::string_view json_text);

/// Reads `path` (refusing files over kMaxFileBytes) and parses it; I/O
/// failures are diagnostics with an empty path.
PlanParse read_plan_file(const std::string& path);

/// A plan object at JSON path `base` (for documents that embed one).
std::optional<gur::motion::Plan> plan_from_json(const Json& j,
                                                std::vector<gur::fast::Diagnostic>& out,
                                                const std::string& base = "");

/// Writes a plan as a gur-plan/1 document: keys in the documented order,
/// one segment per block, numbers that read back to the same doubles
/// (parse_plan(serialize_plan(p)).plan == p for a plan whose segments meet).
/// `start` and `goal` are the first n_i and the last n_g. indent < 0: one line.
std::string serialize_plan(const gur::motion::Plan& plan, int indent = 2);

}  // namespace gur::io
