// The sensing tolerance of SPEC §6 in the exact reference: the grown radius
// ε + ρ, ρ = δ_p + (|q₀| + ε)·δ_φ, as a certified enclosure (|q₀| is a square
// root of the exact rational |q₀|²), and the features of a type-B contact
// with the contact vertex's disk grown to the upper end of that enclosure
// (docs/certification.md §5: how the campaign certifies the float path under
// δ against them), and type-A's R_β under δ (the per-endpoint grown disks and
// the dilation by δ_φ).
//
// The definitions follow float/src's layout: the grown radii and features
// (sensed_radius, sensed_features, sensed_edge) in exact/src/sensing.cpp,
// the sensed R_β (edge_observation, beta_range, dilated_beta_range) in
// exact/src/contact_edge.cpp and sensed_contact_vertex in
// exact/src/contact_vertex.cpp, each beside the paper's case.
#pragma once

#include <span>

#include "gur/exact/contact_edge.hpp"
#include "gur/exact/contact_vertex.hpp"
#include "gur/exact/numbers.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/sensing.hpp"
#include "gur/fast/task.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

/// An enclosure by doubles of ε + δ_p + (|q0| + ε)·δ_φ, from the exact
/// inputs (MPFI at the working precision of `bits`, rounded outward): lo ≤
/// the real value ≤ hi, adjacent doubles (or one) at every precision the
/// reference uses. At δ = 0 it is [ε, ε].
Enclosure sensed_radius(double eps, fast::Vec2 q0, const fast::SensingTolerance& s,
                        unsigned bits = kDefaultBits);

/// For a type-B contact: f with the contact vertex's ε replaced by
/// sensed_radius(ε_v, p_T, s).hi — the §6 model at a radius at most one
/// double above ε_v + ρ_v (type-B's R_β has no dilation, so every exact
/// function on these features is the §6 definition at that radius). f
/// itself for type-A or δ = 0.
fast::ContactFeatures sensed_features(const fast::ContactFeatures& f,
                                      const fast::SensingTolerance& s,
                                      unsigned bits = kDefaultBits);

/// A contact under δ as type-A's R_β needs it (SPEC §6): the task's
/// features (ε_e, ε_v as in the task: B's vertex is static), the radii of
/// A's edge endpoint disks placed at c_o, each the upper end of
/// sensed_radius(ε_e, endpoint, δ) (at most one double above ε_e + ρ), and
/// the dilation δ_φ. For type-B or δ = 0: eps_a = eps_b = ε_e and
/// delta_phi = 0 (type-B's R_β under δ is that of sensed_features()).
struct SensedEdge {
  fast::ContactFeatures f;
  double eps_a = 0.0;
  double eps_b = 0.0;
  double delta_phi = 0.0;
  bool active = false;  ///< type-A and δ ≠ 0
};
SensedEdge sensed_edge(const fast::ContactFeatures& f, const fast::SensingTolerance& s,
                       unsigned bits = kDefaultBits);

/// The pairs (V_a, V), (V_b, V) of one observation with the disk radii
/// ε_a + ε_v and ε_b + ε_v (the δ = 0 edge_observation when !active).
EdgeObservation edge_observation(const SensedEdge& e, const fast::Config& c_o,
                                 unsigned bits = kDefaultBits);

/// Type-A's R_β under δ, from SPEC §6: per observation the set S of β'
/// whose line meets D(V_a, ε_a), D(V_b, ε_b) and D(V, ε_v), dilated by δ_φ
/// ({β : [β − δ_φ, β + δ_φ] ∩ S ≠ ∅}), intersected with [−β_max, β_max]
/// and, over observations, with each other. When !active it is
/// beta_range(e.f, observations) itself.
///
/// The ends of a dilated set are transcendental (atan2 of an exact
/// direction ± δ_φ), so the structure (which intervals merge, which ends
/// survive, the emptiness) is decided on MPFI enclosures valid at the
/// doubles φ_o (the pair enclosures are widened for the vertex displacement
/// η): every comparison must be separated, at the working precision or
/// after up to three doublings; otherwise `decided_at_phi` is false and the
/// intervals are those of the last attempt. `verified` is false: the ends
/// are not checked against the definition by independent samples (the
/// δ = 0 reference's check), see docs/certification.md.
BetaRange beta_range(const SensedEdge& e, std::span<const fast::Config> observations,
                     unsigned bits = kDefaultBits);

