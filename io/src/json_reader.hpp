// The checks every gur::io document reader makes of its JSON values (the
// task format's and the plan format's): objects with their allowed and
// required keys, finite numbers, strings, names and units, indices — each
// failure a diagnostic at its JSON path (internal to gur::io).
#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gur/fast/validate.hpp"
#include "gur/io/json.hpp"

namespace gur::io::detail {

using gur::fast::Diagnostic;
using gur::fast::Severity;

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// "a", "b", "c" (each in double quotes).
inline std::string quoted_list(std::initializer_list<const char*> keys) {
  std::string s;
  for (const char* k : keys) {
    if (!s.empty()) s += ", ";
    s += "\"";
    s += k;
    s += "\"";
  }
  return s;
}

/// The diagnostics of one document, appended to `out`.
struct JsonReader {
  std::vector<Diagnostic>& out;

  void error(std::string path, const char* code, std::string message) {
    out.push_back({Severity::error, std::move(path), code, std::move(message)});
  }

  void wrong_type(const std::string& path, const std::string& expected, const Json& got) {
    error(path, "wrong_type", "expected " + expected + ", got " + describe_value(got));
  }

  // Whether j is an object; reports unknown and missing keys.
  bool object(const Json& j, const std::string& path, const std::string& what,
              std::initializer_list<const char*> allowed,
              std::initializer_list<const char*> required) {
    if (!j.is_object()) {
      wrong_type(path, what, j);
      return false;
    }
    for (const auto& [key, value] : j.items()) {
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (!known) {
        error(path_key(path, key), "unknown_key",
              "unknown key \"" + sanitize_utf8(key) + "\"; the keys allowed here are " +
                  quoted_list(allowed));
      }
    }
    for (const char* r : required) {
      if (!j.contains(r)) {
        error(path_key(path, r), "missing_key", std::string("missing required key \"") + r + "\"");
      }
    }
    return true;
  }

  // A finite number, or NaN after reporting what was found instead.
  double number(const Json& j, const std::string& path) {
    if (j.is_number()) {
      const double v = j.get<double>();
      if (std::isfinite(v)) return v;
    }
    error(path, j.is_number() ? "non_finite" : "wrong_type",
          "expected a finite number, got " + describe_value(j));
    return kNaN;
  }

  std::optional<std::string> string(const Json& j, const std::string& path) {
    if (j.is_string()) return j.get<std::string>();
    wrong_type(path, "a string", j);
    return std::nullopt;
  }

  // Text for people (a name, a unit): at most kMaxLabelBytes bytes, and no
  // control character but tab and line feed: the others (C0, DEL, C1) a
  // terminal would execute (escape sequences, carriage returns) or XML 1.0
  // cannot hold (the SVG drawings).
  std::optional<std::string> label(const Json& j, const std::string& path) {
    auto s = string(j, path);
    if (!s) return s;
    if (s->size() > kMaxLabelBytes) {
      error(path, "too_large",
            std::to_string(s->size()) + " bytes; at most " + std::to_string(kMaxLabelBytes));
      return std::nullopt;
    }
    for (std::size_t i = 0; i < s->size(); ++i) {
      const auto c = static_cast<unsigned char>((*s)[i]);
      const bool c1 = c == 0xC2 && i + 1 < s->size() &&
                      static_cast<unsigned char>((*s)[i + 1]) >= 0x80 &&
                      static_cast<unsigned char>((*s)[i + 1]) <= 0x9F;
      if ((c < 0x20 && c != '\t' && c != '\n') || c == 0x7F || c1) {
        error(path, "control_character",
              "a control character at byte " + std::to_string(i) +
                  " (only tab and line feed are allowed in a name or unit)");
        return std::nullopt;
      }
    }
    return s;
  }

  // A non-negative integer index (1.5, -1, "2" and true are refused).
  std::optional<std::uint64_t> index(const Json& j, const std::string& path) {
    if (j.is_number_unsigned()) return j.get<std::uint64_t>();
    if (j.is_number_integer() && j.get<std::int64_t>() >= 0) {
      return static_cast<std::uint64_t>(j.get<std::int64_t>());
    }
    wrong_type(path, "a non-negative integer", j);
    return std::nullopt;
  }
};

}  // namespace gur::io::detail
