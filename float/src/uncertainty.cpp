#include "gur/fast/uncertainty.hpp"

#include <cmath>

#include "uncertainty_detail.hpp"
#include "uncertainty_internal.hpp"

namespace gur::fast {

using unc::eup;
using unc::u;

const char* to_string(InputStatus s) noexcept {
  switch (s) {
    case InputStatus::ok:
      return "ok";
    case InputStatus::not_finite:
      return "not_finite";
    case InputStatus::negative_radius:
      return "negative_radius";
    case InputStatus::tolerance_exceeds_radius:
      return "tolerance_exceeds_radius";
    case InputStatus::degenerate_edge:
      return "degenerate_edge";
    case InputStatus::out_of_range:
      return "out_of_range";
  }
  return "unknown";
}

// Placement, per coordinate (the y coordinate is alike):
//   X = fl(x + fl(fl(c̃·p.x) − fl(s̃·p.y))),  c̃ = fl(cos φ), s̃ = fl(sin φ),
// with |c̃ − c| ≤ λ|c|, λ = 4u (bounds.hpp). Each product is within
// (1 + λ)(1 + u) − 1 ≤ γ₅ of c·p.x (resp. s·p.y); the difference adds one
// rounding: |r̃ − r| ≤ γ₅(|c p.x| + |s p.y|) + u(1 + γ₅)(|c p.x| + |s p.y|)
// ≤ γ₆|p| (Cauchy–Schwarz with c² + s² = 1), and |r̃| ≤ (1 + γ₆)|p|. The
// last addition: |X − (x + r)| ≤ u|x + r̃| + |r̃ − r| ≤ u|x| + γ₇|p|
// (γ₆ + u(1 + γ₆) ≤ γ₇). The Euclidean norm of the two coordinate errors
// (u|x| + g, u|y| + g) is at most u|(x, y)| + √2·g: hence
//   |p̃ − p| ≤ u·|(x, y)| + √2·γ₇·|p_T|  (kPlaceTranslation, kPlaceRotation).
namespace detail {

BoundedPoint placed_point(const Config& c, const Rotation& rot, Vec2 p_T) noexcept {
  const Vec2 p = c.position() + rot.apply(p_T);
  const double err =
      kPlaceTranslation * unc::hyp(c.x, c.y) + kPlaceRotation * unc::hyp(p_T.x, p_T.y);
  return {p, eup(err)};
}

}  // namespace detail

BoundedPoint placed_point(const Config& c, Vec2 p_T) noexcept {
  return detail::placed_point(c, Rotation::of(c.phi), p_T);
}

// Inverse placement: d̃ = fl(p_W − (x, y)) has |d̃ − (p̃_W − (x, y))| ≤ u|d̃|
// (one rounding per component), and rotating d̃ by R(φ)ᵀ in floating point
// costs, per coordinate, γ₅ for each product and one rounding for the sum:
// ≤ γ₆(|c d.x| + |s d.y|) ≤ γ₆|d̃|, i.e. √2·γ₆·|d̃| in norm (kRotateInverse).
// The rotation preserves the error of p_W and of d̃, so
//   |p̃_T − p_T| ≤ err(p_W) + u|d̃| + √2·γ₆·|d̃|.
namespace detail {

BoundedPoint to_frame_T_point(const Config& c, const Rotation& rot,
                              const BoundedPoint& p_W) noexcept {
  if (!unc::finite(p_W.p) || !std::isfinite(p_W.err) || !std::isfinite(c.x) ||
      !std::isfinite(c.y) || !std::isfinite(c.phi)) {
    return {Vec2{}, kInfinity};
  }
  const Vec2 d = p_W.p - c.position();
  const double nd = unc::hyp(d.x, d.y);
  const Vec2 pt = rot.apply_inverse(d);
  return {pt, eup(p_W.err + u * nd + kRotateInverse * nd)};
}

// The polar form of p̃_T: h̃ = hypot(p̃_T) within err(p_T) + λh̃ of |p_T|
// (norm_of); γ̃ = atan2 within the angle the error disk subtends seen from
// the origin (angle_perturbation) plus libm's λ|γ̃|. A refused p̃_T (0 with
// a +∞ bound) gives hypot = atan2 = +0 with +∞ bounds, which is what a
// refused to_frame_T() returns.
PointInT polar_form(const BoundedPoint& p_T) noexcept {
  PointInT out;
  out.p = p_T;
  const Vec2 pt = out.p.p;
  out.h = unc::norm_of(pt, out.p.err);
  const double g = unc::angle_of(pt.y, pt.x);
  const double pert = unc::angle_perturbation(out.p.err, out.h.value);
  out.gamma = {g, std::isfinite(pert)
                      ? eup(pert + kLibmRelative * std::fabs(g) / (1.0 - kLibmRelative))
                      : kInfinity};
  return out;
}

PointInT to_frame_T(const Config& c, const Rotation& rot, const BoundedPoint& p_W) noexcept {
  return polar_form(to_frame_T_point(c, rot, p_W));
}

}  // namespace detail

PointInT to_frame_T(const Config& c, const BoundedPoint& p_W) noexcept {
  if (!std::isfinite(c.phi)) return detail::to_frame_T(c, Rotation{}, p_W);  // refused
  return detail::to_frame_T(c, Rotation::of(c.phi), p_W);
}

Bounded edge_length(Vec2 a, Vec2 b) noexcept {
  const Vec2 d = b - a;
  return unc::norm_of(d, u * unc::hyp(d.x, d.y));
}

namespace {

bool finite_all(const ContactFeatures& f, const Config& c) noexcept {
  return unc::finite(f.vertex.p) && unc::finite(f.edge.a) && unc::finite(f.edge.b) &&
         std::isfinite(f.vertex.eps) && std::isfinite(f.edge.eps) && std::isfinite(f.edge.eps_t) &&
         std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.phi);
}

bool in_range_all(const ContactFeatures& f, const Config& c) noexcept {
  for (double x : {f.vertex.p.x, f.vertex.p.y, f.edge.a.x, f.edge.a.y, f.edge.b.x, f.edge.b.y,
                   f.vertex.eps, f.edge.eps, f.edge.eps_t, c.x, c.y, c.phi}) {
    if (!in_observation_range(x)) return false;
  }
  return true;
}

// ψ of the outward normal perp_cw(b − a) = (d.y, −d.x) of an edge given by
// exact endpoints: atan2(−d.x, d.y). d̃ = fl(b − a) is within u|d̃| of d, which
// turns the direction by at most angle_perturbation(u|d̃|, |d̃|) ≈ u; atan2
// adds λ|ψ|.
Bounded own_normal_angle(Vec2 a, Vec2 b) noexcept {
  const Vec2 d = b - a;
  const double nd = unc::hyp(d.x, d.y);
  const double psi = unc::angle_of(-d.x, d.y);
  return {psi, eup(unc::angle_perturbation(u * nd * (1.0 + 8.0 * u), nd * (1.0 - 8.0 * u)) +
                   kLibmRelative * std::fabs(psi) / (1.0 - kLibmRelative))};
}

bool in_range_all(const Config& c) noexcept {
  return in_observation_range(c.x) && in_observation_range(c.y) && in_observation_range(c.phi);
}

}  // namespace

