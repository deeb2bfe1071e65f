// printf-style formatting into a std::string, for the messages of gur::compare.
#pragma once

#include <cstdio>
#include <string>

namespace gur::compare::detail {

template <typename... Args>
std::string strf(const char* fmt, Args... args) {
  const int n = std::snprintf(nullptr, 0, fmt, args...);
  if (n <= 0) return {};
  std::string s(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(s.data(), s.size(), fmt, args...);
  s.resize(static_cast<std::size_t>(n));
  return s;
}

}  // namespace gur::compare::detail
