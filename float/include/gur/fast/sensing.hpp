// The sensing tolerance δ = (δ_p, δ_φ) of SPEC §6: the actual configuration
// c_a is within δ_p of the observed c_o in position and within δ_φ in
// orientation. A point q of A (in {T}) placed at c_a is then within
// ρ(q) = δ_p + |q|·δ_φ of its placement at c_o, and a vertex with nominal
// position q₀ and tolerance ε within ρ = δ_p + (|q₀| + ε)·δ_φ: every disk of
// A's features placed at c_o grows from ε to ε + ρ (docs/estimator.md,
// "Sensing tolerance"). δ = (0, 0) is the paper's model.
//
// Pure, noexcept, allocation-free.
#pragma once

#include <cstdint>

#include "gur/fast/geometry.hpp"

namespace gur::fast {

/// δ = (δ_p, δ_φ): a length in the task's units and an angle in radians.
struct SensingTolerance {
  double delta_p = 0.0;
  double delta_phi = 0.0;
  friend constexpr bool operator==(const SensingTolerance&, const SensingTolerance&) = default;
};

/// Why a sensing tolerance is refused (the CLI maps anything but ok to exit 2).
enum class SensingStatus : std::uint8_t {
  ok,
  not_finite,       ///< δ_p or δ_φ is a NaN or an infinity
  negative,         ///< δ_p < 0 or δ_φ < 0 (−0 is accepted as 0)
  angle_too_large,  ///< δ_φ ≥ π/2 (SPEC §6 requires 0 ≤ δ_φ < π/2)
  out_of_range,     ///< a non-zero value outside [kObservationMinMagnitude,
                    ///< kObservationMaxMagnitude] (uncertainty.hpp)
};

/// "ok", "not_finite", "negative", "angle_too_large", "out_of_range".
const char* to_string(SensingStatus s) noexcept;

/// Checks δ in the order of the enum: ok, or the first reason to refuse it.
/// δ_φ = fl(π/2) (which is below π/2) is accepted.
SensingStatus validate(const SensingTolerance& s) noexcept;

/// Whether δ = (0, 0) (either zero may be −0): the paper's model, under
/// which every result is bit for bit that of SPEC §3.
constexpr bool is_zero(const SensingTolerance& s) noexcept {
  return s.delta_p == 0.0 && s.delta_phi == 0.0;
}

/// A disk radius grown by the sensing tolerance: ε + ρ with
/// ρ = δ_p + (|q₀| + ε)·δ_φ, computed with directed rounding so that
///   radius ≥ ε + ρ (real)   and   radius − (ε + ρ) ≤ excess,
/// with |q₀| from hypot (libm within 2 ulps, bounds.hpp). rho ≥ ρ likewise.
struct SensedRadius {
  double radius = 0.0;
  double rho = 0.0;
  double excess = 0.0;
};

/// The grown radius of a feature point q0 (in {T}) with tolerance eps ≥ 0,
/// for a validated δ (validate(s) == ok) and q0, eps in the observation
/// range. At δ = 0 it is {eps, 0, 0}.
SensedRadius sensed_radius(double eps, Vec2 q0, const SensingTolerance& s) noexcept;

}  // namespace gur::fast
