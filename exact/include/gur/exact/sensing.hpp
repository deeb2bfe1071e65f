// The sensing tolerance of SPEC §6 in the exact reference: the grown radius
// ε + ρ, ρ = δ_p + (|q₀| + ε)·δ_φ, as a certified enclosure (|q₀| is a square
// root of the exact rational |q₀|²), and the features of a type-B contact
// with the contact vertex's disk grown to the upper end of that enclosure
// (docs/certification.md §5: how the campaign certifies the float path under
// δ against them), and type-A's R_β under δ (the per-endpoint grown disks and
// the dilation by δ_φ).
#pragma once

#include <span>

#include "gur/exact/contact_edge.hpp"
#include "gur/exact/numbers.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/sensing.hpp"
#include "gur/fast/task.hpp"

namespace gur::exact {
inline namespace online {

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

}  // namespace online
}  // namespace gur::exact
