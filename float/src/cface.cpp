// C-faces (1)–(6) in double precision, with their a priori error bounds.
//
// Notation: u = 2⁻⁵³; λ = kLibmRelative = 4u, the relative error of one libm
// call; μ = kNormMax = 1 + 2⁻⁴⁰ ≥ |m| for the accepted normals m; the vertex
// is p and P = |p.x| + |p.y|; (c, s) = (cos φ, sin φ) of the double φ.
//
// Rotation. rotation_of(φ) returns (1, 0) for φ = 0 and (1, φ) for
// 0 < |φ| < 2⁻⁵⁰⁰ (both within relative 2⁻¹⁰⁰⁰ of (cos φ, sin φ), hence within
// λ), and the libm values otherwise, each within λ relative. At φ = 0 every
// product with c or s is exact.
//
// A bound "per monomial". Each formula below is a sum of monomials, each a
// product of exact input doubles, one of c or s, and signs; the computed
// value is the sum of the monomials each multiplied by (1 + θ_k), where
// (1 + θ_k) collects one factor (1 ± λ) for c or s and one factor (1 ± u) for
// every rounding on the monomial's path (Higham, Accuracy and Stability,
// §3.1). With r roundings on the longest path,
//   |computed − exact| ≤ ((1 + λ)(1 + u)^r − 1)·Σ_k |monomial_k|.
// The sums of |monomials| are bounded by Cauchy–Schwarz with |(c, s)| = 1
// exactly (c, s are the real cosine and sine) and |m| ≤ μ.
#include <bit>
#include <cmath>
#include <cstdint>

#include "cspace_internal.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/fast/midrad.hpp"

