// The sensing tolerance of SPEC §6 in the exact reference: the grown radius
// ε + ρ, ρ = δ_p + (|q₀| + ε)·δ_φ, as a certified enclosure (|q₀| is a square
// root of the exact rational |q₀|²), and the features of a type-B contact
// with the contact vertex's disk grown to the upper end of that enclosure
// (docs/certification.md §5: how the campaign certifies the float path under
// δ against them).
#pragma once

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

}  // namespace online
}  // namespace gur::exact
