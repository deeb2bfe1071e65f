// Shared helpers of the gur::compare tests.
#pragma once

#include <cstdlib>
#include <string>
#include <string_view>

#include "gur/compare/crosscheck.hpp"

namespace compare_test {

/// Known violations that have been reported and await a fix where they
/// live (outside gur::compare), each with its reproducer in
/// tests/data/certify/ and a [!mayfail] test that replays it. They are
/// counted, and printed, but do not fail the campaign tests; remove the
/// entry once the fix lands (the reproducer's test then passes and stays).
///
/// None at present. The last one, β_max's uncertain hull clamped to
/// fl(π_d + 1.3e-16) = π_d < π (tests/data/certify/beta-max-hull-misses-pi.json),
/// was fixed in float/src/beta_max.cpp (the hull now reaches next_up(π_d));
/// its reproducer's test is a plain test.
inline bool known_issue(const gur::compare::Failure& /*f*/) { return false; }

/// Whether every failure of a case is a known issue or an unresolved
/// comparison (listed, not a failure), and there is one known issue.
inline bool only_known_issues(const gur::compare::CaseResult& r) {
  bool any = false;
  for (const gur::compare::Failure& f : r.failures) {
    if (f.detail.rfind("undecided", 0) == 0) continue;
    if (!known_issue(f)) return false;
    any = true;
  }
  return any;
}

/// An environment variable as a number, or the default.
inline unsigned long long env_or(const char* name, unsigned long long fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::strtoull(v, nullptr, 10) : fallback;
}

/// A readable list of a case's failures.
inline std::string describe(const gur::compare::Case& c, const gur::compare::CaseResult& r) {
  std::string s = "case " + std::to_string(c.index) + " of seed " + std::to_string(c.seed) + " (" +
                  c.generator + "), rerun: gur certify --seed " + std::to_string(c.seed) +
                  " --case " + std::to_string(c.index) + "\n";
  for (const gur::compare::Failure& f : r.failures) {
    s += "  " + std::string(gur::compare::to_string(f.quantity)) + " step " +
         std::to_string(f.step) + ": " + f.detail + "\n";
  }
  return s;
}

}  // namespace compare_test
