// Private to gur::fast: the sensing tolerance (SPEC §6) applied to one
// observation, shared by the estimator and identification
// (docs/estimator.md, "Sensing tolerance"). Not installed.
#pragma once

#include <algorithm>

#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/midrad.hpp"
#include "gur/fast/sensing.hpp"
#include "gur/fast/uncertainty.hpp"
#include "uncertainty_detail.hpp"

namespace gur::fast::detail {

/// The grown disks of SPEC §6 for a prepared contact (sensed_radius() for
/// each feature of A). At δ = 0: the contact's radii, inactive.
inline SensedRadii sensed_radii_of(const PreparedContact& p, const SensingTolerance& s) noexcept {
  SensedRadii r;
  r.eps_v = p.eps_v;
  r.eps_a = r.eps_b = r.eps_e = p.eps_e;
  if (is_zero(s)) return r;
  r.active = true;
  if (p.type == ContactType::B) {
    const SensedRadius v = sensed_radius(p.eps_v, p.vertex, s);
    r.eps_v = v.radius;
    r.excess = v.excess;
  } else {
    const SensedRadius a = sensed_radius(p.eps_e, p.a_own, s);
    const SensedRadius b = sensed_radius(p.eps_e, p.b_own, s);
    r.eps_a = a.radius;
    r.eps_b = b.radius;
    r.eps_e = std::max(a.radius, b.radius);
    r.excess = std::max(a.excess, b.excess);
    r.delta_phi = s.delta_phi;
  }
  return r;
}

/// The observation with A's grown disk (r.active): the radius of V_v ∩ E(0)
/// and the excess as a placement error of that disk.
inline void grow(ObservedContact& o, const SensedRadii& r) noexcept {
  if (o.type == ContactType::B) {
    o.eps_v = r.eps_v;
    o.vertex_err = mr::up(o.vertex_err + r.excess);
  } else {
    o.eps_e = r.eps_e;
    o.edge_err = mr::up(o.edge_err + r.excess);
  }
}

/// The bounds of V_v ∩ E(0) computed with a grown radius ε̃ ≥ ε* (the real
/// ε + ρ), ε̃ − ε* ≤ excess, whose excess already entered the placement error
/// of its disk. r* = min(ε_v, ε_e, (ε_v + ε_e − D)/2) and the normal width
/// are 1-Lipschitz in each radius, the centre ½-Lipschitz: each bound grows
/// by the excess, and the emptiness decision with two positive radii (the
/// sign of r*) is taken again with the grown bound. (With a zero radius the
/// decision compares D with ε_v + ε_e, and D's bound already holds the
/// excess.)
inline void sensed_vertex_bounds(ContactVertex& v, double excess) noexcept {
  v.radius.err = mr::up(v.radius.err + excess);
  v.estimate.err = mr::up(v.estimate.err + excess);
  v.normal_width.err = mr::up(v.normal_width.err + excess);
  if (v.region.eps_v > 0.0 && v.region.eps_e > 0.0) {
    if (v.radius.value > v.radius.err) {
      v.kind = RegionKind::nonempty;
    } else if (v.radius.value < -v.radius.err) {
      v.kind = RegionKind::empty;
    } else {
      v.kind = RegionKind::uncertain;
    }
  }
}

/// V_v ∩ E(0) of the grown observation o (grow()): type-A with different
/// endpoint radii is the tapered region of SPEC §6 (its bounds already hold
/// every radius within the excess), then sensed_vertex_bounds().
inline void sensed_vertex(const ObservedContact& o, const SensedRadii& r,
                          ContactVertex& v) noexcept {
  if (o.type == ContactType::A) {
    contact_vertex_observed(o, v, r.eps_a, r.eps_b, r.excess);
  } else {
    contact_vertex_observed(o, v);
  }
  if (v.input == InputStatus::ok) sensed_vertex_bounds(v, r.excess);
}

}  // namespace gur::fast::detail
