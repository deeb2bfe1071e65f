// The JSON of `gur validate --json` and `gur describe --json`: shared by the
// commands and the Python module (gur.validate(), gur.describe()), so both
// write the same document from the same code.
#pragma once

#include <span>
#include <string>

#include "common.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/validate.hpp"
#include "gur/io/task_io.hpp"

namespace gur::cli {

/// The diagnostics as a JSON array of {"severity", "path", "code", "message"}.
OJson diagnostics_json(std::span<const gur::fast::Diagnostic> ds);

/// Whether a parse is valid: no error, and no warning when `strict`.
bool task_valid(const gur::io::TaskParse& parsed, bool strict);

/// {"file", "valid", "diagnostics", "summary" (when the task parsed)}.
OJson validate_json(const gur::io::TaskParse& parsed, const std::string& source, bool strict);

/// {"source", "name", "units", "moving", "static", "contacts"}: every
/// vertex and edge feature, every basic contact with its label.
OJson describe_json(const gur::fast::Task& t, const std::string& source);

}  // namespace gur::cli
