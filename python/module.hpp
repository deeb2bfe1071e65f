// What the two translation units of the Python module share: the task
// wrapper, reading tasks from Python values, the TaskError exception and
// JSON into Python objects. docs/python.md is the user's guide.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "common.hpp"
#include "gur/fast/sensing.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/validate.hpp"
#include "gur/io/task_io.hpp"

namespace gur::python {

namespace py = pybind11;

/// A parsed, validated task with where it came from and its warnings.
struct PyTask {
  fast::Task task;
  std::string source;
  std::vector<fast::Diagnostic> warnings;
};

/// Thrown by the module's C++ code; raised in Python as gur.TaskError (a
/// ValueError) with .path, .message, .code and .errors of the first error.
struct TaskError {
  std::vector<fast::Diagnostic> diagnostics;
};

/// A TaskError of one error.
[[noreturn]] void throw_task_error(std::string path, std::string code, std::string message);

/// The parse of a task given as a dict, a JSON string (its first
/// non-blank character is '{'), a file path (str or os.PathLike) or a
/// gur.Task; `source` names it ("<dict>", "<json>", the path, the task's own).
io::TaskParse parse_task_source(const py::handle& obj, std::string& source);

/// The task a function was given (None: the built-in default task), or a
/// TaskError with every error's JSON path.
PyTask task_from(const py::handle& obj);

/// A sensing tolerance from (delta_p, delta_phi), or a TaskError at
/// `name`.delta_p / `name`.delta_phi when it is refused.
fast::SensingTolerance sensing_from(const py::handle& obj, const char* name);

/// json.<name> (dumps, loads), kept for the interpreter's lifetime (never
/// released: a static py::object would be destroyed after the interpreter).
inline py::handle json_function(const char* name) {
  return py::object(py::module_::import("json").attr(name)).release();
}

/// JSON as Python objects (dict, list, str, float, int, bool, None).
py::object to_python(const cli::OJson& j);

/// The second translation unit's part of the module: slices, the
/// partition and execution.
void bind_slices(py::module_& m);

}  // namespace gur::python