PreparedContact prepare_contact(const ContactFeatures& f) noexcept {
  PreparedContact p;
  p.type = f.type;
  auto refuse = [&p](InputStatus s) noexcept {
    const ContactType t = p.type;
    p = PreparedContact{};
    p.type = t;
    p.input = s;
    p.l0.err = p.psi_own.err = kInfinity;
    return p;
  };
  const Config origin{};
  if (f.type != ContactType::A && f.type != ContactType::B) return refuse(InputStatus::not_finite);
  if (!finite_all(f, origin)) return refuse(InputStatus::not_finite);
  if (f.vertex.eps < 0.0 || f.edge.eps < 0.0 || f.edge.eps_t < 0.0) {
    return refuse(InputStatus::negative_radius);
  }
  if (f.edge.eps_t > f.edge.eps) return refuse(InputStatus::tolerance_exceeds_radius);
  if (!in_range_all(f, origin)) return refuse(InputStatus::out_of_range);
  if (f.edge.a == f.edge.b) return refuse(InputStatus::degenerate_edge);
  p.vertex = f.vertex.p;
  p.a_own = f.edge.a;
  p.b_own = f.edge.b;
  p.eps_e = f.edge.eps;
  p.eps_te = f.edge.eps_t;
  p.eps_v = f.vertex.eps;
  p.l0 = edge_length(f.edge.a, f.edge.b);
  p.psi_own = own_normal_angle(f.edge.a, f.edge.b);
  return p;
}

