// Campaigns (campaign.hpp, report_json.hpp): determinism, shards that merge
// into the report of one run, the JSON files, the reproducer queries, and
// the CI campaign itself (GUR_CERTIFY_CASES cases of seed GUR_CERTIFY_SEED;
// 20 000 of seed 1 by default, 2 000 under AddressSanitizer).
#include <catch2/catch.hpp>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "compare_test_util.hpp"
#include "gur/compare/campaign.hpp"
#include "gur/compare/generators.hpp"
#include "gur/compare/report_json.hpp"
#include "gur/fast/validate.hpp"

namespace cmp = gur::compare;
namespace fa = gur::fast;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAsan = true;
#else
constexpr bool kAsan = false;
#endif
#else
constexpr bool kAsan = false;
#endif

// The deterministic content of a report: everything but the timing.
std::string content(cmp::Report r) {
  r.wall_seconds = r.cpu_seconds = r.max_wall_seconds = 0.0;
  r.slices.wall_seconds = r.slices.cpu_seconds = r.slices.max_wall_seconds = 0.0;
  return cmp::report_to_json(r, -1);
}

// The same without the shard bookkeeping.
std::string counts(cmp::Report r) {
  r.shard_count = 1;
  r.shards = {0};
  return content(std::move(r));
}

}  // namespace

TEST_CASE("generators: a case is a function of (seed, index)", "[campaign]") {
  for (std::uint64_t i = 0; i < 40; ++i) {
    const cmp::Case a = cmp::generate(5, i), b = cmp::generate(5, i);
    INFO("case " << i);
    CHECK(a.generator == std::string(cmp::to_string(cmp::generator_of(i))));
    CHECK(a.task == b.task);
    CHECK(a.contact == b.contact);
    CHECK(a.observations == b.observations);
    CHECK(a.physical.has_value() == (a.generator == "physical"));
    CHECK(!fa::has_errors(fa::validate(a.task)));
    CHECK(fa::in_range(a.task, a.contact));
  }
  // Different seeds give different cases.
  CHECK_FALSE(cmp::generate(5, 0).task == cmp::generate(6, 0).task);
  // The schedule: 20 consecutive indices hold every generator.
  for (std::size_t g = 0; g < cmp::kGeneratorCount; ++g) {
    bool seen = false;
    for (std::uint64_t i = 100; i < 120; ++i) {
      seen = seen || cmp::generator_of(i) == static_cast<cmp::Generator>(g);
    }
    CHECK(seen);
  }
}

TEST_CASE("campaign: shards merge into the report of one run", "[campaign]") {
  cmp::CampaignOptions o;
  o.cases = 60;
  o.seed = 3;
  const cmp::Report whole = cmp::run_campaign(o);
  CHECK(whole.cases_run == 60);
  CHECK(whole.complete());
  o.shard_count = 3;
  cmp::Report merged;
  for (std::uint32_t k = 0; k < 3; ++k) {
    o.shard = k;
    const cmp::Report part = cmp::run_campaign(o);
    CHECK(part.cases_run == 20);
    // Through the JSON file, as `gur certify --merge` reads it.
    std::string error;
    const auto back = cmp::report_from_json(cmp::report_to_json(part), error);
    REQUIRE(back.has_value());
    CHECK(content(*back) == content(part));
    if (k == 0) {
      merged = *back;
      CHECK_FALSE(merged.complete());
    } else {
      CHECK_FALSE(merged.merge(*back).has_value());
    }
  }
  CHECK(merged.complete());
  CHECK(counts(merged) == counts(whole));
  // A second run is the same report.
  o.shard_count = 1;
  o.shard = 0;
  CHECK(content(cmp::run_campaign(o)) == content(whole));
}

