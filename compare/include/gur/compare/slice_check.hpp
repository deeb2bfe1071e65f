// The cross-check of the float C-slice and C-item list (gur::fast) against
// the exact ones (gur::exact), quantity by quantity (docs/cell-partition.md
// §9). Self-contained: it needs only the CGAL-free headers of gur::exact.
//
// Every quantity is counted per comparison as
//   certified  the float result is the exact one (same labels, same
//              combinatorics, positions and critical angles within the
//              float path's own bounds);
//   uncertain  the float path said it does not know (an uncertain slice,
//              an uncertain breakpoint, an item next to one);
//   violation  the float path claimed something the exact reference
//              refutes.
// The campaign (slice_campaign) runs the cases of docs/cell-partition.md §9.3 — the peg-in-hole,
// convex–convex pairs, non-convex objects making holes in CB, several
// static objects, random simple polygons, degenerate orientations — from a
// seed, deterministically.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gur/exact/slice.hpp"
#include "gur/exact/slice_partition.hpp"
#include "gur/fast/slice.hpp"
#include "gur/fast/slice_partition.hpp"
#include "gur/fast/task.hpp"

namespace gur::compare {

/// The quantities of the slice and partition cross-check (the rows of its
/// report; to_string gives "slice.pieces", …).
enum class SliceQuantity : std::uint8_t {
  slice_pieces,         ///< per slice: the boundary pieces, their contacts and C-edge labels
  slice_vertices,       ///< per vertex of a piece: its exact twin (same contacts) within err
  slice_cells,          ///< per free cell: bottom and top pieces, walls within x_err
  slice_free_graph,     ///< per slice: the arcs of G_free and its components
  slice_contact_graph,  ///< per slice: the arcs of G_contact and its components
  slice_minkowski,      ///< per slice: the exact boundary equals CGAL's (every strategy that ran)
  partition_critical,   ///< per critical orientation (float or exact): found, and within bounds
  partition_items,      ///< per C-item (float or exact, away from point items): matched
  count_
};
inline constexpr std::size_t kSliceQuantityCount = static_cast<std::size_t>(SliceQuantity::count_);

std::string_view to_string(SliceQuantity q) noexcept;

/// Counts of one quantity.
struct SliceCount {
  std::uint64_t checks = 0;
  std::uint64_t certified = 0;
  std::uint64_t uncertain = 0;
  std::uint64_t violations = 0;

  void merge(const SliceCount& o) noexcept;
};

/// The result of one or more comparisons: counts per quantity and the text
/// of the first violations (at most kMaxSliceMessages).
struct SliceReport {
  std::array<SliceCount, kSliceQuantityCount> counts{};
  std::vector<std::string> violations;
  std::uint64_t violation_count = 0;

