// Which shard K/M of a campaign this process runs (`gur certify --shard`):
// given as "K/M", or "auto" / "auto/M", taken from the batch system's
// environment. docs/certification.md §7.4.
//
//   Slurm array job   K = (SLURM_ARRAY_TASK_ID − MIN) / STEP and
//                     M = (MAX − MIN) / STEP + 1 from SLURM_ARRAY_TASK_MIN,
//                     _MAX (and _STEP, default 1); without _MIN/_MAX,
//                     K = SLURM_ARRAY_TASK_ID and M = SLURM_ARRAY_TASK_COUNT.
//                     _COUNT, when present beside _MIN/_MAX, must equal M (an
//                     array that is not one range, --array=0,2,5, is
//                     refused: its shards would not cover the campaign).
//   Kubernetes        K = JOB_COMPLETION_INDEX of an Indexed Job; the Job
//   Indexed Job       does not tell its completions to the pod, so M comes
//                     from "auto/M".
//
// With "auto/M" a Slurm array must have M tasks. When both environments
// are present they must give the same K/M. Anything else (neither, a Slurm
// job that is not an array job, values that are not whole numbers or do not
// fit together) is an error naming the variables.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace gur::compare {

/// The largest number of shards of a campaign (Report::inconsistency).
inline constexpr std::uint32_t kMaxShardCount = std::uint32_t{1} << 20;

struct Shard {
  std::uint32_t k = 0;
  std::uint32_t m = 1;
  /// Where K/M came from ("SLURM_ARRAY_TASK_ID=5 of 0-7"), empty for an
  /// explicit "K/M".
  std::string source;
};

/// Looks an environment variable up: nullptr when it is not set.
using Environment = std::function<const char*(const char*)>;

/// The process's environment (std::getenv).
Environment process_environment();

/// The shard `spec` ("K/M" with 0 <= K < M <= 2^20, "auto" or "auto/M")
/// names in `env`, or the error (a sentence without the option's name).
/// `shard` is set only on success.
std::optional<std::string> resolve_shard(std::string_view spec, const Environment& env,
                                         Shard& shard);

}  // namespace gur::compare
