#include "options.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <limits>
#include <string>

#include "gur/io/format.hpp"
#include "gur/io/text.hpp"

namespace gur::cli {

using io::strf;

namespace {

using gur::io::NumberError;

std::string shown(const std::string& s) {
  return "\"" + (s.size() > 40 ? s.substr(0, 40) + "..." : s) + "\"";
}

std::string refusal(const std::string& value, const char* expected, NumberError e) {
  return "expected " + std::string(expected) + ", got " + shown(value) + " (" +
         gur::io::to_string(e) + ")";
}

// Signed integers: an optional '-' and a count.
NumberError parse_signed(const std::string& s, std::int64_t& out) {
  const bool neg = !s.empty() && s.front() == '-';
  std::uint64_t mag = 0;
  const auto limit =
      static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) + (neg ? 1u : 0u);
  const NumberError e = gur::io::parse_count(std::string_view(s).substr(neg ? 1 : 0), limit, mag);
  if (e != NumberError::none) return e == NumberError::negative ? NumberError::syntax : e;
  out = neg ? (mag == 0 ? 0 : -static_cast<std::int64_t>(mag - 1) - 1)
            : static_cast<std::int64_t>(mag);
  return NumberError::none;
}

CLI::Validator unsigned_value() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::uint64_t v = 0;
        const NumberError e = gur::io::parse_count(s, std::numeric_limits<std::uint64_t>::max(), v);
        if (e != NumberError::none) return refusal(s, "a whole number >= 0", e);
        s = std::to_string(v);
        return {};
      },
      "", "gur-unsigned");
}

CLI::Validator signed_value() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::int64_t v = 0;
        const NumberError e = parse_signed(s, v);
        if (e != NumberError::none) return refusal(s, "a whole number", e);
        s = std::to_string(v);
        return {};
      },
      "", "gur-signed");
}

CLI::Validator number_value() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0;
        const NumberError e = gur::io::parse_number(s, v);
        if (e != NumberError::none) return refusal(s, "a finite number", e);
        // CLI11 reads with strtold and rounds to double: the exact
        // hexadecimal form of v reads back as v, bit for bit.
        s = strf("%a", v);
        return {};
      },
      "", "gur-number");
}

CLI::Validator non_empty() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        return s.empty() ? std::string("expected a value, got an empty one") : std::string();
      },
      "", "gur-non-empty");
}

void harden(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    if (opt->get_type_size_max() == 0) continue;  // a flag
    const std::string type = opt->get_type_name();
    if (type == "UINT") {
      opt->check(unsigned_value());
    } else if (type == "INT") {
      opt->check(signed_value());
    } else if (type == "FLOAT") {
      opt->check(number_value());
    } else {
      opt->check(non_empty());
    }
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) harden(*sub);
}

}  // namespace

void harden_options(CLI::App& app) { harden(app); }

bool parse_number_list(std::string_view text, std::size_t n, std::vector<double>& out) {
  out.clear();
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = text.find(',', pos);
    const std::string_view item =
        text.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
    double v = 0;
    if (out.size() == n || gur::io::parse_number(item, v) != NumberError::none) return false;
    out.push_back(v);
    if (comma == std::string_view::npos) return out.size() == n;
    pos = comma + 1;
  }
}

CLI::Validator at_most(std::uint64_t max) {
  return CLI::Validator(
      [max](std::string& s) -> std::string {
        std::uint64_t v = 0;
        const NumberError e = gur::io::parse_count(s, max, v);
        if (e == NumberError::too_large) return "at most " + std::to_string(max) + ", got " + s;
        if (e != NumberError::none) return refusal(s, "a whole number >= 0", e);
        return {};
      },
      "<= " + std::to_string(max), "gur-at-most");
}

CLI::Validator count_within(std::uint64_t lo, std::uint64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        std::uint64_t v = 0;
        const NumberError e = gur::io::parse_count(s, std::numeric_limits<std::uint64_t>::max(), v);
        if (e != NumberError::none) return refusal(s, "a whole number >= 0", e);
        if (v < lo || v > hi) {
          return "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                 "], got " + s;
        }
        return {};
      },
      "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", "gur-count-within");
}

CLI::Validator int_within(std::int64_t lo, std::int64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        std::int64_t v = 0;
        const NumberError e = parse_signed(s, v);
        if (e != NumberError::none) return refusal(s, "a whole number", e);
        if (v < lo || v > hi) {
          return "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                 "], got " + s;
        }
        return {};
      },
      "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", "gur-int-within");
}

CLI::Validator number_within(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        double v = 0;
        const NumberError e = gur::io::parse_number(s, v);
        if (e != NumberError::none) return refusal(s, "a finite number", e);
        if (!(v >= lo && v <= hi)) {
          return strf("expected a number in [%g, %g], got ", lo, hi) + shown(s);
        }
        return {};
      },
      strf("in [%g, %g]", lo, hi), "gur-number-within");
}

CLI::Validator positive_at_most(double hi) {
  return CLI::Validator(
      [hi](std::string& s) -> std::string {
        double v = 0;
        const NumberError e = gur::io::parse_number(s, v);
        if (e != NumberError::none) return refusal(s, "a finite number", e);
        if (!(v > 0.0 && v <= hi))
          return strf("expected a positive number at most %g, got ", hi) + shown(s);
        return {};
      },
      strf("in (0, %g]", hi), "gur-positive");
}

}  // namespace gur::cli
