// Validation of a task model: every check of the task file format that is
// about geometry and values rather than JSON syntax. Each finding names the
// path of the offending value in the task file's JSON layout
// (e.g. "static[0].vertices[3]") and says what is wrong.
#pragma once

#include <span>
#include <string>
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

/// Checks a task model; returns every finding, errors and warnings, in path
/// order. An empty result or warnings only: the task is usable.
std::vector<Diagnostic> validate(const Task& task);

}  // namespace gur::fast
