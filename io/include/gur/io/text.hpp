// The plain-text readers shared by every input of gur: numbers (JSON's
// grammar, whether they come from a JSON document, a CSV file or a command
// line option, so that all three read the same text as the same double),
// counts, and the CSV file of observed configurations. docs/task-format.md
// ("Numbers") states the contract.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gur/fast/geometry.hpp"
#include "gur/fast/validate.hpp"

namespace gur::io {

/// Why a number was refused, for messages ("" when it was read).
enum class NumberError : std::uint8_t {
  none,
  empty,       ///< nothing (or only blanks) to read
  syntax,      ///< not a JSON number: "+1", ".5", "1.", "0x10", "inf", "1,5", "1e"
  overflow,    ///< the magnitude exceeds the largest double (1e999)
  negative,    ///< a count with a sign
  too_large,   ///< a count above its maximum
  not_integer  ///< a count with a fraction or exponent
};
const char* to_string(NumberError e) noexcept;

/// Reads `text` as a JSON number (RFC 8259: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?)
/// rounded to the nearest double (strtod, as nlohmann/json does). Numbers
/// that underflow read as the nearest subnormal or zero, like the JSON
/// reader; numbers that overflow are refused. No blanks are skipped.
NumberError parse_number(std::string_view text, double& out) noexcept;

/// Reads `text` as a decimal count: digits only (no sign, no leading zeros
/// beyond "0", no fraction), at most `max`.
NumberError parse_count(std::string_view text, std::uint64_t max, std::uint64_t& out) noexcept;

/// Longest line and most fields the CSV reader looks at before refusing a
/// line (a configuration needs three short numbers).
inline constexpr std::size_t kMaxCsvLineBytes = 4096;

/// The observations file of `gur estimate`: one configuration "x,y,phi"
/// (phi in radians) per line; blanks around a field are ignored; blank
/// lines and lines starting with '#' are skipped, and a first line
/// "x,y,phi" is a header. Every number is read by parse_number. Errors
/// name "source:line:column". At most `max_rows` configurations.
std::optional<std::vector<gur::fast::Config>> read_observations_csv(
    std::string_view text, const std::string& source, std::size_t max_rows,
    std::vector<gur::fast::Diagnostic>& out);

}  // namespace gur::io
