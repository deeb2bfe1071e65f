// The checks every gur option value passes before CLI11 converts it
// (docs/limits.md, "Options"). CLI11 alone reads integers with strtoull in
// base 0 ("-1" wraps to 2⁶⁴−1, "010" is octal, "0x10" hex, overflow
// saturates) and floating-point values with strtold ("nan", "inf", hex
// floats, a long-double rounding), and takes an empty value as 0.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace gur::cli {

/// Adds to every option of `app` and of its subcommands, recursively, that
/// takes a value: the value is not empty; an unsigned integer is decimal
/// digits only and fits 64 bits; a signed one the same with an optional
/// '-'; a floating-point value is a JSON number (the grammar of the task
/// and query files and of the CSV reader) within the range of a double,
/// handed to CLI11 as its exact hexadecimal form. Call after every option
/// was declared.
void harden_options(CLI::App& app);

/// "a,b,…" as exactly n JSON numbers (gur::io::parse_number) separated by
/// commas, nothing more: the value of --view, --at, --sensing.
bool parse_number_list(std::string_view text, std::size_t n, std::vector<double>& out);

/// A check of an unsigned option: at most `max`, and within [lo, hi].
CLI::Validator at_most(std::uint64_t max);
CLI::Validator count_within(std::uint64_t lo, std::uint64_t hi);

/// A check of a signed integer option: within [lo, hi].
CLI::Validator int_within(std::int64_t lo, std::int64_t hi);

/// A check of a floating-point option: within [lo, hi] (a JSON number).
CLI::Validator number_within(double lo, double hi);

/// A check of a floating-point option: positive and at most `hi`.
CLI::Validator positive_at_most(double hi);

}  // namespace gur::cli