namespace gur::fast {

using namespace cspace_bounds;

std::string_view to_string(CStatus s) noexcept {
  switch (s) {
    case CStatus::ok:
      return "ok";
    case CStatus::parallel:
      return "parallel";
    case CStatus::degenerate:
      return "degenerate";
    case CStatus::off_face:
      return "off_face";
    case CStatus::uncertain:
      return "uncertain";
    case CStatus::invalid_input:
      return "invalid_input";
  }
  return "unknown";
}

namespace detail {

bool finite_in_range(double v) noexcept {
  return std::isfinite(v) && std::fabs(v) <= kMaxMagnitude;
}

bool finite_in_range(Vec2 p) noexcept { return finite_in_range(p.x) && finite_in_range(p.y); }

Rotation rotation_of(double phi) noexcept {
  if (phi == 0.0) return {1.0, 0.0};
  // sin φ = φ(1 − φ²/6 + …), cos φ = 1 − φ²/2 + …: for |φ| < 2⁻⁵⁰⁰ both
  // are within relative 2⁻¹⁰⁰⁰ of (1, φ).
  if (std::fabs(phi) < kTinyAngle) return {1.0, phi};
  return {std::cos(phi), std::sin(phi)};
}

}  // namespace detail

using detail::finite_in_range;

bool is_valid(const ContactGeometry& g) noexcept {
  if (g.type != ContactType::A && g.type != ContactType::B) return false;
  if (!finite_in_range(g.vertex) || !finite_in_range(g.edge_d)) return false;
  if (!std::isfinite(g.edge_normal.x) || !std::isfinite(g.edge_normal.y)) return false;
  // fl(n·n) is within 3u of n·n for |n| ≈ 1, far below the tolerance, so
  // the accepted normals satisfy |n|² ≤ 1 + 2⁻⁴⁰ + 3u, |n| ≤ 1 + 2⁻⁴⁰ = μ.
  const double nn = dot(g.edge_normal, g.edge_normal);
  return std::fabs(nn - 1.0) <= kNormalUnitTolerance;
}

bool is_valid(const GeometryError& e) noexcept {
  auto ok = [](double v) { return std::isfinite(v) && v >= 0.0; };
  return ok(e.vertex) && ok(e.normal) && ok(e.d);
}

ContactGeometry contact_geometry(const ContactFeatures& f) noexcept {
  return {f.type, f.vertex.p, f.edge.normal, f.edge.d};
}

// The nominal normal and distance against the exact line through a and b.
// edge_feature() computes v = fl(b − a), ℓ = hypot(v) (libm), w = fl(1/ℓ),
// dir = fl(w·v), n = perp_cw(dir) (exact), d = fl(fl(a.x n.x) + fl(a.y n.y)).
// With v̂_k = v_k(1 + δ_k), |v̂| = |v|(1 + δ'), |δ'| ≤ u, ℓ = |v̂|(1 + θ),
// |θ| ≤ λ:  n̂_k = n_k (1 + δ_k)(1 + δ_w)(1 + δ_dir)/((1 + δ')(1 + θ)),
// a relative error ≤ (1 + u)³/((1 − u)(1 − λ)) − 1 = 4u + λ + O(u²) = 8u + O(u²)
// per component, and |n_k| ≤ 1: kNominalNormal = 9u.
// d̂ − a·n = a·(n̂ − n) + (rounding of the dot product):
//   |a·(n̂ − n)| ≤ 8.0…u·(|a.x| + |a.y|),  rounding ≤ γ₂(|a.x n̂.x| + |a.y n̂.y|)
//   ≤ 2.0…u·(|a.x| + |a.y|): kNominalD = 11u per unit of |a|₁.
GeometryError contact_geometry_error(const ContactFeatures& f) noexcept {
  const double a1 = std::fabs(f.edge.a.x) + std::fabs(f.edge.a.y);
  return {0.0, kNominalNormal, mr::up(kNominalD * a1 + kUnderflow)};
}

ContactGeometry contact_geometry(ContactType type, Vec2 vertex, double edge_psi,
                                 double edge_d) noexcept {
  return {type, vertex, {std::cos(edge_psi), std::sin(edge_psi)}, edge_d};
}

// cos ψ and sin ψ are each within λ|f| of the real f, so within λ|v|/(1 − λ)
// of the computed v, |v| ≤ 1: λ/(1 − λ) per component (plus the subnormal
// allowance, irrelevant at |v| ≤ 1 but kept for honesty).
GeometryError contact_geometry_error_from_angle() noexcept {
  return {0.0, mr::up(kLibmRelative / (1.0 - kLibmRelative) + mr::kEta), 0.0};
}

// R(β)m: per component two monomials (c m.x, −s m.y, resp. s m.x, c m.y) on
// paths of 2 roundings and one libm factor, Σ|monomials| ≤ |(c, s)||m| ≤ μ:
// ((1 + λ)(1 + u)² − 1)μ ≤ kNormalA, as for the type-A C-face normal; exact
// at β = 0 ((c, s) = (1, 0)); kEta for the underflow of s·m when β is tiny.
ContactGeometry estimated_geometry(const ContactGeometry& nominal, Vec2 vertex, double beta_e,
                                   double edge_d) noexcept {
  const Rotation r = std::isfinite(beta_e) ? detail::rotation_of(beta_e) : Rotation{beta_e, beta_e};
  return {nominal.type, vertex, r.apply(nominal.edge_normal), edge_d};
}

GeometryError estimated_geometry_error(double beta_e) noexcept {
  return {0.0, beta_e == 0.0 ? 0.0 : kNormalA + mr::kEta, 0.0};
}

// The C-face. With m = g.edge_normal, p = g.vertex, d = g.edge_d:
//
// Type-B. n_W = m exactly (no error). q = R(φ)p:
//   q.x = fl(fl(c p.x) − fl(s p.y)),  q.y = fl(fl(s p.x) + fl(c p.y)),
//   t   = fl(fl(m.x q.x) + fl(m.y q.y)),  d_f = fl(d − t).
// The monomials of t are m.x c p.x, −m.x s p.y, m.y s p.x, m.y c p.y, each
// on a path of 5 roundings (product, q's sum, product with m, t's sum, the
// final subtraction) and one libm factor; d is on a path of 1 rounding. So
//   |d̂_f − d_f| ≤ u|d| + ((1 + λ)(1 + u)⁵ − 1)·Σ|monomials|,
//   Σ|monomials| = |p.x|(|m.x c| + |m.y s|) + |p.y|(|m.x s| + |m.y c|) ≤ μP.
// (1 + λ)(1 + u)⁵ − 1 = 9u + 30u² + …, times μ: 9u + O(2⁻⁴⁰u) ≤ kDistanceP = 10u;
// kDistanceD = 2u ≥ u (the slack of both covers the bound's own evaluation).
// dd_f/dφ = −m·R(φ)Jp = m × q = fl(fl(m.x q.y) − fl(m.y q.x)): the same four
// monomials on paths of 4 roundings: ((1 + λ)(1 + u)⁴ − 1)μP ≤ 8u·P + … ≤ kSlopeP·P.
//
// Type-A. n_W = −R(φ)m:  n.x = −fl(fl(c m.x) − fl(s m.y)),
// n.y = −fl(fl(s m.x) + fl(c m.y)). Per component two monomials on paths of
// 2 roundings: ((1 + λ)(1 + u)² − 1)(|c m.x| + |s m.y|) ≤ (6u + 9u²)μ ≤ kNormalA = 7u;
// at φ = 0, (c, s) = (1, 0) and n = −m exactly: error 0.
//   d_f = fl(d + fl(fl(n.x p.x) + fl(n.y p.y))):
// monomials c m.x p.x, −s m.y p.x, s m.x p.y, c m.y p.y (signs aside), paths of
// 5 roundings (c·m, n's sum, ·p, the dot's sum, + d), Σ|monomials| =
// |p.x|(|c m.x| + |s m.y|) + |p.y|(|s m.x| + |c m.y|) ≤ μP: the same kDistanceP.
//   dd_f/dφ = (dn_W/dφ)·p = (J n_W)·p = n_W × p = fl(fl(n.x p.y) − fl(n.y p.x)):
// the same monomials on paths of 4 roundings: kSlopeP.
//
// Underflow. A product that underflows adds at most 2⁻¹⁰⁷⁵ absolute. In d_f
// there are at most 6 products; an error injected into n (type-A) is then
// multiplied by |p.x| or |p.y|, one injected into q or into the dot product by
// at most μ: ≤ 2⁻¹⁰⁷²(1 + P) in total, and kUnderflow(1 + P) = 2⁻¹⁰⁷⁰(1 + P)
// also covers the underflow of evaluating the bound.
//
// ψ_W = atan2(n.y, n.x). The direction of a vector n̂ within e per component
// of a vector n with |n| ≥ 1 − 2⁻⁴⁰ differs from n's by at most
// asin(√2·e/|n|) ≤ 1.2·√2·e ≤ kPsiNormal·e while √2·e ≤ 2⁻⁹·⁵ (e ≤ kPsiNormalMax);
// atan2 itself adds λ·|ψ|/(1 − λ) ≤ 4uπ(1 + λ) ≤ kPsiLibm = 13u. Angles are
// compared modulo 2π; above kPsiNormalMax only the trivial bound π holds.
//
// Input errors (GeometryError: e_v per vertex component, e_n per normal
// component, e_d). d_f and dd_f/dφ are bilinear in (normal, vertex) plus d:
// changing m by Δm (|Δm| ≤ √2 e_n) and p by Δp (|Δp| ≤ √2 e_v) changes
// m·R(φ)p, m × R(φ)p, (R(φ)m)·p and (R(φ)m) × p by at most
//   |Δm||p| + |m||Δp| + |Δm||Δp| ≤ √2 e_n P + √2 μ e_v + 2 e_n e_v
// (rotations keep lengths; |p| ≤ P), and kPropagate = 1.42 ≥ √2·μ. The
// normal moves by Δm (type-B: e_n per component) or R(φ)Δm (type-A: at most
// |Δm| ≤ √2 e_n ≤ kPropagateNormalA·e_n per component).
namespace detail {

Rotation face_rotation(const Rotation& libm_rotation, double phi) noexcept {
  if (phi == 0.0) return {1.0, 0.0};
  if (std::fabs(phi) < kTinyAngle) return {1.0, phi};
  return libm_rotation;
}

namespace {

// The C-face; ψ_W (one atan2) only when memo is given, else ψ_W = 0 ± ∞.
// g_checked: the caller has found is_valid(g) (the result is the same).
CFace cface_impl(const ContactGeometry& g, double phi, const Rotation& r,
                 const GeometryError& input, NormalAngle* memo, bool g_checked = false) noexcept {
  CFace f;
  f.type = g.type;
  f.phi = phi;
  if ((!g_checked && !is_valid(g)) || !is_valid(input) || !std::isfinite(phi)) return f;

  const Vec2 m = g.edge_normal;
  const Vec2 p = g.vertex;
  const double big_p = std::fabs(p.x) + std::fabs(p.y);
  const double underflow = kUnderflow * (1.0 + big_p);

  double normal_err = 0.0;
  double input_normal = 0.0;
  if (g.type == ContactType::B) {
    const Vec2 q = r.apply(p);
    f.normal = m;
    f.d.value = g.edge_d - dot(m, q);
    f.dd_dphi.value = cross(m, q);
    f.dpsi_dphi = {0.0, 0.0};
    input_normal = input.normal;
  } else {
    const Vec2 n = -r.apply(m);
    f.normal = n;
    f.d.value = g.edge_d + dot(n, p);
    f.dd_dphi.value = cross(n, p);
    f.dpsi_dphi = {1.0, 0.0};
    // kEta: s·m.y may underflow when φ is tiny.
    normal_err = phi == 0.0 ? 0.0 : kNormalA + mr::kEta;
    input_normal = kPropagateNormalA * input.normal;
  }

  // Evaluating these bounds: every term is a product of non-negative doubles
  // and passes through at most 8 roundings on its way into the sum, which
  // up() covers (it covers 12, see midrad.hpp); the constants' own slack over
  // their derivations (≥ 64u, test_cspace_bounds.cpp) comes on top.
  const double propagated =
      kPropagate * (input.normal * big_p + input.vertex) + 2.0 * input.normal * input.vertex;
  f.normal_err = mr::up(normal_err + input_normal);
  f.d.err = mr::up(kDistanceD * std::fabs(g.edge_d) + kDistanceP * big_p + underflow + propagated +
                   input.d);
  f.dd_dphi.err = mr::up(kSlopeP * big_p + underflow + propagated);

  if (memo != nullptr) {
    if (!memo->valid ||
        std::bit_cast<std::uint64_t>(memo->normal.x) != std::bit_cast<std::uint64_t>(f.normal.x) ||
        std::bit_cast<std::uint64_t>(memo->normal.y) != std::bit_cast<std::uint64_t>(f.normal.y)) {
      *memo = {true, f.normal, std::atan2(f.normal.y, f.normal.x)};
    }
    f.psi.value = memo->psi;
    f.psi.err = f.normal_err <= kPsiNormalMax ? mr::up(kPsiNormal * f.normal_err + kPsiLibm)
                                              : 3.1415926535897936;  // π rounded up
  } else {
    f.psi = {0.0, kInfinity};
  }

  // The inputs are bounded by kMaxMagnitude = 2⁵⁰⁰, so nothing above can
  // overflow; the check keeps that promise visible.
  if (!std::isfinite(f.d.value) || !std::isfinite(f.dd_dphi.value) || !std::isfinite(f.d.err) ||
      !std::isfinite(f.dd_dphi.err)) {
    f.status = CStatus::uncertain;
    return f;
  }
  f.status = CStatus::ok;
  return f;
}

}  // namespace

CFace cface(const ContactGeometry& g, double phi, const Rotation& r, const GeometryError& input,
            NormalAngle& memo) noexcept {
  return cface_impl(g, phi, r, input, &memo);
}

CFace cface_without_psi(const ContactGeometry& g, double phi, const Rotation& r,
                        const GeometryError& input) noexcept {
  return cface_impl(g, phi, r, input, nullptr);
}

CFace cface_of_valid(const ContactGeometry& g, double phi, const Rotation& r,
                     const GeometryError& input, NormalAngle& memo) noexcept {
  return cface_impl(g, phi, r, input, &memo, true);
}

}  // namespace detail

CFace cface(const ContactGeometry& g, double phi, const GeometryError& input) noexcept {
  // (A non-finite φ is refused before the rotation is used.)
  detail::NormalAngle memo;
  return detail::cface(g, phi, std::isfinite(phi) ? detail::rotation_of(phi) : Rotation{}, input,
                       memo);
}

// n·(x, y) − d_f with n, d_f the Bounded values of the face (the mid-rad
// rules of gur/fast/midrad.hpp; x, y exact doubles).
Bounded cface_residual(const CFace& f, const Config& c) noexcept {
  if (f.status != CStatus::ok || !std::isfinite(c.x) || !std::isfinite(c.y))
    return {0.0, kInfinity};
  const Bounded nx{f.normal.x, f.normal_err};
  const Bounded ny{f.normal.y, f.normal_err};
  const Bounded dot_c = mr::add(mr::mul(nx, mr::exact(c.x)), mr::mul(ny, mr::exact(c.y)));
  const Bounded res = mr::sub(dot_c, f.d);
  if (!mr::finite(res)) return {0.0, kInfinity};
  return res;
}

}  // namespace gur::fast
