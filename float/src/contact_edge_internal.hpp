// Private entry points of contact_edge.cpp for the estimator's hot path.
// Not installed, not part of the API.
#pragma once

#include "gur/fast/contact_edge.hpp"

namespace gur::fast::detail {

/// update(old, obs) written into `out` (which may not alias `old`):
/// out = update(old, obs).range, returns update(old, obs).kind. The same
/// operations as update(), without building the RangeUpdate.
RangeKind update_into(const BetaRange& old, const EdgeObservation& obs, BetaRange& out) noexcept;

/// The update of SPEC §6 for type-A under a sensing tolerance δ_φ = dphi > 0:
/// out = old ∩ D(S), S = the β' admitted by both pairs of obs and D(S) =
/// {β : [β − dphi, β + dphi] meets S}, the dilation of the intersection (not
/// the intersection of the dilations). Outer ⊇ and inner ⊆ as update_into()
/// (derivation in contact_edge.cpp). `out` may not alias `old`.
RangeKind update_into_dilated(const BetaRange& old, const EdgeObservation& obs, double dphi,
                              BetaRange& out) noexcept;

/// r.beta_e() as it is once r.observations > 0, whatever r.observations is.
Bounded beta_e_observed(const BetaRange& r) noexcept;

}  // namespace gur::fast::detail

namespace gur::fast::detail {

/// cos ψ and sin ψ of one double ψ, remembered (valid) so that a caller
/// that meets the same ψ again (bit for bit) need not call libm: the values
/// are those libm gave for that ψ, so the results are identical.
struct AngleTrig {
  bool valid = false;
  double psi = 0.0;
  double c = 1.0;
  double s = 0.0;
};

/// estimated_edge(o, beta_e, V_e) with V_e already expressed in {T} at c_o:
/// vertex_estimate_T = to_frame_T(o.c_o, V_e).p (identical results). trig_W
/// and trig_T: on entry the cos/sin remembered from an earlier call (used
/// when ψ_W + β_e, resp. ψ_T + β_e, is bit for bit the same), on return the
/// cos/sin of this call's angles (when they were computed).
EstimatedEdge estimated_edge(const ObservedContact& o, const Bounded& beta_e,
                             const BoundedPoint& vertex_estimate_W,
                             const BoundedPoint& vertex_estimate_T, AngleTrig& trig_W,
                             AngleTrig& trig_T) noexcept;

/// The estimator's estimated edge (29)–(30): ψ_W, ψ_T and the distance in
/// the edge's own frame ({W} for type-B, {T} for type-A) as estimated_edge()
/// computes them (trig_own as trig_W, resp. trig_T, above); the distance in
/// the other frame from rot = Rotation::of(φ_o) and the own frame's normal,
/// with its own bound (derivation in contact_edge.cpp), instead of a second
/// sincos. Refusals as estimated_edge(). Written into `out` (every field).
void estimated_edge(const ObservedContact& o, const Bounded& beta_e,
                    const BoundedPoint& vertex_estimate_W, const BoundedPoint& vertex_estimate_T,
                    const Rotation& rot, AngleTrig& trig_own, EstimatedEdge& out) noexcept;

}  // namespace gur::fast::detail
