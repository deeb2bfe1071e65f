// The two halves of gur::exact::compute_partition (slice_partition.hpp):
// the algebra (slice_partition.cpp, CGAL's Algebraic_kernel_d_1) finds the
// breakpoints and a rational orientation in each interval between them; the
// C-items (slice_partition_items.cpp, CGAL-free) slice at those
// orientations and read the critical orientations and the C-items off the
// slices' piece signatures (docs/cell-partition.md §5–§6).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "gur/exact/slice_partition.hpp"
#include "gur/fast/budget.hpp"

namespace gur::exact::partition_detail {

/// The budget's stage and progress, shared by every stage of the partition
/// (the stage names are those of compute_partition's documentation).
using Progress = fast::StageProgress;

/// A place on the cyclic t-line where a slice is (or is not) computed:
/// breakpoint j at index 2j, the open interval after it at 2j + 1.
struct Station {
  bool breakpoint = false;
  bool sliced = false;  ///< a rational orientation: the slice there is computed
  HalfAngle t;
  std::map<std::string, int> count;  ///< piece signature → how many pieces show it
};

/// The breakpoints found by the algebra: bp_t[0] = ∞, then the distinct
/// candidate roots in increasing order; kinds[j − 1] the events of root j;
/// stations as above (every interval and every rational breakpoint sliced).
struct Breakpoints {
  std::vector<AlgebraicT> t;
  std::vector<std::vector<EventKind>> kinds;
  std::vector<Station> stations;
};

/// Slices at the sliced stations ("exact slices" stage), then fills in
/// out.critical, out.samples, out.items and out.stats.slices.
void partition_items(const fast::Task& task, const Slice& at_infinity, Breakpoints& bp,
                     Progress& progress, Partition& out);

}  // namespace gur::exact::partition_detail
