// Validation of a task model: every check of the task file format that is
// about geometry and values rather than JSON syntax. Each finding names the
// path of the offending value in the task file's JSON layout
// (e.g. "static[0].vertices[3]") and says what is wrong.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gur/fast/task.hpp"

namespace gur::fast {

enum class Severity : unsigned char { error, warning };

/// One finding. `code` is a stable machine-readable class (see
/// docs/task-format.md for the list); `path` uses the task file's JSON
/// layout, `moving.…` / `static[k].…`; `message` says what is wrong and,
/// where there is one, what to do about it.
struct Diagnostic {
  Severity severity = Severity::error;
  std::string path;
  std::string code;
  std::string message;

  friend bool operator==(const Diagnostic&, const Diagnostic&) = default;
};

/// "path: message", prefixed by "warning: " for warnings.
std::string to_string(const Diagnostic& d);

bool has_errors(std::span<const Diagnostic> ds) noexcept;

/// Limits on what a task may hold (absurd sizes are refused, not attempted).
inline constexpr std::size_t kMaxTotalVertices = 100'000;
/// The largest magnitude of a vertex coordinate, eps or eps_t (error
/// `magnitude_too_large`): sums and differences of a few of them, and the
/// C-face ends b − R a, stay finite doubles (docs/task-format.md, "Ranges").
inline constexpr double kMaxTaskMagnitude = 0x1p1020;

/// Checks a task model; returns every finding, errors and warnings, in path
/// order. An empty result or warnings only: the task is usable.
/// It is validate_polygon() on A ("moving") and on each B_k ("static[k]"),
/// then validate_static_layout() when every polygon is free of errors; a task
/// with more than kMaxTotalVertices vertices gets that one error alone.
std::vector<Diagnostic> validate(const Task& task);

/// How a polygon's radii were written in the task file: one number for every
/// vertex (`"eps": 0.05`) or one per vertex (`"eps": [...]`). It only decides
/// the paths of findings about them: "moving.eps" for one number,
/// "moving.eps[2]" for an entry of an array.
struct RadiiForm {
  bool eps_scalar = false;
  bool eps_t_scalar = false;
};

/// The form serialize_task writes: one number when every entry has the same
/// bits (and there is at least one entry).
RadiiForm radii_form(const Polygon& poly) noexcept;

/// Every check of one polygon on its own, findings in path order under
/// `path` ("moving", "static[2]"): vertex count and finiteness, radii
/// (sizes, signs, eps_t <= eps), repeated consecutive vertices, simplicity,
/// counter-clockwise order, and the warnings `collinear_vertex` and
/// `orientation_unbounded`. Geometric checks run only when the vertices are
/// finite and at least 3; they use the exact predicates of predicates.hpp and
/// report `predicate_uncertain` when those cannot decide.
std::vector<Diagnostic> validate_polygon(const Polygon& poly, const std::string& path,
                                         RadiiForm form);

/// The relation between static objects: `objects_overlap` (at "static[l]",
/// naming the earlier object k < l) when their interiors meet. Touching along
/// boundaries is allowed. Precondition: every polygon passed
/// validate_polygon without errors (simple, counter-clockwise).
std::vector<Diagnostic> validate_static_layout(std::span<const Polygon> statics);

/// Document order of two JSON paths: component by component, array indices
/// by value, keys in the order of the format (format, name, units, moving,
/// static; vertices, eps, eps_t; type, vertex, object, edge), other keys
/// after them by name; a path comes before the paths inside it.
bool path_before(std::string_view a, std::string_view b);

/// Stable sort of diagnostics into document order of their paths.
void sort_by_path(std::vector<Diagnostic>& ds);

}  // namespace gur::fast
