#include "gur/fast/predicates.hpp"

#include <algorithm>
#include <cmath>

#include "gur/fast/detail/expansion.hpp"

namespace gur::fast {
namespace {

constexpr double kU = 0x1p-53;  // unit roundoff of binary64, round to nearest

inline bool finite(Vec2 p) noexcept { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

Sign orient2d_triage(Vec2 a, Vec2 b, Vec2 c) noexcept {
  if (!finite(a) || !finite(b) || !finite(c)) return Sign::uncertain;
  const double left = (b.x - a.x) * (c.y - a.y);
  const double right = (b.y - a.y) * (c.x - a.x);
  const double det = left - right;
  const double mag = std::fabs(left) + std::fabs(right);
  if (!std::isfinite(det) || !std::isfinite(mag)) return Sign::uncertain;
  // Below 2^-900 the relative bound no longer covers underflow in the
  // products; let the exact stage decide.
  if (mag < 0x1p-900) return Sign::uncertain;
  // Shewchuk's ccwerrboundA = (3 + 16u)u: each of the two differences in a
  // factor, the two products and the final subtraction contributes at most
  // one rounding, giving |det - fl(det)| <= (3u + 16u^2) * mag.
  constexpr double kBound = (3.0 + 16.0 * kU) * kU;
  const double err = kBound * mag;
  if (det > err) return Sign::positive;
  if (-det > err) return Sign::negative;
  return Sign::uncertain;
}

Sign orient2d_exact(Vec2 a, Vec2 b, Vec2 c) noexcept {
  if (!finite(a) || !finite(b) || !finite(c)) return Sign::uncertain;
  // det[b-a, c-a] = bx*cy - bx*ay - ax*cy - by*cx + by*ax + ay*cx
  // (the ax*ay terms cancel). The sign is invariant under scaling every
  // coordinate by the same power of two, which is exact as long as no
  // coordinate drops into the subnormal range; we scale the largest
  // magnitude into [1, 2).
  const double m = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(b.x), std::fabs(b.y),
                             std::fabs(c.x), std::fabs(c.y)});
  if (m == 0.0) return Sign::zero;
  int e = 0;
  (void)std::frexp(m, &e);
  const int shift = 1 - e;  // m * 2^shift in [1, 2)
  auto scale = [shift](Vec2 p, bool& ok) noexcept {
    const Vec2 q{std::ldexp(p.x, shift), std::ldexp(p.y, shift)};
    // Exactness of the two-products: with |coordinates| >= 2^-458, the
    // exact error of each product is a multiple of 2^-1020 (>= the
    // smallest subnormal) below half an ulp of a normal number, hence
    // representable. Smaller non-zero coordinates (relative to the largest)
    // could make the scaling or the products inexact.
    // A scaled value of magnitude >= 2^-458 is normal, so its scaling was
    // exact; a zero must have been a zero.
    auto good = [](double v, double orig) {
      return v == 0.0 ? orig == 0.0 : std::fabs(v) >= 0x1p-458;
    };
    ok = ok && good(q.x, p.x) && good(q.y, p.y);
    return q;
  };
  bool ok = true;
  const Vec2 sa = scale(a, ok);
  const Vec2 sb = scale(b, ok);
  const Vec2 sc = scale(c, ok);
  if (!ok) return Sign::uncertain;

  // Six two-products, each two components: at most 12 grow() calls.
  eft::FixedExpansion<16> sum;
  auto add_product = [&sum](double x, double y, bool negate) noexcept {
    const eft::Pair p = eft::two_product(x, y);
    sum.grow(negate ? -p.lo : p.lo);
    sum.grow(negate ? -p.hi : p.hi);
  };
  add_product(sb.x, sc.y, false);
  add_product(sb.x, sa.y, true);
  add_product(sa.x, sc.y, true);
  add_product(sb.y, sc.x, true);
  add_product(sb.y, sa.x, false);
  add_product(sa.y, sc.x, false);
  // The sign of a non-overlapping expansion is the sign of its most
  // significant non-zero component (Sign's values are −1, 0, +1).
  return static_cast<Sign>(sum.sign());
}

Sign orient2d(Vec2 a, Vec2 b, Vec2 c) noexcept {
  const Sign s = orient2d_triage(a, b, c);
  return s == Sign::uncertain ? orient2d_exact(a, b, c) : s;
}

bool on_collinear_segment(Vec2 p, Vec2 q, Vec2 r) noexcept {
  return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
         r.y <= std::max(p.y, q.y);
}

Sign OrientRecorder::operator()(Vec2 a, Vec2 b, Vec2 c) noexcept {
  const Sign s = orient2d(a, b, c);
  if (s == Sign::uncertain) {
    uncertain = true;
    return Sign::zero;
  }
  return s;
}

namespace {

inline int as_int(Sign s) noexcept { return static_cast<int>(s); }

}  // namespace

SegmentMeet segments_meet(Vec2 p, Vec2 q, Vec2 r, Vec2 s, OrientRecorder& orient) noexcept {
  const Sign o1 = orient(p, q, r);
  const Sign o2 = orient(p, q, s);
  const Sign o3 = orient(r, s, p);
  const Sign o4 = orient(r, s, q);
  if (as_int(o1) * as_int(o2) < 0 && as_int(o3) * as_int(o4) < 0) return SegmentMeet::cross;
  if ((o1 == Sign::zero && on_collinear_segment(p, q, r)) ||
      (o2 == Sign::zero && on_collinear_segment(p, q, s)) ||
      (o3 == Sign::zero && on_collinear_segment(r, s, p)) ||
      (o4 == Sign::zero && on_collinear_segment(r, s, q))) {
    return SegmentMeet::touch;
  }
  return SegmentMeet::disjoint;
}

bool segments_intersect(Vec2 p, Vec2 q, Vec2 r, Vec2 s) noexcept {
  // An uncertain orientation counts as intersecting; otherwise the
  // classification is exact.
  OrientRecorder orient;
  const SegmentMeet m = segments_meet(p, q, r, s, orient);
  return orient.uncertain || m != SegmentMeet::disjoint;
}

}  // namespace gur::fast