/// The same set computed by the dilation method whatever δ is, for radii
/// eps_a, eps_b and the dilation delta_phi ≥ 0 given directly (at
/// eps_a = eps_b = ε_e, delta_phi = 0 the set is the δ = 0 R_β: a test
/// compares it with beta_range(f, ...)).
BetaRange dilated_beta_range(const fast::ContactFeatures& f, double eps_a, double eps_b,
                             double delta_phi, std::span<const fast::Config> observations,
                             unsigned bits = kDefaultBits);

/// Type-A's reduced region under δ (SPEC §6): V_v ∩ K, K = conv(D(V_a, ε_a)
/// ∪ D(V_b, ε_b)) the hull of the grown endpoint disks (e's radii), V_v =
/// D(V, ε_v) (B's vertex, static), all at c_o; its emptiness, the maximum
/// inscribed circle's radius r* and centre (the nearest V when several;
/// unique when ε_a ≠ ε_b), as certified enclosures.
///
/// From the definition (docs/float-uncertainty.md, "The tapered stadium"):
/// K = ∪_t D(c(t), r(t)), c(t) = V_a + t(V_b − V_a), r(t) = ε_a + t(ε_b − ε_a),
/// and the signed depth of p in K is max_t (r(t) − |p − c(t)|), so
/// r* = max_t min(ε_v, r(t), (ε_v + r(t) − D(t))/2), D(t) = |V − c(t)|,
/// attained at the two-disk lens centre of the maximizing t. With κ ≥ 0
/// after orienting (ε_a ≤ ε_b), h(t) = r(t) − D(t) is maximal at
/// t_h = clamp(t₀ + κη/(√(1 − κ²)ℓ), 0, 1) (t₀, η: V's foot parameter and
/// distance on the line, ℓ = |V_b − V_a|; K = D(V_b, ε_b) when ε_b − ε_a ≥ ℓ,
/// t_h = 1) and
///   at_vertex: max h ≥ ε_v: centre V, r* = ε_v;
///   on_edge:   D(t_h) + r(t_h) ≤ ε_v (the r-cap binds): t_c the larger root
///              of D(t) + r(t) = ε_v clamped to 1, centre c(t_c), r* = r(t_c);
///   between:   otherwise: centre V + ((D + ε_v − r)/2)·(c − V)/D at t_h,
///              r* = (ε_v + r − D)/2 (negative: the region is empty, the
///              centre the midpoint of the gap).
/// Computed with MPFI in A's frame at φ_t, V widened by η (so the enclosures
/// hold at φ_o); t_h and every quantity after it are interval extensions,
/// so an undecided comparison (which case, which end) joins the candidates'
/// enclosures: the enclosures are valid whatever the decisions, and
/// `decided` says whether kind and estimate_case are (at the working
/// precision or after up to two doublings). !e.active: the δ = 0
/// contact_vertex(e.f, c_o) in this form.
struct SensedVertex {
  InputStatus input = InputStatus::ok;
  RegionKind kind = RegionKind::empty;
  EstimateCase estimate_case = EstimateCase::between;
  bool decided = true;
  /// The circle D(centre, r*) lies in V_v and in D(c(t), r(t)) at the
  /// maximizing t, checked on the enclosures (not certainly violated).
  bool consistent = true;
  EnclosedPoint estimate;  ///< in {W}
  Enclosure radius;
};
SensedVertex sensed_contact_vertex(const SensedEdge& e, const fast::Config& c_o,
                                   unsigned bits = kDefaultBits);

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
