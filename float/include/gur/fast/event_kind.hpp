// The kinds of partition events, shared by the float and the exact
// partition: one definition for both trees. Standard library only.
#pragma once

#include <cstdint>

namespace gur::fast {

/// What makes an orientation a candidate critical orientation (SPEC §2),
/// for the float partition (slice_partition.hpp) and the exact one
/// (gur/exact/slice_partition.hpp) alike.
enum class EventKind : std::uint8_t {
  parallel_edges,    ///< an edge of A parallel to an edge of some B_k
  concurrent_faces,  ///< three C-face lines through one point
  coincident_faces,  ///< two parallel C-face lines becoming one
  endpoint_on_face,  ///< a C-face segment's end (a vertex–vertex contact) on another C-face line
  half_turn,         ///< φ = π (t = ∞), always a breakpoint of the t-line
};
const char* to_string(EventKind k) noexcept;

}  // namespace gur::fast
