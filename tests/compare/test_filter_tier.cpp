// The filter tier of the cross-check (crosscheck.hpp, docs/certification.md
// §10): the reference at a low precision first, the exact path only for the
// cases it leaves undecided. Its verdicts must be the exact path's.
//
// What "the same verdict for every comparison" is checked as: per case and
// per quantity, the numbers of checks, certified, uncertain, violations,
// unresolved and soundness failures, the failures with their details, and
// the steps compared and skipped, all equal. That is per comparison: a
// filtered case has no violation, undecided comparison or failure (else it
// goes to the exact path), so each of its comparisons is certified or
// uncertain, and whether a comparison is uncertain is the float path's say
// alone; equal counts then leave no comparison with another outcome.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "compare_test_util.hpp"
#include "gur/compare/campaign.hpp"
#include "gur/compare/generators.hpp"
#include "gur/compare/report_json.hpp"

namespace cmp = gur::compare;

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

cmp::CrossCheckOptions exact_only() {
  cmp::CrossCheckOptions o;
  o.exact_only = true;
  return o;
}

cmp::CrossCheckOptions with_twin() {
  cmp::CrossCheckOptions o;
  o.interval_twin = true;
  return o;
}

// The first difference between the verdicts of two results ("" when none).
std::string verdict_difference(const cmp::CaseResult& a, const cmp::CaseResult& b) {
  for (std::size_t q = 0; q < cmp::kQuantityCount; ++q) {
    const cmp::Tally &x = a.tally[q], &y = b.tally[q];
    if (x.checks != y.checks || x.certified != y.certified || x.uncertain != y.uncertain ||
        x.violations != y.violations || x.unresolved != y.unresolved ||
        x.soundness_failures != y.soundness_failures) {
      return std::string(cmp::to_string(static_cast<cmp::Quantity>(q))) + ": tallies differ";
    }
  }
  if (a.failures.size() != b.failures.size()) return "different numbers of failures";
  for (std::size_t i = 0; i < a.failures.size(); ++i) {
    const cmp::Failure &x = a.failures[i], &y = b.failures[i];
    if (x.quantity != y.quantity || x.step != y.step || x.detail != y.detail) {
      return "failure " + std::to_string(i) + " differs: " + x.detail + " / " + y.detail;
    }
  }
  if (a.steps_compared != b.steps_compared || a.steps_skipped != b.steps_skipped) {
    return "steps compared or skipped differ";
  }
  return "";
}

