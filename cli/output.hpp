// Where the gur commands write: files written whole or not at all, output
// paths checked before any work, and standard output checked at the end
// (docs/limits.md, "Outputs").
#pragma once

#include <string>
#include <string_view>

namespace gur::cli {

/// Writes `content` to `path` through a temporary file in the same
/// directory, renamed over `path` once it is complete and closed: a failure
/// at any point leaves `path` as it was (absent, or the previous file) and
/// removes the temporary. Returns "" or a message naming the file and the
/// system's reason.
std::string write_file_atomic(const std::string& path, std::string_view content);

/// Checks, before any work, that a file can be written at `path`: `path` is
/// not a directory and its directory exists and is writable. Returns "" or
/// the message.
std::string check_output_file(const std::string& path);

/// Checks, before any work, that files can be written in directory `dir`:
/// it is a writable directory, or it does not exist and its nearest
/// existing ancestor is a writable directory (it is created when the first
/// file is written). Returns "" or the message.
std::string check_output_dir(const std::string& dir);

/// Makes sure descriptors 0, 1 and 2 are open, so that no file the command
/// opens gets one of their numbers (and with it the command's output):
/// a closed standard output is replaced by a descriptor whose writes fail,
/// which finish_stdout() then reports. Call first thing in main().
void guard_standard_descriptors();

/// Flushes standard output and checks that everything written reached it
/// (a full disk, a closed descriptor, a device error). On a failure prints
/// "gur: error writing standard output: <reason>" to standard error and
/// returns kExitFailed (unless `code` is already non-zero); else `code`.
int finish_stdout(int code);

}  // namespace gur::cli
