// What `gur slice` prints and draws, independent of where it came from: the
// exact C-slice (gur::exact, exact builds) or the float one (gur::fast).
// Also the JSON of the float slice and float partition (docs/cell-partition.md
// §11), used by `gur slice`, `gur partition` and `gur eval`.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "common.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/slice.hpp"
#include "gur/fast/slice_partition.hpp"
#include "gur/fast/task.hpp"

#ifdef GUR_HAVE_EXACT
namespace gur::exact {
struct Slice;
}
#endif

namespace gur::cli {

/// A slice reduced to doubles and labels.
struct SliceView {
  std::string task_name;
  std::string path;  ///< "exact" or "float"
  double phi = 0.0;  ///< the orientation drawn (the exact t's φ for the exact path)
  std::string t;     ///< the exact t ("120/4799", "inf"); empty for the float path
  struct Segment {
    std::string label;
    gur::fast::ContactType type = gur::fast::ContactType::B;
    gur::fast::Vec2 a, b;
  };
  struct Piece {
    std::vector<std::string> contacts;
    std::uint32_t source = 0, target = 0;
    bool channel = false;
    bool uncertain = false;
  };
  struct Vertex {
    gur::fast::Vec2 p;
    std::vector<std::string> contacts;
    bool isolated = false;
  };
  struct Cell {
    bool left_unbounded = false, right_unbounded = false;
    double x_left = 0, x_right = 0;
    std::int32_t bottom = -1, top = -1;
    double y_bottom_left = 0, y_bottom_right = 0, y_top_left = 0, y_top_right = 0;
    std::uint32_t component = 0;
  };
  std::vector<Segment> candidates;
  std::vector<Piece> pieces;
  std::vector<Vertex> vertices;
  std::vector<Cell> cells;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> free_adjacency;
  std::size_t free_components = 0;
  std::size_t contact_components = 0;
  /// One line on the float path's certification ("certified: …",
  /// "uncertain: …", or how it compared with the exact slice).
  std::string status;
};

/// The labels of contacts ("B:A.v0-B0.e5", …), in order: the views' and the
/// JSON's spelling of a contact list.
std::vector<std::string> labels(const std::vector<gur::fast::Contact>& cs);

/// The view of a float slice at orientation phi.
SliceView view_of(const gur::fast::Task& task, const gur::fast::Slice& s, double phi);
#ifdef GUR_HAVE_EXACT
/// The view of an exact slice (status left empty).
SliceView view_of_exact(const gur::fast::Task& task, const gur::exact::Slice& s);
#endif

/// The text report of `gur slice`: C-faces, C_contact (pieces and C-edges),
/// free cells.
void print_slice(std::ostream& os, const SliceView& v);

/// What to draw: the window of {W} (default: everything, padded) and where
/// to place A (default: the C-edge deepest inside the convex hull of
/// C_contact — the bottom of a slot — or, when all are on the hull, the
/// lowest one).
struct DrawOptions {
  bool has_view = false;
  double view_x0 = 0, view_y0 = 0, view_x1 = 0, view_y1 = 0;
  bool has_at = false;
  gur::fast::Vec2 at;
  /// A path of A's reference point to draw over the slice (`gur plan --svg`),
  /// with `path_free[i]` saying whether the motion from path[i] to
  /// path[i + 1] is free (dashed) or a C-arc (solid); empty: none.
  std::vector<gur::fast::Vec2> path;
  std::vector<bool> path_free;
};

/// A self-contained SVG (viewBox, legend, labels) of A placed at a contact
/// configuration, the B_k, the candidate C-faces, the C-obstacle boundary
/// with its labels and the free cells.
std::string slice_svg(const gur::fast::Task& task, const SliceView& v, const DrawOptions& d = {});

/// The float slice as JSON: {"rotation", "rotation_err", "point_err",
/// "uncertain", "uncertain_decisions", "uncertain_cell_decisions",
/// "candidates", "vertices", "pieces", "walls", "free_cells",
/// "free_adjacency", "contact_adjacency", "free_components",
/// "contact_components"}.
OJson float_slice_json(const gur::fast::Slice& s);

/// The float partition as JSON: {"uncertain", "uncertain_decisions",
/// "breakpoints", "samples", "items", "stats"}.
OJson float_partition_json(const gur::fast::Partition& p);

/// The float C-item table with the float critical orientations, as text.
void print_float_partition(std::ostream& os, const gur::fast::Partition& p);

}  // namespace gur::cli
