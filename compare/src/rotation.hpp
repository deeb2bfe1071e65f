// Certified rotations of enclosed vectors, with MPFR's correctly rounded
// sine and cosine at 256 bits: the tightened reference for the modified
// C-face's normal and the modified C-edge's determinant
// (docs/certification.md, "Tightening"). Results are FineEnclosures (ends
// as double-double sums), since a modified normal can be closer to ±1 or 0
// than adjacent doubles resolve.
#pragma once

#include "gur/compare/check.hpp"
#include "gur/exact/numbers.hpp"

namespace gur::compare::detail {

struct FinePoint {
  FineEnclosure x;
  FineEnclosure y;
};

/// An enclosure of R(φ + β)·n for every β in `beta` and every n in the box
/// `n` (φ a double, taken exactly; |φ| and |β| below 2²⁰).
FinePoint rotated(const exact::EnclosedPoint& n, double phi, const exact::Enclosure& beta);

/// An enclosure of a × b (the z component) for every a, b in the boxes.
FineEnclosure cross(const FinePoint& a, const exact::EnclosedPoint& b);

/// The double enclosure holding a fine one (ends rounded outward).
exact::Enclosure coarse(const FineEnclosure& f);
exact::EnclosedPoint coarse(const FinePoint& p);

/// a ∩ b; `disjoint` says whether it is empty (then a is returned).
exact::Enclosure intersect(const exact::Enclosure& a, const exact::Enclosure& b, bool& disjoint);
exact::EnclosedPoint intersect(const exact::EnclosedPoint& a, const exact::EnclosedPoint& b,
                               bool& disjoint);

}  // namespace gur::compare::detail
