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

  /// Adds one case.
  void add(const Case& c, const CaseResult& r);
  /// Whether any violation or soundness failure.
  bool failed_any() const noexcept;
  /// Totals over every quantity.
  Tally total() const noexcept;
  /// Whether every shard of the campaign is in.
  bool complete() const noexcept;
  /// The counts and findings of `o`, a report of other shards of the same
  /// campaign (same seed, N, M; disjoint shards). Returns an error message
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
};

/// Called after every case (the CLI draws its progress and writes the
/// reproducer of each failed case from it).
using CaseObserver = std::function<void(const Case&, const CaseResult&, const Report&)>;

/// Runs the campaign's shard. Precondition: shard < shard_count.
Report run_campaign(const CampaignOptions& opt, const CaseObserver& observer = {});

/// The report as a readable table (the `gur certify` text output).
std::string format_report(const Report& r);

/// CPU seconds used by this process so far.
double process_cpu_seconds() noexcept;

}  // namespace gur::compare
