// A certification campaign (`gur certify`): cases 0 … N−1 of a seed, or the
// shard of them with index ≡ K (mod M), each generated (generators.hpp) and
// cross-checked (crosscheck.hpp), summed into a Report. Reports of the shards
// of one campaign merge into the report of the whole campaign: the counts
// add up, the worst ratios are the maxima, and the merged report equals the
// one a single run gives (except its timing). docs/certification.md.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gur/compare/crosscheck.hpp"
#include "gur/compare/generators.hpp"
#include "gur/compare/slice_check.hpp"

namespace gur::compare {

/// Per generator: how many cases, how many had an uncertain check, how
/// many failed, and the checks themselves.
struct GeneratorTally {
  std::uint64_t cases = 0;
  std::uint64_t uncertain_cases = 0;
  std::uint64_t failed_cases = 0;
  std::uint64_t unresolved_cases = 0;
  std::uint64_t checks = 0;
  std::uint64_t uncertain_checks = 0;
  std::uint64_t steps_compared = 0;
  std::uint64_t steps_skipped = 0;
  /// Cases whose comparisons needed more than the first precision.
  std::uint64_t retried_cases = 0;

  void merge(const GeneratorTally& o);
  /// uncertain_cases / cases (0 when no case).
  double uncertain_rate() const noexcept;
};

/// One failed case of a campaign (the first kMaxReportedFailures are kept).
struct FailedCase {
  std::uint64_t index = 0;
  std::string generator;
  std::vector<Failure> failures;
};

inline constexpr std::size_t kMaxReportedFailures = 100;

/// Per family of the slice and partition cases: how many, how many had an
/// uncertain check, how many failed, and their checks.
struct SliceFamilyTally {
  std::uint64_t cases = 0;
  std::uint64_t uncertain_cases = 0;
  std::uint64_t failed_cases = 0;
  std::uint64_t checks = 0;
  std::uint64_t uncertain_checks = 0;

  void merge(const SliceFamilyTally& o) noexcept;
};

/// A failed slice or partition case: its messages ("slice.pieces: …").
struct FailedSliceCase {
  SliceCaseKind kind = SliceCaseKind::slice;
  std::uint64_t index = 0;
  SliceFamily family = SliceFamily::peg_in_hole;
  /// The slice's orientation t = tan(φ/2) ("120/4799", "inf"); empty for a
  /// partition case.
  std::string t;
  std::vector<std::string> findings;
};

/// The slice and partition cross-check of a campaign (slice_check.hpp;
/// docs/cell-partition.md §9): slice cases 0 … slice_cases − 1 and partition cases
/// 0 … partition_cases − 1 of the seed, sharded like the on-line cases.
struct SliceCampaignPart {
  /// The numbers of slice and partition cases of the whole campaign.
  std::uint64_t slice_cases = 0;
  std::uint64_t partition_cases = 0;
  /// Cases actually run.
  std::uint64_t slice_cases_run = 0;
  std::uint64_t partition_cases_run = 0;
  std::array<SliceCount, kSliceQuantityCount> quantities{};
  std::array<SliceFamilyTally, kSliceFamilyCount> families{};
  /// The first kMaxReportedFailures failed cases, by kind then index.
  std::vector<FailedSliceCase> failed;
  std::uint64_t failed_cases = 0;
  /// Timing (not deterministic): summed over merged shards, and the
  /// largest wall time; CPU time includes the forked children that run
  /// CGAL's Minkowski sums.
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;
  double max_wall_seconds = 0.0;

  /// Adds one case.
  void add(const SliceCampaignCase& c, const SliceReport& r);
  SliceCount total() const noexcept;
  bool failed_any() const noexcept;
};

/// The report of a campaign or of shards of one.
struct Report {
  std::uint64_t seed = 0;
  /// N, the number of cases of the whole campaign.
  std::uint64_t cases = 0;
  /// M, and the shards K ∈ [0, M) this report covers (all of them for a
  /// single run with M = 1, or after a complete merge).
  std::uint32_t shard_count = 1;
  std::vector<std::uint32_t> shards;
  /// Cases actually run.
  std::uint64_t cases_run = 0;
  std::array<Tally, kQuantityCount> quantities{};
  std::array<GeneratorTally, kGeneratorCount> generators{};
  std::vector<FailedCase> failed;
  /// Failed cases in total (failed holds at most kMaxReportedFailures).
  std::uint64_t failed_cases = 0;
  /// Cases with an unresolved comparison and no failure: the reference could
  /// not decide at its highest precision (its enclosures are doubles), the
  /// float claim being consistent with it. Not a failure; listed (at most
  /// kMaxReportedFailures) so that the reference can be made finer there.
  std::vector<FailedCase> unresolved;
  std::uint64_t unresolved_cases = 0;
  /// Timing (not part of the deterministic content): wall-clock and CPU
  /// seconds, summed over merged shards, and the largest wall time.
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;
  double max_wall_seconds = 0.0;
  /// The slice and partition cross-check (empty when the campaign ran no
  /// slice or partition case).
  SliceCampaignPart slices;