  const SliceCount& operator[](SliceQuantity q) const noexcept {
    return counts[static_cast<std::size_t>(q)];
  }
  SliceCount& operator[](SliceQuantity q) noexcept { return counts[static_cast<std::size_t>(q)]; }
  void merge(const SliceReport& o);
  /// Records one check of q.
  void add(SliceQuantity q, bool certified, bool uncertain, const std::string& why = {});
  SliceCount total() const noexcept;
  bool ok() const noexcept { return violation_count == 0; }
};
inline constexpr std::size_t kMaxSliceMessages = 50;

/// The float rotation of the exact slice's rational orientation: the
/// doubles nearest its exact cosine and sine, and the width of their
/// enclosures as the bound (what fast::compute_slice needs to be compared
/// with the exact slice at exactly that orientation).
struct FloatRotation {
  fast::Rotation r;
  double err = 0.0;
};
FloatRotation float_rotation(const exact::Slice& s);

/// Compares a float slice with the exact slice at the same orientation
/// (fl computed at float_rotation(ex)). `context` prefixes every message.
SliceReport check_slice(const exact::Slice& ex, const fast::Slice& fl,
                        const std::string& context = {});
/// Computes both at t and compares; with `minkowski`, also runs CGAL's
/// Minkowski sums on the exact slice (each strategy in a child process).
SliceReport check_slice(const fast::Task& task, const exact::HalfAngle& t, bool minkowski = false,
                        const std::string& context = {});

/// Compares a float partition with the exact one of the same task.
SliceReport check_partition(const fast::Task& task, const exact::Partition& ex,
                            const fast::Partition& fl, const std::string& context = {});
/// Computes both and compares.
SliceReport check_partition(const fast::Task& task, const std::string& context = {});

/// The families of cases of the campaign.
enum class SliceFamily : std::uint8_t {
  peg_in_hole,      ///< the default task at random and at axis-aligned orientations
  convex_convex,    ///< random convex A and B (CB is the hull of the vertex differences)
  holes,            ///< a C-shaped cavity with a mouth narrower than A: a hole in CB
  several_objects,  ///< two to four random static polygons
  random_simple,    ///< random star-shaped simple polygons
  degenerate,       ///< rectilinear tasks at t ∈ {0, ±1, ∞}; random tasks at parallel-edge φ
  count_
};
inline constexpr std::size_t kSliceFamilyCount = static_cast<std::size_t>(SliceFamily::count_);
std::string_view to_string(SliceFamily f) noexcept;

struct SliceCampaignOptions {
  std::uint64_t seed = 1;
  /// Slices per family.
  std::uint64_t slices_per_family = 20;
  /// Partitions per family (each costs an exact partition, 0.1–2 s).
  std::uint64_t partitions_per_family = 1;
  /// Also run CGAL's Minkowski sums on every `minkowski_every`-th slice of a
  /// family (each strategy in a forked child: tens of ms per slice).
  bool minkowski = true;
  std::uint64_t minkowski_every = 1;
};

struct SliceCampaignReport {
  SliceReport total;
  std::array<SliceReport, kSliceFamilyCount> families{};
  double seconds = 0.0;
};

/// Runs every family: deterministic for a seed.
SliceCampaignReport slice_campaign(const SliceCampaignOptions& options);

/// The slice and partition cases of a certification campaign (`gur certify
/// --slices N --partitions P`, docs/certification.md §7): each a pure
/// function of (seed, kind, index), so that a campaign can be sharded by
/// index and any case regenerated alone. Slice case i is of family
/// i mod kSliceFamilyCount (its i / kSliceFamilyCount-th case: the peg's
/// first seven are the fixed orientations 0, 120/4799, ±1, inf, ±1/40);
/// partition case j likewise (partition 0 is the default peg-in-hole).
enum class SliceCaseKind : std::uint8_t { slice, partition };
std::string_view to_string(SliceCaseKind k) noexcept;

struct SliceCampaignCase {
  SliceCaseKind kind = SliceCaseKind::slice;
  std::uint64_t seed = 0;
  std::uint64_t index = 0;
  SliceFamily family = SliceFamily::peg_in_hole;
  fast::Task task;
  /// The orientation of a slice case (unused by a partition case).
  exact::HalfAngle t;
  /// Whether a slice case also checks the exact boundary against CGAL's
  /// Minkowski sums (every kSliceMinkowskiEvery-th case of each family).
  bool minkowski = false;
};
inline constexpr std::uint64_t kSliceMinkowskiEvery = 2;

SliceCampaignCase generate_slice_case(std::uint64_t seed, SliceCaseKind kind, std::uint64_t index);

/// "slice case 7 (holes, seed 1)": the context of the case's messages.
std::string slice_case_context(const SliceCampaignCase& c);

/// Cross-checks the case: check_slice (with CGAL's Minkowski sums when
/// c.minkowski) or check_partition.
SliceReport check_slice_case(const SliceCampaignCase& c);

/// A readable table: one row per quantity (checks, certified, uncertain,
/// violations), then one per family, then the first violations.
std::string format_slice_report(const SliceCampaignReport& r);

}  // namespace gur::compare
