// JSON-level pieces of the task file format, for tools that embed a task or
// a contact in a larger document (gur eval queries, generated cases).
// Errors carry the JSON path of the offending value, relative to `base`.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "gur/fast/task.hpp"
#include "gur/fast/validate.hpp"

namespace gur::io {

using Json = nlohmann::json;

/// Parses `text` as JSON; on a syntax error appends a diagnostic with path
/// `base` and "line L, column C: ..." in the message.
std::optional<Json> parse_json(std::string_view text, std::vector<gur::fast::Diagnostic>& out,
                               const std::string& base = "");

/// A task object (gur-task/1) at JSON path `base`, validated.
std::optional<gur::fast::Task> task_from_json(const Json& j,
                                              std::vector<gur::fast::Diagnostic>& out,
                                              const std::string& base = "");
Json task_to_json(const gur::fast::Task& task);

/// A basic contact {"type": "B", "vertex": i, "object": k, "edge": j} or
/// {"type": "A", "edge": i, "object": k, "vertex": j}, indices checked
/// against `task`.
std::optional<gur::fast::Contact> contact_from_json(const Json& j, const gur::fast::Task& task,
                                                    std::vector<gur::fast::Diagnostic>& out,
                                                    const std::string& base);
Json contact_to_json(const gur::fast::Contact& c);

/// A configuration [x, y, phi] (phi in radians), every number finite.
std::optional<gur::fast::Config> config_from_json(const Json& j,
                                                  std::vector<gur::fast::Diagnostic>& out,
                                                  const std::string& base);
Json config_to_json(const gur::fast::Config& c);

/// Describes a JSON value for messages: `"abc"`, `true`, `[...] (array of 3)`.
std::string describe_value(const Json& j);

}  // namespace gur::io