TEST_CASE("campaign: the report and the observer's calls do not depend on the threads",
          "[campaign]") {
  // 200 cases: more than the window of 64 per thread on 2 threads, so that
  // a thread ahead of the commit waits. Two slice cases run after them.
  cmp::CampaignOptions o;
  o.cases = 200;
  o.seed = 11;
  o.slices = 2;
  o.partitions = 0;
  const auto run = [&](unsigned jobs, std::vector<std::uint64_t>& order) {
    o.jobs = jobs;
    order.clear();
    // The observer runs on any of the threads: it records, the test checks
    // afterwards (Catch2's assertions are not thread-safe).
    bool in_step = true;
    cmp::Report r = cmp::run_campaign(
        o, [&](const cmp::Case& c, const cmp::CaseResult&, const cmp::Report& rep) {
          order.push_back(c.index);
          // The report the observer sees holds exactly the cases called so far.
          in_step = in_step && rep.cases_run == order.size();
        });
    CHECK(in_step);
    return r;
  };
  std::vector<std::uint64_t> order1, order;
  const cmp::Report one = run(1, order1);
  CHECK(one.cases_run == 200);
  for (std::size_t i = 0; i < order1.size(); ++i) CHECK(order1[i] == i);
  for (const unsigned jobs : {2u, 3u}) {
    INFO(jobs << " threads");
    const cmp::Report r = run(jobs, order);
    CHECK(content(r) == content(one));
    CHECK(order == order1);
  }
  // A shard on more threads than it has cases.
  o.shard_count = 3;
  o.shard = 2;
  o.cases = 5;
  const cmp::Report s1 = run(1, order1);
  const cmp::Report s4 = run(4, order);
  CHECK(content(s4) == content(s1));
  CHECK(order == std::vector<std::uint64_t>{2});
}

TEST_CASE("campaign: an observer's exception stops every thread and reaches the caller",
          "[campaign]") {
  cmp::CampaignOptions o;
  o.cases = 100;
  o.seed = 4;
  o.jobs = 3;
  std::vector<std::uint64_t> seen;
  const auto observer = [&](const cmp::Case& c, const cmp::CaseResult&, const cmp::Report&) {
    seen.push_back(c.index);
    if (c.index == 10) throw std::runtime_error("observer stops at case 10");
  };
  CHECK_THROWS_WITH(cmp::run_campaign(o, observer), "observer stops at case 10");
  // The calls before it, in order, and none after it.
  REQUIRE(seen.size() == 11);
  for (std::size_t i = 0; i < seen.size(); ++i) CHECK(seen[i] == i);
}

TEST_CASE("campaign: merge refuses reports that do not belong together", "[campaign]") {
  cmp::CampaignOptions o;
  o.cases = 4;
  o.shard_count = 2;
  const cmp::Report a = cmp::run_campaign(o);
  cmp::Report b = a;
  CHECK(b.merge(a).has_value());  // the same shard twice
  o.seed = 99;
  o.shard = 1;
  cmp::Report c = a;
  CHECK(c.merge(cmp::run_campaign(o)).has_value());  // another seed
  std::string error;
  CHECK_FALSE(cmp::report_from_json("{\"format\": \"something else\"}", error).has_value());
  CHECK(error.find("gur-certify-report/1") != std::string::npos);
  CHECK_FALSE(cmp::report_from_json("[1, 2", error).has_value());
}

