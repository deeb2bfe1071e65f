// The cell partition of C_contact over all orientations: critical
// orientations as exact real algebraic numbers in t = tan(φ/2), one rational
// sample between consecutive ones, and the C-items (SPEC §2;
// docs/cell-partition.md §5–§6). CGAL-free header; the algebra (CGAL's
// Algebraic_kernel_d_1 with MPFI) stays in exact/src/slice_partition.cpp.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "gur/exact/slice.hpp"
#include "gur/fast/budget.hpp"
#include "gur/fast/event_kind.hpp"
#include "gur/fast/task.hpp"

namespace gur::exact {

/// A real algebraic orientation t = tan(φ/2), or t = ∞ (φ = π).
/// Exactly: the unique root of `polynomial` (integer coefficients, constant
/// term first, square-free) in the open interval ]lo, hi[; when `rational`,
/// t equals `value` and lo = hi = value. Approximately: `t` and `phi`.
struct AlgebraicT {
  bool infinite = false;
  bool rational = false;
  Rational value;
  std::vector<std::string> polynomial;
  Rational lo;
  Rational hi;
  double t = 0.0;    ///< ±∞ when infinite
  double phi = 0.0;  ///< 2·atan(t) in (−π, π]; π when infinite

  /// "inf", the rational ("3/4"), or "root of 1 + 0*t - 2*t^2 in ]7/10, 5/7[".
  std::string str() const;
};

/// What makes an orientation a candidate critical orientation (SPEC §2):
/// the float tree's enum (gur/fast/event_kind.hpp), one definition for
/// both trees; its names are fast::to_string(EventKind).
using fast::EventKind;

/// An orientation where the combinatorial structure of C_contact changes:
/// the signatures of the slice's pieces differ between the two sides, or at
/// the orientation itself (computed exactly when t is rational).
struct CriticalOrientation {
  AlgebraicT t;
  std::vector<EventKind> events;  ///< the events that have a root here, sorted, unique
};

/// A C-item: the contact configurations of one C-face between the same two
/// C-edges over an interval of orientations. The interval runs
/// counter-clockwise in φ from `from` to `to` (through φ = π when it wraps);
/// its ends are included when `from_closed` / `to_closed`. `from == to`
/// with both closed: a C-item at one (rational) critical orientation only.
struct PartitionItem {
  PieceKind kind = PieceKind::boundary;
  std::vector<fast::Contact> face;       ///< the piece's basic contact(s)
  std::vector<fast::Contact> edge_from;  ///< C-edge at the piece's source end
  std::vector<fast::Contact> edge_to;    ///< C-edge at the piece's target end
  bool full_circle = false;              ///< present at every orientation (from/to unused)
  AlgebraicT from;
  AlgebraicT to;
  bool from_closed = false;
  bool to_closed = false;
  HalfAngle sample;  ///< a rational orientation at which the item is present
};

struct PartitionStats {
  std::size_t potential_candidates = 0;  ///< basic contacts that are candidates somewhere
  std::size_t event_polynomials = 0;     ///< non-zero event polynomials solved
  std::size_t candidate_roots = 0;       ///< distinct roots kept after the exact filters
  std::size_t slices = 0;                ///< exact slices computed
  double seconds = 0.0;
};

/// The partition over the whole circle of orientations.
struct Partition {
  std::vector<CriticalOrientation> critical;  ///< in order of increasing t, t = ∞ first if critical
  /// One rational orientation strictly inside each interval between
  /// consecutive critical orientations (in the same cyclic order, starting
  /// after the first critical orientation); a single sample when there is
  /// no critical orientation.
  std::vector<HalfAngle> samples;
  std::vector<PartitionItem> items;
  PartitionStats stats;
};

/// Computes the partition. Throws std::invalid_argument on an invalid task.
Partition compute_partition(const fast::Task& task);
/// The same under a budget: checked before every event polynomial, per
/// candidate contact of the pair and triple stages and per exact slice;
/// throws fast::BudgetExceeded (nothing partial) when the deadline passes or
/// the progress hook returns false. Stages, in order: "parallel-edge
/// events", "pair events (candidate contacts)", "triple events (candidate
/// contacts)", "sorting candidate roots", "exact slices".
Partition compute_partition(const fast::Task& task, const fast::Budget& budget);

/// The C-item table, one item per line, tab-separated (docs/cell-partition.md §6):
///   kind  face  edge_from  edge_to  from  to  phi_from  phi_to
/// with the interval ends written "[" / "(" and "]" / ")" for closed / open.
std::string citem_table(const Partition& p);

}  // namespace gur::exact
