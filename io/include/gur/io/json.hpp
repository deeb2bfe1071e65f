// JSON-level pieces of the task file format, for tools that embed a task or
// a contact in a larger document (gur eval queries, generated cases).
// Errors carry the JSON path of the offending value, relative to `base`.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gur/fast/task.hpp"
#include "gur/fast/validate.hpp"

namespace gur::io {

using Json = nlohmann::json;

/// Most JSON values (of any kind) parse_json builds from one document: a
/// task at the vertex limit needs about 500 000.
inline constexpr std::size_t kMaxJsonValues = 2'000'000;
/// Deepest nesting of arrays and objects parse_json accepts (a task needs 4).
inline constexpr std::size_t kMaxJsonDepth = 64;
/// Longest task name or unit, in bytes (one line of printable text: no
/// control character either).
inline constexpr std::size_t kMaxLabelBytes = 1024;

/// What parse_json refuses to build (each refusal is a diagnostic and ends
/// the parse): more than `max_values` values (`too_large`), nesting deeper
/// than `max_depth` (`too_deep`), and with `task_vertices` more than
/// gur::fast::kMaxTotalVertices elements in the vertex arrays of a
/// gur-task/1 document (`moving.vertices`, `static[k].vertices`,
/// `too_many_vertices`), counted while parsing, before they are built.
struct JsonLimits {
  std::size_t max_values = kMaxJsonValues;
  std::size_t max_depth = kMaxJsonDepth;
  bool task_vertices = false;
};

/// Parses `text` as JSON; on a syntax error appends a diagnostic with path
/// `base` and "line L, column C: ..." in the message. Also rejected, with
/// the path of the offending value: a key repeated in one object
/// (`duplicate_key`; nlohmann/json would silently keep the last), and
/// numbers outside the range of a double such as 1e999 (`non_finite`; these
/// are read as null so that the rest of the document is still checked).
/// Returns the document when it could be parsed to the end, even when such
/// findings were made: callers must check `out` for errors. Texts over
/// io::kMaxFileBytes are refused (`file_too_large`).
std::optional<Json> parse_json(std::string_view text, std::vector<gur::fast::Diagnostic>& out,
                               const std::string& base = "");
std::optional<Json> parse_json(std::string_view text, std::vector<gur::fast::Diagnostic>& out,
                               const std::string& base, const JsonLimits& limits);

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

/// `text` with every byte that is not part of a well-formed UTF-8 sequence
/// written as `\xNN`, so that messages can be embedded in JSON output.
std::string sanitize_utf8(std::string_view text);

/// The JSON path of member `key` of the value at `base` ("moving" + "eps" ->
/// "moving.eps"; keys that are not identifiers are quoted: `moving["a b"]`)
/// and of element `i` of the array at `base` ("static[2]").
std::string path_key(const std::string& base, std::string_view key);
std::string path_index(const std::string& base, std::size_t i);

/// `findings` without those that repeat an error of `earlier`: at the same
/// path or inside it (a polygon whose "vertices" could not be read gets no
/// further findings about its vertices). Used to merge the stages of
/// reading a document.
std::vector<gur::fast::Diagnostic> drop_repeats(std::vector<gur::fast::Diagnostic> findings,
                                                const std::vector<gur::fast::Diagnostic>& earlier);

}  // namespace gur::io
