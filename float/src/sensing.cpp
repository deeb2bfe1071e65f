// The sensing tolerance (sensing.hpp): validation and the grown radii.
#include "gur/fast/sensing.hpp"

#include <cmath>

#include "gur/fast/bounds.hpp"
#include "gur/fast/midrad.hpp"
#include "gur/fast/uncertainty.hpp"

namespace gur::fast {

const char* to_string(SensingStatus s) noexcept {
  switch (s) {
    case SensingStatus::ok:
      return "ok";
    case SensingStatus::not_finite:
      return "not_finite";
    case SensingStatus::negative:
      return "negative";
    case SensingStatus::angle_too_large:
      return "angle_too_large";
    case SensingStatus::out_of_range:
      return "out_of_range";
  }
  return "unknown";
}

SensingStatus validate(const SensingTolerance& s) noexcept {
  if (!std::isfinite(s.delta_p) || !std::isfinite(s.delta_phi)) return SensingStatus::not_finite;
  if (s.delta_p < 0.0 || s.delta_phi < 0.0) return SensingStatus::negative;
  // fl(π/2) = 1.5707963267948966 < π/2: the doubles below π/2 are those up
  // to fl(π/2).
  constexpr double kHalfPiDown = 1.5707963267948966;
  if (s.delta_phi > kHalfPiDown) return SensingStatus::angle_too_large;
  if (!in_observation_range(s.delta_p) || !in_observation_range(s.delta_phi)) {
    return SensingStatus::out_of_range;
  }
  return SensingStatus::ok;
}

namespace {

// fl(x) rounded to nearest, then one step up (down): at least (most) the real
// x, whatever the binade (gur/fast/midrad.hpp).
using mr::step_down;
using mr::step_up;

}  // namespace

// |q₀|: h̃ = fl(hypot) with |h̃ − |q₀|| ≤ λ|q₀| (λ = kLibmRelative), so
// |q₀| ∈ [h̃/(1 + λ), h̃/(1 − λ)] ⊂ [h̃(1 − λ), h̃(1 + 2λ)]. Every operation
// below is followed by one step in the direction of its bound, so hi ≥ the
// real value ≥ lo at each stage; excess = (radius − ε) − ρ_lo rounded up.
SensedRadius sensed_radius(double eps, Vec2 q0, const SensingTolerance& s) noexcept {
  if (is_zero(s)) return {eps, 0.0, 0.0};
  const double h = std::hypot(q0.x, q0.y);
  const double h_hi = step_up(h * (1.0 + 2.0 * kLibmRelative));
  const double h_lo = step_down(h * (1.0 - kLibmRelative));
  const double rho_hi = step_up(s.delta_p + step_up(step_up(h_hi + eps) * s.delta_phi));
  const double rho_lo = step_down(s.delta_p + step_down(step_down(h_lo + eps) * s.delta_phi));
  const double radius = step_up(eps + rho_hi);
  const double excess = step_up(step_up(radius - eps) - rho_lo);
  return {radius, rho_hi, excess};
}

}  // namespace gur::fast
