// Private helpers shared by the C-space sources (cface.cpp, cedge.cpp,
// carc.cpp). Not installed, not part of the API.
#pragma once

#include <cmath>

#include "gur/fast/cspace.hpp"
#include "gur/fast/geometry.hpp"

namespace gur::fast::detail {

/// Finite and within ±kMaxMagnitude.
bool finite_in_range(double v) noexcept;
bool finite_in_range(Vec2 p) noexcept;

/// (cos φ, sin φ) for the double φ: exactly (1, 0) at φ = 0, (1, φ) for
/// 0 < |φ| < kTinyAngle, libm otherwise; each component within
/// kLibmRelative of the real value (see cface.cpp).
Rotation rotation_of(double phi) noexcept;

/// rotation_of(φ) from Rotation::of(φ) (the libm values), without libm.
Rotation face_rotation(const Rotation& libm_rotation, double phi) noexcept;

/// atan2(n.y, n.x) of one normal n, remembered (valid) so that a caller
/// that meets the same normal again (bit for bit) need not call libm.
struct NormalAngle {
  bool valid = false;
  Vec2 normal;
  double psi = 0.0;
};

/// cface(g, φ, input) with r = rotation_of(φ) given (identical results).
/// memo: on entry an earlier face normal and its ψ (used when this face's
/// normal is bit for bit the same), on return this face's (when computed).
CFace cface(const ContactGeometry& g, double phi, const Rotation& r, const GeometryError& input,
            NormalAngle& memo) noexcept;

/// cface(g, φ, r, input, memo) for a geometry the caller has found
/// is_valid() (not tested again; identical results).
CFace cface_of_valid(const ContactGeometry& g, double phi, const Rotation& r,
                     const GeometryError& input, NormalAngle& memo) noexcept;

/// cface(g, φ, input) without ψ_W (psi = 0 ± ∞, no atan2), for the C-edges
/// and C-arcs, which use the normal, d_f and their derivatives only; every
/// other field is cface()'s bit for bit.
CFace cface_without_psi(const ContactGeometry& g, double phi, const Rotation& r,
                        const GeometryError& input) noexcept;

/// rotation_of(φ), or the identity when φ is not finite (then every C-face
/// is invalid_input and the rotation is not read).
inline Rotation face_rotation_of(double phi) noexcept {
  return std::isfinite(phi) ? rotation_of(phi) : Rotation{};
}

/// cedge(gi, gj, φ, ei, ej) from already computed faces fi = cface(gi, φ, ei)
/// and fj = cface(gj, φ, ej), so a C-item computes its own face once.
CEdge cedge_of(const ContactGeometry& gi, const CFace& fi, const GeometryError& ei,
               const ContactGeometry& gj, const CFace& fj, const GeometryError& ej) noexcept;

}  // namespace gur::fast::detail
