// The slice and partition part of a certification campaign (`gur certify
// --slices N --partitions P`): its cases are functions of (seed, kind,
// index), its shards merge into the report of one run (through the JSON
// files), its failures fail the report and survive the files, and its
// reproducers are gur eval queries that regenerate the case.
#include <catch2/catch.hpp>

#include <string>

#include "gur/compare/campaign.hpp"
#include "gur/compare/report_json.hpp"
#include "gur/compare/slice_check.hpp"
#include "gur/fast/validate.hpp"

namespace cmp = gur::compare;
namespace fa = gur::fast;
using cmp::SliceCaseKind;

namespace {

// The deterministic content of a report (no timing, no shard bookkeeping).
std::string content(cmp::Report r) {
  r.wall_seconds = r.cpu_seconds = r.max_wall_seconds = 0.0;
  r.slices.wall_seconds = r.slices.cpu_seconds = r.slices.max_wall_seconds = 0.0;
  r.shard_count = 1;
  r.shards = {0};
  return cmp::report_to_json(r, -1);
}

cmp::Report through_json(const cmp::Report& r) {
  std::string error;
  const auto back = cmp::report_from_json(cmp::report_to_json(r), error);
  INFO(error);
  REQUIRE(back.has_value());
  return *back;
}

}  // namespace

TEST_CASE("slice cases: a case is a function of (seed, kind, index)", "[slice_check][campaign]") {
  for (std::uint64_t i = 0; i < 18; ++i) {
    for (const auto kind : {SliceCaseKind::slice, SliceCaseKind::partition}) {
      INFO("case " << i << " " << cmp::to_string(kind));
      const cmp::SliceCampaignCase a = cmp::generate_slice_case(7, kind, i);
      const cmp::SliceCampaignCase b = cmp::generate_slice_case(7, kind, i);
      CHECK(a.family == static_cast<cmp::SliceFamily>(i % cmp::kSliceFamilyCount));
      CHECK(a.task == b.task);
      CHECK(a.t == b.t);
      CHECK(a.minkowski == b.minkowski);
      CHECK(!fa::has_errors(fa::validate(a.task)));
    }
  }
  // The peg-in-hole's first slice case is φ = 0; its first partition case
  // is the default task itself.
  CHECK(cmp::generate_slice_case(3, SliceCaseKind::slice, 0).t == gur::exact::HalfAngle::of("0"));
  CHECK(cmp::generate_slice_case(3, SliceCaseKind::partition, 0).task == fa::default_task());
  // Seeds differ.
  CHECK_FALSE(cmp::generate_slice_case(1, SliceCaseKind::slice, 1).task ==
              cmp::generate_slice_case(2, SliceCaseKind::slice, 1).task);
}

TEST_CASE("slice cases: shards merge into the report of one run", "[slice_check][campaign]") {
  cmp::CampaignOptions o;
  o.seed = 11;
  o.cases = 6;
  o.slices = 14;
  o.partitions = 2;
  const cmp::Report one = cmp::run_campaign(o);
  CHECK(!one.failed_any());
  CHECK(one.slices.slice_cases_run == 14);
  CHECK(one.slices.partition_cases_run == 2);
  CHECK(one.slices.total().checks > 0);
  CHECK(
      one.slices.quantities[static_cast<std::size_t>(cmp::SliceQuantity::slice_minkowski)].checks >
      0);
  CHECK(
      one.slices.quantities[static_cast<std::size_t>(cmp::SliceQuantity::partition_items)].checks >
      0);
  CHECK(cmp::format_report(one).find("slice.pieces") != std::string::npos);

  o.shard_count = 3;
  cmp::Report merged;
  for (std::uint32_t k = 0; k < 3; ++k) {
    o.shard = k;
    const cmp::Report part = through_json(cmp::run_campaign(o));
    if (k == 0) {
      merged = part;
    } else {
      const auto e = merged.merge(part);
      INFO(e.value_or(""));
      REQUIRE_FALSE(e.has_value());
    }
  }
  CHECK(merged.complete());
  CHECK(content(merged) == content(one));

  // A shard of a campaign with other slice counts does not belong.
  cmp::CampaignOptions other = o;
  other.shard = 1;
  other.slices = 13;
  other.cases = 0;
  other.partitions = 0;
  cmp::CampaignOptions zero = other;
  zero.shard = 0;
  zero.slices = 14;
  cmp::Report a = cmp::run_campaign(zero);
  const std::string before = content(a);
  CHECK(a.merge(cmp::run_campaign(other)).has_value());
  CHECK(content(a) == before);
}