namespace detail {

ObservedContact observe_contact(const PreparedContact& p, const Config& c_o,
                                const Rotation& rot) noexcept {
  // Every return returns o itself, so that it is built in the caller's
  // object (NRVO) rather than copied out.
  ObservedContact o;
  o.type = p.type;
  o.c_o = c_o;
  auto refuse = [&o](InputStatus s) noexcept {
    // o holds only its defaults, type and c_o so far.
    o.input = s;
    o.edge_err = o.vertex_err = kInfinity;
    o.l0.err = o.psi_W.err = o.psi_T.err = kInfinity;
  };
  if (p.input != InputStatus::ok) {
    refuse(p.input);
    return o;
  }
  if (!std::isfinite(c_o.x) || !std::isfinite(c_o.y) || !std::isfinite(c_o.phi)) {
    refuse(InputStatus::not_finite);
    return o;
  }
  if (!in_range_all(c_o)) {
    refuse(InputStatus::out_of_range);
    return o;
  }

  o.a_own = p.a_own;
  o.b_own = p.b_own;
  o.eps_e = p.eps_e;
  o.eps_te = p.eps_te;
  o.eps_v = p.eps_v;
  o.l0 = p.l0;
  const Bounded psi_own = p.psi_own;
  // φ_o + π: one rounding of φ_o + π_d, and |π − π_d| < 1.23·10⁻¹⁶.
  const double shift = c_o.phi + unc::kPi;
  const double shift_err = u * std::fabs(shift) + 1.23e-16;
  if (p.type == ContactType::B) {
    const BoundedPoint v = detail::placed_point(c_o, rot, p.vertex);
    o.v = v.p;
    o.vertex_err = v.err;
    o.a = p.a_own;
    o.b = p.b_own;
    o.edge_err = 0.0;
    o.psi_W = psi_own;
    const double t = psi_own.value - shift;
    o.psi_T = unc::reduce_angle({t, eup(psi_own.err + shift_err + u * std::fabs(t))});
  } else {
    const BoundedPoint a = detail::placed_point(c_o, rot, p.a_own);
    const BoundedPoint b = detail::placed_point(c_o, rot, p.b_own);
    o.a = a.p;
    o.b = b.p;
    o.edge_err = std::max(a.err, b.err);
    o.v = p.vertex;
    o.vertex_err = 0.0;
    o.psi_T = psi_own;
    const double t = psi_own.value + shift;
    o.psi_W = unc::reduce_angle({t, eup(psi_own.err + shift_err + u * std::fabs(t))});
  }
  return o;
}

}  // namespace detail

ObservedContact observe_contact(const PreparedContact& p, const Config& c_o) noexcept {
  // (A non-finite φ_o is refused before the rotation is used.)
  return detail::observe_contact(p, c_o,
                                 std::isfinite(c_o.phi) ? Rotation::of(c_o.phi) : Rotation{});
}

ObservedContact observe_contact(const ContactFeatures& f, const Config& c_o) noexcept {
  return observe_contact(prepare_contact(f), c_o);
}

}  // namespace gur::fast
