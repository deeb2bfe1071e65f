// Private entry points of uncertainty.cpp and contact_vertex.cpp for the
// estimator's hot path: the same functions with the rotation of φ_o computed
// once by the caller, or without the checks their caller already made.
// Not installed, not part of the API.
//
// Each takes rot = Rotation::of(c.phi) (the libm cos and sin of the double
// φ_o) and gives bit for bit the result of its public twin.
#pragma once

#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/uncertainty.hpp"

namespace gur::fast::detail {

/// placed_point(c, p_T).
BoundedPoint placed_point(const Config& c, const Rotation& rot, Vec2 p_T) noexcept;

/// observe_contact(p, c_o) (rot is not read when c_o is refused).
ObservedContact observe_contact(const PreparedContact& p, const Config& c_o,
                                const Rotation& rot) noexcept;

/// to_frame_T(c, p_W).
PointInT to_frame_T(const Config& c, const Rotation& rot, const BoundedPoint& p_W) noexcept;

/// to_frame_T(c, p_W).p alone: the point and its bound, without the polar
/// form (no hypot, no atan2).
BoundedPoint to_frame_T_point(const Config& c, const Rotation& rot,
                              const BoundedPoint& p_W) noexcept;

/// The polar form (h, γ) of a point p_T = to_frame_T_point(c, rot, p_W)
/// with its bounds: polar_form(to_frame_T_point(c, rot, p_W)) is bit for bit
/// to_frame_T(c, rot, p_W), refused inputs included (p_T = 0 with a +∞
/// bound gives h = γ = 0 with +∞ bounds).
PointInT polar_form(const BoundedPoint& p_T) noexcept;

/// out = contact_vertex(o) bit for bit, for an o returned by
/// observe_contact(): only the placed points and their bounds are checked
/// (the features copied from the prepared contact were checked by
/// prepare_contact()), and the result is written in place.
/// With eps_a ≠ eps_b (type-A under δ, SPEC §6; o.eps_e = max(eps_a,
/// eps_b)): the tapered region conv(D(a, eps_a) ∪ D(b, eps_b)) of
/// VertexRegion::tapered, the real radii within radius_err below them.
void contact_vertex_observed(const ObservedContact& o, ContactVertex& out, double eps_a = 0.0,
                             double eps_b = 0.0, double radius_err = 0.0) noexcept;

}  // namespace gur::fast::detail