  /// Adds one case.
  void add(const Case& c, const CaseResult& r);
  /// Whether any violation or soundness failure (of the slice and partition
  /// cases too).
  bool failed_any() const noexcept;
  /// Totals over every quantity.
  Tally total() const noexcept;
  /// Whether every shard of the campaign is in.
  bool complete() const noexcept;
  /// What makes this report impossible as the report of its shards of its
  /// campaign, or nullopt: 1 <= M <= 2^20 shards, K distinct and below M;
  /// cases_run (and the slice and partition cases run) equal to the indices
  /// below N in those shards; per quantity certified + uncertain +
  /// violations + unresolved = checks, soundness failures at most the checks,
  /// a finite worst ratio >= 0 met in a case below N; the generators' cases
  /// adding up to cases_run, each of their counts at most its cases or
  /// checks; the failed and unresolved cases listed in the shards, below N
  /// and at most their counts; every count below 2^63 (so that adding two
  /// reports cannot wrap); timings finite and >= 0. Reports read from JSON
  /// (report_from_json) and merged reports are checked with it.
  std::optional<std::string> inconsistency() const;
  /// The counts and findings of `o`, a report of other shards of the same
  /// campaign (same seed, N, M, numbers of slice and partition cases;
  /// disjoint shards). Returns an error message
  /// (and changes nothing) when they do not belong together.
  std::optional<std::string> merge(const Report& o);
};

/// The cases a shard runs: index ≡ shard (mod shard_count).
struct CampaignOptions {
  std::uint64_t cases = 0;
  std::uint64_t seed = 1;
  std::uint32_t shard = 0;
  std::uint32_t shard_count = 1;
  CrossCheckOptions check{};
  /// Slice and partition cases (generate_slice_case), run after the on-line
  /// cases; this shard's are those with index ≡ shard (mod shard_count).
  std::uint64_t slices = 0;
  std::uint64_t partitions = 0;
  /// Threads the shard's on-line cases are spread over (0 counts as 1). The
  /// report, and the order of the observer's calls, do not depend on it:
  /// results are added in index order (run_campaign). The slice and
  /// partition cases run on the calling thread, after the on-line ones:
  /// their Minkowski checks fork, and a child forked beside other threads'
  /// children would hold their pipes open (exact/src/slice_minkowski.cpp).
  unsigned jobs = 1;
};

/// Called after every case, in index order and one call at a time whatever
/// CampaignOptions::jobs is (the CLI draws its progress and writes the
/// reproducer of each failed case from it). With jobs > 1 it runs on any
/// of the campaign's threads, while the other threads wait to add their
/// results: it must not take long.
using CaseObserver = std::function<void(const Case&, const CaseResult&, const Report&)>;

/// Called after every slice or partition case.
using SliceCaseObserver =
    std::function<void(const SliceCampaignCase&, const SliceReport&, const Report&)>;

/// Runs the campaign's shard: its on-line cases (over opt.jobs threads),
/// then its slice and partition cases. Precondition: shard < shard_count.
/// An exception of a case or of an observer stops the campaign and is
/// rethrown here once every thread has stopped.
Report run_campaign(const CampaignOptions& opt, const CaseObserver& observer = {},
                    const SliceCaseObserver& slice_observer = {});

/// The threads run_campaign runs the on-line cases on: opt.jobs (at least
/// 1), at most the shard's cases, and 1 when MPFR is not built thread-safe
/// (mpfr_buildopt_tls_p()).
unsigned campaign_threads(const CampaignOptions& opt) noexcept;

/// The report as a readable table (the `gur certify` text output).
std::string format_report(const Report& r);

/// CPU seconds used by this process so far.
double process_cpu_seconds() noexcept;

}  // namespace gur::compare
