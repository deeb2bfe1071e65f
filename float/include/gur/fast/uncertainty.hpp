// The geometry of one observation of a basic contact (SPEC §3): the nominal
// contact vertex and contact edge placed at the observed configuration
// c_o = (x_o, y_o, φ_o), in {W}, each point with an a priori bound on its
// placement error. This is the input of β_max (beta_max.hpp), of the contact
// vertex (contact_vertex.hpp) and of the contact edge (contact_edge.hpp).
//
// Frames (SPEC §1–§3): for type-B the vertex is A's, given in {T} and placed
// by c_o, and the edge is B's, already in {W}; for type-A the edge is A's,
// placed by c_o, and the vertex is B's, in {W}. Everything here is pure,
// noexcept and allocation-free.
//
// Error bounds. Every Bounded / *_err below bounds the distance between the
// computed double and the real value of the SAME definition on the same
// double inputs (the task's coordinates and radii, the configuration's
// x_o, y_o, φ_o), with cos φ_o and sin φ_o exact: that is what the exact
// reference computes. Point errors are Euclidean distances; angle errors are
// distances on the circle (modulo 2π, or modulo π where a value is an
// orientation of a line, as said at each field). The derivations are in
// docs/float-uncertainty.md and beside the code; the model is that of
// gur/fast/bounds.hpp (u = 2⁻⁵³, libm within 2 ulps).
#pragma once

#include <cmath>
#include <cstdint>

#include "gur/fast/bounds.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"

