// The C-items over all orientations in double precision: the float twin of
// gur::exact::compute_partition (docs/cell-partition.md §10). Standard
// library only.
//
// The events of SPEC §2 (an edge of A parallel to an edge of B; a C-face
// segment's end on another C-face line; two parallel C-face lines becoming
// one; three C-face lines through one point) are roots of polynomials in
// t = tan(φ/2) whose coefficients are computed with a priori error bounds
// (mid-rad). Their real roots are isolated in double on two charts (|t| ≤ 1
// and |1/t| ≤ 1), each root given as an enclosure: a certified simple root
// (a certified sign change on an interval where the derivative certainly
// does not vanish), a root certified to be exactly at φ ∈ {0, ±π/2, π}
// (the polynomial's value there decided exactly on floating-point
// expansions, the "exact tier"), or an uncertain region (a possible multiple
// root, or roots closer than the bounds resolve). The breakpoints are the
// overlapping enclosures merged; one float slice (gur/fast/slice.hpp) is
// computed at a sample inside each interval between them; a breakpoint is
// critical when the slices on its two sides differ; the C-items are the
// maximal runs of intervals showing the same piece signature.
//
// What the float path does not decide: what holds AT a critical
// orientation itself (the slice there is degenerate: edges along edges,
// three faces through a point). The float C-items are those of the generic
// orientations, each over the open interval between two critical
// orientations; whether an end is included, and the C-items that exist at a
// single critical orientation only (the peg's double contacts at φ = 0), are
// the exact partition's (gur::exact::compute_partition).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gur/fast/budget.hpp"
#include "gur/fast/event_kind.hpp"
#include "gur/fast/task.hpp"

namespace gur::fast {

/// An orientation that is exactly one of the axis-aligned ones, when the
/// float path proved it (the exact tier).
enum class AxisAngle : std::int8_t { none = -2, minus_half_pi = -1, zero = 0, half_pi = 1, pi = 2 };

/// A breakpoint: a cluster of event roots whose enclosures overlap. Every
/// root of the cluster lies in [lo, hi] (radians; an enclosure around π is
/// [π − a, π + b]). `phi` is a double inside [lo, hi].
struct Breakpoint {
  double phi = 0.0;
  double lo = 0.0;
  double hi = 0.0;
  /// Every root of the cluster is exactly this orientation (proved exactly).
  AxisAngle exact = AxisAngle::none;
  std::vector<EventKind> events;  ///< sorted, unique
  /// The float slices at the samples on both sides differ.
  bool critical = false;
  /// The cluster may hold more than one distinct orientation (several roots
  /// whose enclosures overlap and are not proved equal, or an uncertain
  /// region of one polynomial): an interval between them is not sampled.
  bool multiple = false;
  /// A side's slice was uncertain: `critical` is the float guess.
  bool uncertain = false;
  /// At an exact axis angle the float slice there was computed with the exact
  /// rotation: `point_known` when it was certified, `point_differs` when its
  /// pieces differ from both sides' (then the breakpoint is critical).
  bool point_known = false;
  bool point_differs = false;
};

/// A C-item of the generic orientations: the contact configurations of one
/// C-face between the same two C-edges over the open interval of
/// orientations from breakpoint `from` to breakpoint `to`, counter-clockwise
/// in φ (through φ = π when it wraps); `full_circle` when present at every
/// sampled orientation.
struct PartitionItem {
  std::vector<Contact> face;       ///< the piece's basic contact
  std::vector<Contact> edge_from;  ///< C-edge at the piece's source end
  std::vector<Contact> edge_to;    ///< C-edge at the piece's target end
  bool full_circle = false;
  std::uint32_t from = 0;  ///< index into Partition::breakpoints (unused when full_circle)
  std::uint32_t to = 0;
  double sample_phi = 0.0;  ///< an orientation at which the item is present
  /// An interval it spans had an uncertain slice, or an end is an uncertain
  /// breakpoint.
  bool uncertain = false;
};

struct PartitionStats {
  std::size_t potential_candidates = 0;  ///< basic contacts that are candidates somewhere
  std::size_t event_polynomials = 0;     ///< non-zero event polynomials solved
  std::size_t roots = 0;                 ///< root enclosures kept after the filters
  std::size_t exact_tier_calls = 0;      ///< polynomials recomputed on expansions
  std::size_t slices = 0;                ///< float slices computed
  double seconds = 0.0;
};

/// The float partition over the whole circle of orientations.
struct Partition {
  /// Every breakpoint, in counter-clockwise order starting with the one at
  /// φ = π (which always exists: the half turn).
  std::vector<Breakpoint> breakpoints;
  /// samples[k]: the orientation of the float slice inside the open interval
  /// from breakpoints[k] to breakpoints[k + 1] (cyclically).
  std::vector<double> samples;
  /// Whether the slice at samples[k] was uncertain.
  std::vector<bool> sample_uncertain;
  std::vector<PartitionItem> items;
  /// Some decision was within its bound: an uncertain sample slice, an
  /// uncertain or multiple breakpoint, an uncertain root region.
  bool uncertain = false;
  std::size_t uncertain_decisions = 0;
  PartitionStats stats;

  /// Indices of the critical breakpoints.
  std::vector<std::uint32_t> critical() const;
};

/// Computes the float partition. Precondition: a valid task (fast::validate
/// without errors).
Partition compute_partition(const Task& task);
/// The same under a budget: checked before every event polynomial, per
/// candidate contact of the pair and triple stages, per breakpoint and per
/// slice; throws BudgetExceeded (nothing partial) when the deadline passes
/// or the progress hook returns false. Stages, in order: "parallel-edge
/// events", "pair events (candidate contacts)", "endpoint events", "triple
/// events (candidate contacts)", "breakpoints", "slices".
Partition compute_partition(const Task& task, const Budget& budget);

/// The C-item table, tab-separated (docs/cell-partition.md §10.3):
///   face  edge_from  edge_to  phi_from  phi_to  from_lo  from_hi  to_lo  to_hi  status
/// with the item's open interval (phi_from, phi_to) and the enclosures of
/// its ends; status is "certified" or "uncertain".
std::string citem_table(const Partition& p);

}  // namespace gur::fast
