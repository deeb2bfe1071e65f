// The `gur eval` queries that need the exact reference ("slice",
// "partition"). In a build without gur::exact (GUR_BUILD_EXACT=OFF) they get
// an error answer that says so.
#pragma once

#include <cstddef>

#include "gur/fast/budget.hpp"
#include "gur/fast/task.hpp"
#include "gur/io/json.hpp"
#include "gur/io/query.hpp"

namespace gur::cli {

/// Longest exact orientation t = tan(φ/2) (`"t"` of a slice query, `gur
/// slice --t`) read, in characters: a rational of two 1000-digit integers.
/// The rational nearest a double φ needs far fewer; longer ones only make
/// every exact slice predicate slower (a million digits take minutes).
inline constexpr std::size_t kMaxTChars = 2048;

/// Answers a slice or partition query; sets `exit_code` (0, or 2 for a bad
/// query or a build without the exact reference).
/// `budget` bounds the work (gur eval --max-seconds): when it runs out the
/// answer is an error with code "budget_exceeded" and `exit_code` 1.
gur::io::OrderedJson answer_exact_query(const gur::io::QueryEnvelope& env, int& exit_code,
                                        const gur::fast::Budget& budget = {});

}  // namespace gur::cli

#ifdef GUR_HAVE_EXACT
namespace gur::exact {
struct Slice;
struct Partition;
}  // namespace gur::exact

namespace gur::cli {

/// The "slice" object of a slice answer (docs/cell-partition.md §11): the
/// exact slice, the float slice at the same rational rotation ("float") and
/// their cross-check ("check"). `body` is the query's slice object (its
/// "phi" is echoed).
gur::io::OrderedJson slice_answer(const gur::fast::Task& task, const gur::exact::Slice& s,
                                  const gur::io::Json& body);

/// The "partition" object of a partition answer: the exact partition, the
/// float one ("float") and their cross-check ("check").
gur::io::OrderedJson partition_answer(const gur::fast::Task& task, const gur::exact::Partition& p,
                                      const gur::fast::Budget& budget = {});

}  // namespace gur::cli
#endif