namespace gur::fast {

/// Why an input was refused. `ok` is the only value under which results are
/// meaningful; under every other value the results are zero with +∞ bounds
/// and no NaN.
enum class InputStatus : std::uint8_t {
  ok,
  not_finite,                ///< a NaN or an infinity among the inputs
  negative_radius,           ///< an ε below zero
  tolerance_exceeds_radius,  ///< ε_te > ε_e (SPEC §3 requires ε_te ≤ ε_e)
  degenerate_edge,           ///< the two endpoints of the contact edge coincide
  out_of_range,              ///< a non-zero magnitude outside [kObservationMinMagnitude,
                             ///< kObservationMaxMagnitude]
};

/// Name of an InputStatus, for messages ("ok", "not_finite", …).
const char* to_string(InputStatus s) noexcept;

/// The magnitude range the error bounds are derived for. Every non-zero
/// input coordinate, radius and angle must lie in [kObservationMinMagnitude,
/// kObservationMaxMagnitude]: then no product of two inputs or of their differences
/// overflows, and none underflows below the normal range (a difference of
/// two such doubles is 0 or at least 2⁻⁴⁵², a product of two at least 2⁻⁹⁰⁴).
inline constexpr double kObservationMinMagnitude = 0x1p-400;
inline constexpr double kObservationMaxMagnitude = 0x1p+500;

/// Whether x is 0 or its magnitude lies in [kObservationMinMagnitude,
/// kObservationMaxMagnitude] (false for NaN and ±∞): the test every input
/// of prepare_contact() and observe_contact() passes, or is refused as
/// out_of_range.
inline bool in_observation_range(double x) noexcept {
  const double m = std::fabs(x);
  return m == 0.0 || (m >= kObservationMinMagnitude && m <= kObservationMaxMagnitude);
}

/// Placement error constants (derivation in placed_point()'s comment and in
/// docs/float-uncertainty.md). kPlaceRotation ≥ √2·γ₇, kRotateInverse ≥ √2·γ₆.
/// tests/float/test_soundness_bounds.cpp recomputes them.
inline constexpr double kPlaceTranslation = 1.0000000001 * kUnitRoundoff;
inline constexpr double kPlaceRotation = 1.4142135624 * 7.0000001 * kUnitRoundoff;
inline constexpr double kRotateInverse = 1.4142135624 * 6.0000001 * kUnitRoundoff;

/// A computed point and a bound on its Euclidean distance to the real one.
struct BoundedPoint {
  Vec2 p;
  double err = 0.0;
};

/// p_T placed by c: (x, y) + R(φ) p_T (gur::fast::place), with the bound
///   |p̃ − p| ≤ u·|(x, y)| + √2·γ₇·|p_T|.
BoundedPoint placed_point(const Config& c, Vec2 p_T) noexcept;

/// A point of {W} with its error, expressed in {T} at configuration c:
/// p_T = R(φ)ᵀ (p_W − (x, y)), as a point and in polar form (h, γ) with
/// p_T = (h cos γ, h sin γ) (SPEC §1), γ = atan2(y, x) ∈ (−π, π].
/// γ's bound is modulo 2π; it is +∞ when the error disk of p_T contains the
/// origin (γ undefined).
struct PointInT {
  BoundedPoint p;
  Bounded h;
  Bounded gamma;
};
PointInT to_frame_T(const Config& c, const BoundedPoint& p_W) noexcept;

/// One observation of a basic contact: the nominal features placed at c_o.
struct ObservedContact {
  InputStatus input = InputStatus::ok;
  ContactType type = ContactType::B;
  Config c_o;
  Vec2 a;                   ///< edge start V_a (vertex j of the edge's polygon), in {W}
  Vec2 b;                   ///< edge end V_b (vertex j+1), in {W}
  Vec2 v;                   ///< contact vertex V, in {W}
  double edge_err = 0.0;    ///< bound on |a − a_real| and on |b − b_real| (0 for type-B)
  double vertex_err = 0.0;  ///< bound on |v − v_real| (0 for type-A)
  Vec2 a_own;               ///< the edge's endpoints in its own frame ({T} for type-A,
  Vec2 b_own;               ///< {W} for type-B), exactly as in the task
  double eps_e = 0.0;       ///< ε_e of the edge (the larger of its endpoints')
  double eps_te = 0.0;      ///< ε_te of the edge
  double eps_v = 0.0;       ///< ε_v of the vertex
  Bounded l0;               ///< nominal edge length |b_own − a_own|
  Bounded psi_W;            ///< ψ_W(φ_o): edge normal orientation in {W}, (2); mod 2π
  Bounded psi_T;            ///< ψ_T(φ_o): edge normal orientation in {T}, (2); mod 2π
};

/// The per-contact part of observe_contact(), computed once: the checked
/// features, the nominal length and the edge normal's angle in the edge's
/// own frame. An estimator prepares its contact at construction and calls
/// observe_contact(prepared, c_o) per observation.
struct PreparedContact {
  InputStatus input = InputStatus::ok;
  ContactType type = ContactType::B;
  Vec2 vertex;  ///< the vertex in its own frame ({T} for type-B, {W} for type-A)
  Vec2 a_own;   ///< the edge's endpoints in its own frame
  Vec2 b_own;
  double eps_e = 0.0;
  double eps_te = 0.0;
  double eps_v = 0.0;
  Bounded l0;       ///< |b_own − a_own|
  Bounded psi_own;  ///< outward normal angle of the edge in its own frame, (−π, π]
};
PreparedContact prepare_contact(const ContactFeatures& f) noexcept;

/// observe_contact(f, c_o) from a prepared contact (identical results).
ObservedContact observe_contact(const PreparedContact& p, const Config& c_o) noexcept;

/// Places the features of a basic contact at c_o and checks every input
/// (finite, ε ≥ 0, ε_te ≤ ε_e, non-degenerate edge, magnitudes in range).
/// ψ: for type-B ψ_W is B's outward edge normal and ψ_T = ψ_W − φ_o − π; for
/// type-A ψ_T is A's outward edge normal and ψ_W = ψ_T + φ_o + π (SPEC §2).
/// Both are reduced to (−π, π].
ObservedContact observe_contact(const ContactFeatures& f, const Config& c_o) noexcept;

/// |b − a| for two exact points, with its bound:
/// |fl(hypot(fl(b − a))) − |b − a|| ≤ u·|fl(b − a)| + λ·l̃ (λ = kLibmRelative).
Bounded edge_length(Vec2 a, Vec2 b) noexcept;

}  // namespace gur::fast
