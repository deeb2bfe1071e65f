// The second opinion on the exact C-slice: CGAL's own Minkowski sums of
// B_k and −R(φ)A (docs/cell-partition.md §4). The boundary of the closure of
// CB(φ) computed by compute_slice must equal the boundary of the union over
// k of minkowski_sum_2(B_k, −R(φ)A) by every strategy. CGAL 5.5.1's reduced
// convolution can drop a hole (CGAL issue 5830, fixed in 5.6); when the
// strategies disagree, the check says which, and how.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "gur/exact/slice.hpp"
#include "gur/fast/task.hpp"

namespace gur::exact {

enum class MinkowskiStrategy : unsigned char {
  reduced_convolution,        ///< minkowski_sum_by_reduced_convolution_2 (CGAL's default)
  full_convolution,           ///< minkowski_sum_by_full_convolution_2
  vertical_decomposition,     ///< minkowski_sum_2 with Polygon_vertical_decomposition_2
  small_side_angle_bisector,  ///< minkowski_sum_2 with Small_side_angle_bisector_decomposition_2
  convex_hull,                ///< convex hull of the vertex differences (A and every B_k convex)
};
std::string_view to_string(MinkowskiStrategy s) noexcept;

/// A maximal straight stretch of a boundary: the union of all boundary
/// segments on one supporting line, split only where the union has gaps.
/// This canonical form makes two boundaries comparable exactly whatever
/// vertices they put on a straight run.
struct BoundarySegment {
  Point a;  ///< the smaller end (by x, or by y on a vertical line)
  Point b;
  friend bool operator==(const BoundarySegment&, const BoundarySegment&) = default;
};

struct StrategyResult {
  MinkowskiStrategy strategy = MinkowskiStrategy::reduced_convolution;
  bool applicable = true;  ///< false: convex_hull on a non-convex task (not run)
  bool agrees = false;     ///< same boundary as the slice, exactly
  /// CGAL failed: crashed (CGAL 5.5.1's full convolution can segfault on
  /// non-convex inputs), threw, or ran out of time. Each strategy runs in a
  /// child process so that a crash is reported, not inherited; `failure`
  /// says how ("signal 11 (Segmentation fault)", an exception's text, "timeout").
  bool failed = false;
  std::string failure;
  std::size_t polygons = 0;              ///< polygons with holes in CGAL's union
  std::size_t holes = 0;                 ///< holes in CGAL's union
  std::vector<BoundarySegment> missing;  ///< on the slice's boundary, not on this one's
  std::vector<BoundarySegment> extra;    ///< on this one's boundary, not on the slice's
  double seconds = 0.0;                  ///< wall time of the strategy (including the union)
};

struct MinkowskiCheck {
  HalfAngle t;
  /// The boundary of the closure of CB(φ) from the slice: its `boundary`
  /// pieces (channels and isolated contact points are not part of it).
  std::vector<BoundarySegment> slice_boundary;
  std::size_t slice_holes = 0;  ///< bounded components of the free interior
  std::vector<StrategyResult> strategies;

  bool all_agree() const noexcept;
  /// One line per strategy: "reduced_convolution: agrees (1 polygon, 2 holes)",
  /// "...: DISAGREES, 3 missing, 0 extra segments (1 polygon, 1 hole; slice: 2 holes)"
  /// or "...: FAILED (signal 11 (Segmentation fault))".
  std::string summary() const;
};

struct MinkowskiOptions {
  /// Run each strategy in a forked child process (POSIX) so that a CGAL
  /// crash is reported instead of taking the caller down.
  bool isolate = true;
  double timeout_seconds = 120.0;  ///< per strategy, when isolated
};

/// Runs every applicable strategy at the slice's orientation and compares.
MinkowskiCheck check_minkowski(const fast::Task& task, const Slice& slice,
                               const MinkowskiOptions& options = {});
/// As above, computing the slice at t first.
MinkowskiCheck check_minkowski(const fast::Task& task, const HalfAngle& t,
                               const MinkowskiOptions& options = {});

/// CGAL's Minkowski sums of the B_k and −R(φ)A by one strategy, united over
/// k, on inputs converted once (exact rationals, CGAL polygons): what
/// benchmarks/bench_slice.cpp times against the slices. Not isolated — a
/// strategy that crashes on an input (CGAL 5.5.1's full convolution, §4)
/// takes the caller down — and not compared with anything.
class MinkowskiSum {
 public:
  /// Throws std::invalid_argument on an invalid task.
  MinkowskiSum(const fast::Task& task, const HalfAngle& t);
  ~MinkowskiSum();
  MinkowskiSum(MinkowskiSum&&) noexcept;
  MinkowskiSum& operator=(MinkowskiSum&&) noexcept;
  MinkowskiSum(const MinkowskiSum&) = delete;
  MinkowskiSum& operator=(const MinkowskiSum&) = delete;

  /// Runs the strategy (convex_hull: the hull of the vertex differences,
  /// meaningful only for convex inputs) and returns the number of edges of
  /// the union's boundary.
  std::size_t run(MinkowskiStrategy s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The canonical maximal segments of a set of segments (exact).
std::vector<BoundarySegment> canonical_boundary(const std::vector<BoundarySegment>& segments);

}  // namespace gur::exact
