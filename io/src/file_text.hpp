// Reading a whole input file under io::kMaxFileBytes, shared by the task
// and plan readers (internal to gur::io).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gur/fast/validate.hpp"

namespace gur::io::detail {

/// The text of `path`, or nullopt after appending one diagnostic with an
/// empty path: `io_error` (missing, a directory, unreadable) or
/// `file_too_large` (over kMaxFileBytes, refused before reading when the
/// file has a size, and after kMaxFileBytes + 1 bytes otherwise).
std::optional<std::string> read_file_text(const std::string& path,
                                          std::vector<gur::fast::Diagnostic>& out);

}  // namespace gur::io::detail