TEST_CASE("slice cases: a failure fails the report and survives the JSON file",
          "[slice_check][campaign]") {
  cmp::Report r;
  r.seed = 1;
  r.slices.slice_cases = 3;
  // Shard 2 of 3: of the 3 slice cases, it runs case 2 alone (a report
  // read back must be consistent, Report::inconsistency).
  r.shard_count = 3;
  r.shards = {2};
  const cmp::SliceCampaignCase c = cmp::generate_slice_case(1, SliceCaseKind::slice, 2);
  cmp::SliceReport bad;
  bad.add(cmp::SliceQuantity::slice_pieces, true, false);
  bad.add(cmp::SliceQuantity::slice_vertices, false, false, "a vertex out of its bound");
  REQUIRE_FALSE(bad.ok());
  r.slices.add(c, bad);
  CHECK(r.failed_any());
  CHECK(r.total().violations == 0);  // the on-line rows are untouched
  const cmp::Report back = through_json(r);
  CHECK(back.failed_any());
  REQUIRE(back.slices.failed.size() == 1);
  CHECK(back.slices.failed[0].index == 2);
  CHECK(back.slices.failed[0].family == c.family);
  CHECK(back.slices.failed[0].t == c.t.str());
  CHECK(back.slices.failed[0].findings ==
        std::vector<std::string>{"slice.vertices: a vertex out of its bound"});
  CHECK(content(back) == content(r));
  CHECK(cmp::report_to_json(r).find("\"result\": \"failed\"") != std::string::npos);

  // A report written before the slice part existed reads with no slice case.
  cmp::Report empty;  // a campaign of no case, shard 0 of 1
  empty.shards = {0};
  std::string old = cmp::report_to_json(empty);
  const auto at = old.find("\"slices\"");
  const auto end = old.rfind("\"timing\"");  // the report's own, after the slices'
  REQUIRE(at != std::string::npos);
  REQUIRE(end != std::string::npos);
  old.erase(at, end - at);
  std::string error;
  const auto o = cmp::report_from_json(old, error);
  INFO(error);
  REQUIRE(o.has_value());
  CHECK(o->slices.slice_cases == 0);
  CHECK_FALSE(o->failed_any());
}

TEST_CASE("slice cases: the reproducer query regenerates the case", "[slice_check][campaign]") {
  for (const auto kind : {SliceCaseKind::slice, SliceCaseKind::partition}) {
    for (std::uint64_t i = 0; i < 6; ++i) {
      const cmp::SliceCampaignCase c = cmp::generate_slice_case(5, kind, i);
      std::string error;
      const auto back = cmp::slice_case_from_query(cmp::slice_case_to_query(c), error);
      INFO(error);
      REQUIRE(back.has_value());
      CHECK(back->kind == kind);
      CHECK(back->task == c.task);
      if (kind == SliceCaseKind::slice) CHECK(back->t == c.t);
    }
  }
  std::string error;
  CHECK_FALSE(cmp::slice_case_from_query(R"({"task": {}, "slice": {"phi": 1, "t": "0"}})", error));
  const std::string peg =
      cmp::slice_case_to_query(cmp::generate_slice_case(1, SliceCaseKind::slice, 0));
  std::string both = peg;
  both.replace(both.find("\"t\": \"0\""), 8, "\"t\": \"0\", \"phi\": 0");
  CHECK_FALSE(cmp::slice_case_from_query(both, error));
  CHECK(error.find("slice") != std::string::npos);
}