TEST_CASE("campaign: a report whose counts cannot be a campaign's is inconsistent", "[campaign]") {
  cmp::CampaignOptions o;
  o.cases = 5;
  o.shard_count = 2;
  o.shard = 1;
  o.slices = 0;
  o.partitions = 0;
  const cmp::Report genuine = cmp::run_campaign(o);
  REQUIRE_FALSE(genuine.inconsistency().has_value());
  const auto broken = [&](auto&& mutate) {
    cmp::Report r = genuine;
    mutate(r);
    std::string error;
    const bool refused = !cmp::report_from_json(cmp::report_to_json(r), error).has_value();
    return r.inconsistency().has_value() && refused;
  };
  CHECK(broken([](cmp::Report& r) { r.quantities[0].checks = ~std::uint64_t{0}; }));
  CHECK(broken([](cmp::Report& r) { r.quantities[0].certified = r.quantities[0].checks + 1; }));
  CHECK(broken([](cmp::Report& r) { ++r.cases_run; }));
  CHECK(broken([](cmp::Report& r) { r.shards = {1, 1}; }));
  CHECK(broken([](cmp::Report& r) { r.shards = {2}; }));
  CHECK(broken([](cmp::Report& r) { r.shards.clear(); }));
  CHECK(broken([](cmp::Report& r) { r.shard_count = 0; }));
  CHECK(broken([](cmp::Report& r) { ++r.generators[0].cases; }));
  CHECK(broken([](cmp::Report& r) { r.failed_cases = r.cases_run + 1; }));
  CHECK(broken([](cmp::Report& r) { r.failed.push_back({4, "random", {}}); }));
  CHECK(broken([](cmp::Report& r) { r.wall_seconds = -1.0; }));
  CHECK(broken([](cmp::Report& r) { r.quantities[1].worst_ratio = -0.5; }));
  // A merge never wraps: the sum of two counts below 2^63 fits, and the
  // next merge refuses a sum at or above it.
  cmp::Report big = genuine;
  big.quantities[0].checks = big.quantities[0].certified = (std::uint64_t{1} << 62) + 1;
  big.quantities[0].uncertain = big.quantities[0].violations = big.quantities[0].unresolved = 0;
  REQUIRE_FALSE(big.inconsistency().has_value());
  o.shard = 0;
  cmp::Report sum = cmp::run_campaign(o);
  sum.quantities[0] = big.quantities[0];
  REQUIRE_FALSE(sum.merge(big).has_value());
  CHECK(sum.inconsistency().has_value());
}

TEST_CASE("campaign: a case's gur eval query reproduces its estimator part", "[campaign]") {
  for (std::uint64_t i = 0; i < 20; ++i) {
    const cmp::Case c = cmp::generate(8, i);
    std::string error;
    const auto back = cmp::case_from_query(cmp::case_to_query(c), error);
    INFO("case " << i << ": " << error);
    REQUIRE(back.has_value());
    CHECK(back->task == c.task);
    CHECK(back->contact == c.contact);
    CHECK(back->observations == c.observations);
  }
  std::string error;
  CHECK_FALSE(cmp::case_from_query("{\"task\": 1}", error).has_value());
  CHECK_FALSE(error.empty());
}

TEST_CASE("the CI campaign: no violation, no soundness failure", "[campaign][ci]") {
  cmp::CampaignOptions o;
  o.cases = compare_test::env_or("GUR_CERTIFY_CASES", kAsan ? 2000 : 20000);
  o.seed = compare_test::env_or("GUR_CERTIFY_SEED", 1);
  std::uint64_t known = 0;
  const cmp::Report r =
      cmp::run_campaign(o, [&](const cmp::Case& c, const cmp::CaseResult& res, const cmp::Report&) {
        if (!res.failed()) return;
        if (compare_test::only_known_issues(res)) {
          ++known;
          return;
        }
        FAIL_CHECK(compare_test::describe(c, res));
      });
  std::printf("%s", cmp::format_report(r).c_str());
  if (known > 0) WARN(known << " cases failed on known issues only (compare_test_util.hpp)");
  const cmp::Tally all = r.total();
  CHECK(all.soundness_failures == 0);
  CHECK(r.failed_cases == known);
  // Unresolved comparisons are not failures (the reference's enclosures are
  // doubles, docs/certification.md), but they must stay rare.
  if (r.unresolved_cases > 0) WARN(r.unresolved_cases << " cases with unresolved comparisons");
  CHECK(all.unresolved * 10000 <= all.checks);
  // The uncertain rate of the random generator (docs/certification.md §6: below 0.1 %).
  const cmp::GeneratorTally& random =
      r.generators[static_cast<std::size_t>(cmp::Generator::random)];
  CHECK(random.cases > 0);
  CHECK(random.uncertain_rate() < 0.001);
}
