// Shared plumbing of the gur commands: exit codes, loading a task from a
// file, from standard input or from the built-in default, and reporting
// diagnostics as text or JSON.
#pragma once

#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "cores.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/validate.hpp"
#include "gur/io/json.hpp"

namespace CLI {
class App;
}

namespace gur::cli {

/// JSON written by the commands keeps its keys in the order they are set
/// (the documented order), unlike gur::io::Json, which sorts them.
using OJson = nlohmann::ordered_json;

/// Exit codes of every gur command.
enum Exit : int {
  kExitOk = 0,        ///< success
  kExitFailed = 1,    ///< the command ran and found a failure (e.g. a certification violation)
  kExitBadInput = 2,  ///< bad input or usage: nothing was computed
};

/// The text of examples/peg-in-hole.json, embedded at build time.
extern const std::string_view kDefaultTaskJson;

/// Where a task came from, for messages: a file name, "<stdin>" or
/// "<built-in peg-in-hole>".
struct LoadedTask {
  gur::fast::Task task;
  std::string source;
};

/// Reads all of standard input, refusing more than io::kMaxFileBytes.
/// Returns nullopt (with a diagnostic) when the limit is exceeded.
std::optional<std::string> read_stdin(std::vector<gur::fast::Diagnostic>& out);

/// Reads a whole file, refusing files over io::kMaxFileBytes before reading
/// them; failures are diagnostics naming the file.
std::optional<std::string> read_file(const std::string& path,
                                     std::vector<gur::fast::Diagnostic>& out);

/// Loads a task: `path` empty → the built-in default task; "-" → standard
/// input; otherwise the file. Prints the diagnostics (warnings too) to
/// `err` as "source: path: message". Returns nullopt on any error, or on
/// warnings when `strict`.
std::optional<LoadedTask> load_task(const std::string& path, std::ostream& err,
                                    bool strict = false);

/// Prints diagnostics as lines "source: path: message" (warnings prefixed).
void print_diagnostics(std::ostream& os, std::string_view source,
                       std::span<const gur::fast::Diagnostic> ds);

/// Adds the common --json flag to a subcommand.
void add_json_flag(CLI::App& cmd, bool& json);

}  // namespace gur::cli