// Every tally's filter count: all of its checks (filtered) or none.
bool tier_counts_consistent(const cmp::CaseResult& r) {
  if (r.interval && !r.filtered) return false;
  for (const cmp::Tally& t : r.tally) {
    if (t.filtered != (r.filtered ? t.checks : 0)) return false;
    if (t.interval != (r.interval ? t.checks : 0)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("filter tier: the reproducer and fuzz corpora get the exact path's verdicts",
          "[filter]") {
  std::vector<std::string> files;
  for (const char* dir : {GUR_TEST_DATA_DIR "/certify", GUR_TEST_DATA_DIR "/../fuzz/corpus/eval"}) {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() == ".json") files.push_back(e.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 12);
  int compared = 0;
  for (const std::string& path : files) {
    std::string error;
    const auto c = cmp::case_from_query(read_file(path), error);
    INFO(path << ": " << error);
    REQUIRE(c.has_value());
    const cmp::CaseResult f = cmp::cross_check(*c);
    const cmp::CaseResult x = cmp::cross_check(*c, exact_only());
    const cmp::CaseResult t = cmp::cross_check(*c, with_twin());
    CHECK(verdict_difference(f, x).empty());
    CHECK(verdict_difference(t, x).empty());
    CHECK(tier_counts_consistent(f));
    CHECK(tier_counts_consistent(t));
    CHECK_FALSE(x.filtered);
    ++compared;
  }
  CHECK(compared == static_cast<int>(files.size()));
}

TEST_CASE("filter tier: generated cases of every generator get the exact path's verdicts",
          "[filter]") {
  // 2 000 cases of seed 3 (100 of each generator's slot of the schedule);
  // GUR_FILTER_CASES for more, or fewer (the asan-ubsan test preset runs 600:
  // three cross-checks of each case take 3 minutes under the sanitizers).
  const std::uint64_t n = compare_test::env_or("GUR_FILTER_CASES", 2000);
  std::uint64_t filtered = 0, interval = 0, fell_through = 0, retried = 0;
  std::array<std::uint64_t, cmp::kGeneratorCount> per_generator{};
  for (std::uint64_t i = 0; i < n; ++i) {
    const cmp::Case c = cmp::generate(3, i);
    const cmp::CaseResult f = cmp::cross_check(c);
    const cmp::CaseResult x = cmp::cross_check(c, exact_only());
    const cmp::CaseResult t = cmp::cross_check(c, with_twin());
    INFO(compare_test::describe(c, x));
    REQUIRE(verdict_difference(f, x).empty());
    REQUIRE(verdict_difference(t, x).empty());
    REQUIRE(tier_counts_consistent(f));
    REQUIRE(tier_counts_consistent(t));
    REQUIRE_FALSE(x.filtered);
    REQUIRE_FALSE(f.interval);
    filtered += f.filtered ? 1 : 0;
    interval += t.interval ? 1 : 0;
    fell_through += f.filtered ? 0 : 1;
    retried += x.bits > cmp::CrossCheckOptions{}.bits ? 1 : 0;
    if (f.filtered) ++per_generator[static_cast<std::size_t>(cmp::generator_of(i))];
  }
  // The tier is not vacuous: it decides most cases, of every generator; the
  // interval twin (docs/certification.md §10.1, an option) a good part.
  CHECK(filtered >= n / 2);
  CHECK(interval >= n / 4);
  for (std::size_t g = 0; g < cmp::kGeneratorCount; ++g) {
    INFO(cmp::to_string(static_cast<cmp::Generator>(g)));
    CHECK(per_generator[g] > 0);
  }
  WARN("filter tier: " << filtered << " of " << n << " cases filtered (" << interval
                       << " by the interval twin), " << fell_through << " on the exact path ("
                       << retried << " of them needing more bits)");
}

TEST_CASE("filter tier: a report counts the tiers per quantity and keeps them through JSON",
          "[filter]") {
  cmp::Report r;
  r.seed = 3;
  r.cases = 40;
  r.shards = {0};
  for (std::uint64_t i = 0; i < 40; ++i) {
    const cmp::Case c = cmp::generate(3, i);
    r.add(c, cmp::cross_check(c, with_twin()));
  }
  const cmp::Tally all = r.total();
  CHECK(all.filtered > 0);
  CHECK(all.filtered <= all.checks);
  std::string error;
  const auto back = cmp::report_from_json(cmp::report_to_json(r), error);
  INFO(error);
  REQUIRE(back.has_value());
  for (std::size_t q = 0; q < cmp::kQuantityCount; ++q) {
    CHECK(back->quantities[q].filtered == r.quantities[q].filtered);
    CHECK(back->quantities[q].interval == r.quantities[q].interval);
  }
  CHECK(all.interval > 0);
  CHECK(all.interval <= all.filtered);
  // The text report has the column.
  CHECK(cmp::format_report(r).find("filter tier") != std::string::npos);
  CHECK(cmp::format_report(r).find("interval tier") != std::string::npos);
  // Drops a field from every tally of a JSON report.
  const auto without = [](std::string text, const std::string& field) {
    for (std::size_t at; (at = text.find("\"" + field + "\"")) != std::string::npos;) {
      std::size_t end = text.find_first_of(",}", at);
      if (text[end] == ',') {
        text.erase(at, end + 1 - at);
      } else {  // the last member: drop the comma before it
        const std::size_t comma = text.rfind(',', at);
        text.erase(comma, end - comma);
      }
    }
    return text;
  };
  // A report written before the interval twin (no "interval_tier") keeps
  // its filter counts and reads as none by the twin.
  const auto before_twin =
      cmp::report_from_json(without(cmp::report_to_json(r), "interval_tier"), error);
  INFO(error);
  REQUIRE(before_twin.has_value());
  CHECK(before_twin->total().filtered == all.filtered);
  CHECK(before_twin->total().interval == 0);
  // A report written before the tiers (neither field) reads as all exact.
  const std::string old = without(without(cmp::report_to_json(r), "interval_tier"), "filter_tier");
  const auto before = cmp::report_from_json(old, error);
  INFO(error);
  REQUIRE(before.has_value());
  CHECK(before->total().filtered == 0);
  CHECK(before->total().checks == all.checks);
  // More checks by the twin than by the whole filter is refused.
  std::string bad = cmp::report_to_json(r);
  const std::size_t at = bad.find("\"interval_tier\"", bad.find("\"quantities\""));
  REQUIRE(at != std::string::npos);
  const std::size_t colon = bad.find(':', at);
  const std::size_t end = bad.find_first_of(",}", colon);
  bad.replace(colon + 1, end - colon - 1, " 999999999999");
  CHECK_FALSE(cmp::report_from_json(bad, error).has_value());
  CHECK(error.find("interval_tier") != std::string::npos);
}
