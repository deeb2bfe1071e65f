#include "gur/io/text.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "gur/io/json.hpp"

namespace gur::io {

using gur::fast::Diagnostic;
using gur::fast::Severity;

const char* to_string(NumberError e) noexcept {
  switch (e) {
    case NumberError::none:
      return "ok";
    case NumberError::empty:
      return "empty";
    case NumberError::syntax:
      return "not a number (JSON's grammar: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?)";
    case NumberError::overflow:
      return "magnitude beyond the largest double";
    case NumberError::negative:
      return "negative";
    case NumberError::too_large:
      return "too large";
    case NumberError::not_integer:
      return "not a whole number";
  }
  return "unknown";
}

namespace {

bool digit(char c) { return c >= '0' && c <= '9'; }

// Whether `s` is a JSON number, by RFC 8259's grammar.
bool json_number_syntax(std::string_view s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  if (i < n && s[i] == '-') ++i;
  if (i >= n) return false;
  if (s[i] == '0') {
    ++i;
  } else if (digit(s[i])) {
    while (i < n && digit(s[i])) ++i;
  } else {
    return false;
  }
  if (i < n && s[i] == '.') {
    ++i;
    if (i >= n || !digit(s[i])) return false;
    while (i < n && digit(s[i])) ++i;
  }
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    if (i >= n || !digit(s[i])) return false;
    while (i < n && digit(s[i])) ++i;
  }
  return i == n;
}

}  // namespace

NumberError parse_number(std::string_view text, double& out) noexcept {
  if (text.empty()) return NumberError::empty;
  if (!json_number_syntax(text)) return NumberError::syntax;
  // strtod needs a terminated string; a JSON number has no NUL inside.
  std::string copy;
  try {
    copy.assign(text);
  } catch (...) {
    return NumberError::too_large;
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size()) return NumberError::syntax;
  if (!std::isfinite(v)) return NumberError::overflow;
  out = v;
  return NumberError::none;
}

NumberError parse_count(std::string_view text, std::uint64_t max, std::uint64_t& out) noexcept {
  if (text.empty()) return NumberError::empty;
  if (text.front() == '-') {
    return json_number_syntax(text) ? NumberError::negative : NumberError::syntax;
  }
  for (const char c : text) {
    if (!digit(c)) {
      return json_number_syntax(text) ? NumberError::not_integer : NumberError::syntax;
    }
  }
  if (text.size() > 1 && text.front() == '0') return NumberError::syntax;
  std::uint64_t v = 0;
  for (const char c : text) {
    const auto d = static_cast<std::uint64_t>(c - '0');
    if (v > (max - d) / 10) return NumberError::too_large;
    v = 10 * v + d;
  }
  out = v;
  return NumberError::none;
}

namespace {

std::string_view trim(std::string_view s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

void csv_error(std::vector<Diagnostic>& out, const std::string& where, std::string code,
               std::string message) {
  out.push_back({Severity::error, where, std::move(code), std::move(message)});
}

}  // namespace

std::optional<std::vector<gur::fast::Config>> read_observations_csv(std::string_view text,
                                                                    const std::string& source,
                                                                    std::size_t max_rows,
                                                                    std::vector<Diagnostic>& out) {
  std::vector<gur::fast::Config> rows;
  const std::size_t before = out.size();
  bool any_data = false;
  std::size_t lineno = 0;
  std::size_t pos = 0;
  constexpr std::size_t kMaxErrors = 20;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view line =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
    ++lineno;
    const std::string where = source + ":" + std::to_string(lineno);
    if (out.size() - before >= kMaxErrors) {
      csv_error(out, where, "too_many_errors", "more errors follow; stopped reading");
      return std::nullopt;
    }
    if (line.find('\0') != std::string_view::npos) {
      csv_error(out, where + ":" + std::to_string(line.find('\0') + 1), "nul_byte",
                "a NUL byte; the observations file is text");
      continue;
    }
    if (line.size() > kMaxCsvLineBytes) {
      csv_error(out, where, "line_too_long",
                "line of " + std::to_string(line.size()) + " bytes; at most " +
                    std::to_string(kMaxCsvLineBytes));
      continue;
    }
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    std::vector<std::string_view> fields;
    std::vector<std::size_t> columns;
    std::size_t f0 = 0;
    while (true) {
      const std::size_t comma = line.find(',', f0);
      fields.push_back(
          line.substr(f0, comma == std::string_view::npos ? line.size() - f0 : comma - f0));
      columns.push_back(f0 + 1);
      if (comma == std::string_view::npos || fields.size() > 3) break;
      f0 = comma + 1;
    }
    if (!any_data && fields.size() == 3 && trim(fields[0]) == "x" && trim(fields[1]) == "y" &&
        trim(fields[2]) == "phi") {
      continue;  // the header
    }
    any_data = true;
    if (fields.size() != 3) {
      csv_error(
          out, where, "wrong_length",
          "expected 3 comma-separated numbers x,y,phi, got " +
              (fields.size() > 3 ? std::string("more than 3") : std::to_string(fields.size())) +
              " fields");
      continue;
    }
    gur::fast::Config c;
    double* dst[3] = {&c.x, &c.y, &c.phi};
    static const char* const names[3] = {"x", "y", "phi"};
    bool ok = true;
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string_view f = trim(fields[i]);
      const NumberError e = parse_number(f, *dst[i]);
      if (e != NumberError::none) {
        const std::size_t lead = fields[i].find_first_not_of(" \t\r");
        const std::size_t col = columns[i] + (lead == std::string_view::npos ? 0 : lead);
        csv_error(out, where + ":" + std::to_string(col),
                  e == NumberError::overflow ? "non_finite" : "not_finite",
                  std::string(names[i]) + ": expected a finite number, got \"" +
                      sanitize_utf8(f.substr(0, 40)) + (f.size() > 40 ? "...\"" : "\"") + " (" +
                      to_string(e) + ")");
        ok = false;
      }
    }
    if (!ok) continue;
    if (rows.size() == max_rows) {
      csv_error(out, where, "too_large", "more than " + std::to_string(max_rows) + " observations");
      return std::nullopt;
    }
    rows.push_back(c);
  }
  for (std::size_t i = before; i < out.size(); ++i) {
    if (out[i].severity == Severity::error) return std::nullopt;
  }
  return rows;
}

}  // namespace gur::io
