// printf-style formatting into a std::string (g++ 12 has no <format>): the
// one strf of gur, for the messages of gur::io, gur::compare and the tables of
// the gur program.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace gur::io {

/// printf-style formatting into a std::string ("" when the format fails).
template <typename... Args>
std::string strf(const char* fmt, Args... args) {
  const int n = std::snprintf(nullptr, 0, fmt, args...);
  if (n <= 0) return {};
  std::string s(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(s.data(), s.size(), fmt, args...);
  s.resize(static_cast<std::size_t>(n));
  return s;
}

/// The strings with `sep` between consecutive ones.
inline std::string join(const std::vector<std::string>& xs, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (i) s += sep;
    s += xs[i];
  }
  return s;
}

}  // namespace gur::io
