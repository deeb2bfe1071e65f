// The C-slice at one orientation in double precision: the float twin of
// gur::exact::compute_slice (docs/cell-partition.md §8). Standard library
// only.
//
// Every decision the float path takes — whether a contact is a candidate,
// on which side of a C-face line a point lies, whether two C-faces cross and
// in which order along a face, whether a placement overlaps B — is compared
// with an a priori error bound derived beside the code. A decision within its
// bound of a tie is not guessed: the slice says `uncertain` (and which
// candidates or pieces it concerns). Ties are exactly the degenerate
// configurations (an edge of A along an edge of B, three C-faces through one
// point, a vertex–vertex contact on a C-face), so at generic orientations the
// float slice is certified and equals the exact one; at the critical
// orientations it says uncertain.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"

namespace gur::fast {

/// A candidate C-face segment (same definition and orientation as in
/// gur::exact: CB lies locally on its left). `uncertain`: the candidacy test
/// (normal in the closed normal cone) was within its bound of a tie; such
/// contacts are kept as candidates.
struct CFaceSegment {
  Contact contact;
  Vec2 source;
  Vec2 target;
  bool uncertain = false;
};

/// A vertex of C_contact: the contacts holding there (every candidate
/// through it), sorted as fast::enumerate_contacts lists them, and a bound
/// on the distance of `p` from the exact vertex (per coordinate).
struct SliceVertex {
  Vec2 p;
  double err = 0.0;
  std::vector<Contact> contacts;
};

/// A piece of C_contact: part of one candidate between two vertices, with
/// free space on its right and CB on its left. `uncertain`: some decision
/// about this piece (its ends, its free side) was within its bound.
struct ContactPiece {
  std::uint32_t source = 0;  ///< index into Slice::vertices
  std::uint32_t target = 0;
  Contact contact;
  bool uncertain = false;
};

/// The float C-slice. When `uncertain` is false, every decision was certified
/// and the slice has the exact slice's boundary pieces, contacts and C-edge
/// labels (exact channels, which need an exact tie, never occur then).
struct Slice {
  Rotation rotation;
  double rotation_err = 0.0;  ///< bound on |c − cos φ|, |s − sin φ| of the intended φ
  double point_err = 0.0;     ///< bound on every candidate end's coordinates
  std::vector<CFaceSegment> candidates;
  std::vector<SliceVertex> vertices;
  std::vector<ContactPiece> pieces;
  bool uncertain = false;
  std::size_t uncertain_decisions = 0;
};

/// The slice at orientation φ (cos and sin from libm, within kLibmRelative).
/// Precondition: a valid task (fast::validate without errors).
Slice compute_slice(const Task& task, double phi);
/// The slice at the rotation (c, s), where |c − cos φ|, |s − sin φ| ≤
/// rotation_err for the intended φ (e.g. the rounded exact cosine and sine of
/// a rational t = tan(φ/2)).
Slice compute_slice(const Task& task, Rotation r, double rotation_err);

}  // namespace gur::fast
