// A C-path (SPEC §7): the plan the controller executes, as a sequence of
// segments from a start to a goal configuration. A `free` segment is a
// straight motion through C_free from n_i to n_g; a `carc` segment is a
// C-arc (SPEC §2, (8)–(9)) over one C-item from n_i to n_g. The file form is
// gur-plan/1 (docs/plan.md; read and written by gur::io, found by
// `gur plan`). Standard library and gur::fast only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"

namespace gur::motion {

enum class SegmentKind : std::uint8_t { free, carc };

/// "free", "carc".
const char* to_string(SegmentKind k) noexcept;

/// One segment of a C-path.
struct Segment {
  SegmentKind kind = SegmentKind::free;
  /// carc: the basic contacts of the C-item's C-face (one, or several that
  /// hold together all along the item, e.g. an edge against an edge);
  /// free: empty.
  std::vector<fast::Contact> contacts;
  /// carc: the C-edges that bound the C-item at n_i's end and at n_g's end,
  /// as the basic contacts that hold there besides `contacts` (either may be
  /// empty where the arc starts or ends inside the item); free: empty.
  std::vector<fast::Contact> edge_from;
  std::vector<fast::Contact> edge_to;
  /// Where the segment starts and ends (nominal configurations).
  fast::Config n_i;
  fast::Config n_g;

  friend bool operator==(const Segment&, const Segment&) = default;
};

/// A C-path: consecutive segments (segment k's n_g is segment k+1's n_i).
struct Plan {
  std::string task;  ///< the task's name
  /// The length L that scales φ in path lengths and in v_t ((x, y, L·φ)).
  double length = 1.0;
  std::vector<Segment> segments;

  friend bool operator==(const Plan&, const Plan&) = default;
};

}  // namespace gur::motion
