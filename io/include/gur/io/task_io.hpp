// The task file format gur-task/1 (docs/task-format.md): reading with
// diagnostics that name the JSON path and what is wrong, and writing.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/validate.hpp"

namespace gur::io {

using gur::fast::Diagnostic;

/// Largest task file (or JSON query) gur reads: 64 MiB.
inline constexpr std::size_t kMaxFileBytes = std::size_t{64} << 20;

/// The outcome of reading a task: the task when there is no error, and every
/// diagnostic (errors and warnings) in document order.
struct TaskParse {
  std::optional<gur::fast::Task> task;
  std::vector<Diagnostic> diagnostics;

  bool ok() const noexcept { return task.has_value(); }
};

/// Parses and validates a gur-task/1 document (JSON text).
TaskParse parse_task(std::string_view json_text);

/// Reads `path` (refusing files over kMaxFileBytes before reading them) and
/// parses it; I/O failures are reported as diagnostics with an empty path.
TaskParse read_task_file(const std::string& path);

/// Writes a task as a gur-task/1 document. Numbers are written so that they
/// read back to the same doubles; eps/eps_t are written as one number when
/// every vertex has the same value. parse_task(serialize_task(t)).task == t.
std::string serialize_task(const gur::fast::Task& task, int indent = 2);

}  // namespace gur::io
