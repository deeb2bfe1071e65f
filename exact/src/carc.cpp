// C-items and C-arc points (8)–(9) in the exact reference (cspace.hpp): α
// exactly at φ_t and as intervals at the double φ, the C-arc point and its
// tangent v_t.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "cspace_internal.hpp"
#include "gur/exact/cspace.hpp"
#include "numeric.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

using namespace detail;

namespace {

// α and the C-edges of an item at the double φ (intervals), plus the exact
// α at φ_t.
struct AlphaIv {
  bool degenerate = false;
  Q exact;
  Ival alpha;
  Ival e1x, e1y, dx, dy;      // e₁ and e₂ − e₁
  Ival e1dx, e1dy, ddx, ddy;  // their derivatives in φ
  explicit AlphaIv(mpfr_prec_t p)
      : alpha(p), e1x(p), e1y(p), dx(p), dy(p), e1dx(p), e1dy(p), ddx(p), ddy(p) {}
};

AlphaIv alpha_at(const Feat& face, const Feat& first, const Feat& second, const Q2& c, double phi,
                 unsigned bits, mpfr_prec_t p) {
  AlphaIv out(p);
  const Rot r = rotation(phi, bits);
  const LineQ lf = line_exact(face, r);
  Q2 e1, e2;
  if (!edge_exact(lf, line_exact(first, r), e1) || !edge_exact(lf, line_exact(second, r), e2) ||
      e1 == e2) {
    out.degenerate = true;
  } else {
    const Q2 d = e2 - e1;
    out.exact = dot(c - e1, d) / norm2(d);
  }
  const FaceIv ff = face_nominal(face, r, p);
  const EdgeIv a = edge_iv(ff, face_nominal(first, r, p), p);
  const EdgeIv b = edge_iv(ff, face_nominal(second, r, p), p);
  if (a.zero_in_det || b.zero_in_det) {
    out.degenerate = true;
    return out;
  }
  out.e1x = a.x;
  out.e1y = a.y;
  out.dx = b.x - a.x;
  out.dy = b.y - a.y;
  out.e1dx = a.dx;
  out.e1dy = a.dy;
  out.ddx = b.dx - a.dx;
  out.ddy = b.dy - a.dy;
  const Ival n2 = sqr(out.dx) + sqr(out.dy);
  if (n2.has_zero()) {
    out.degenerate = true;
    return out;
  }
  out.alpha = ((Ival(c.x, p) - a.x) * out.dx + (Ival(c.y, p) - a.y) * out.dy) / n2;
  return out;
}

bool same(const Feat& x, const Feat& y) {
  return x.input == y.input && x.type == y.type && identical(x.vertex, y.vertex) &&
         identical(x.a, y.a) && identical(x.b, y.b);
}

// alpha_at() is a pure function of its arguments, and the cross-check asks
// for α at the C-arc's ends n_i, n_g once per end (citem_alpha) and again
// for every arc point (carc_point_at_phi): the last few of this thread are
// kept, keyed by the exact features, point, φ's bit pattern and the
// precision, and returned as copies of what alpha_at() gave.
AlphaIv alpha_at_cached(const Feat& face, const Feat& first, const Feat& second, const Q2& c,
                        double phi, unsigned bits, mpfr_prec_t p) {
  struct Entry {
    bool valid = false;
    Feat face, first, second;
    Q2 c;
    std::uint64_t phi = 0;
    unsigned bits = 0;
    mpfr_prec_t prec = 0;
    AlphaIv value{64};
  };
  constexpr std::size_t kEntries = 4;
  thread_local std::array<Entry, kEntries> cache;
  thread_local std::size_t next = 0;
  const auto key = std::bit_cast<std::uint64_t>(phi);
  for (const Entry& e : cache) {
    if (e.valid && e.phi == key && e.bits == bits && e.prec == p && identical(e.c, c) &&
        same(e.face, face) && same(e.first, first) && same(e.second, second)) {
      return e.value;
    }
  }
  AlphaIv value = alpha_at(face, first, second, c, phi, bits, p);
  Entry& e = cache[next];
  next = (next + 1) % kEntries;
  e.valid = false;
  e.value = value;
  e.face = face;
  e.first = first;
  e.second = second;
  e.c = c;
  e.phi = key;
  e.bits = bits;
  e.prec = p;
  e.valid = true;
  return value;
}

bool finite(const fast::Config& c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.phi);
}

}  // namespace

CAlpha citem_alpha(const CItem& item, const fast::Config& c, unsigned bits) {
  CAlpha out;
  const Feat face = feat(item.face), first = feat(item.first), second = feat(item.second);
  for (const Feat* g : {&face, &first, &second}) {
    if (g->input != InputStatus::ok) {
      out.input = g->input;
      return out;
    }
  }
  if (!finite(c)) {
    out.input = InputStatus::not_finite;
    return out;
  }
  const mpfr_prec_t p = working_prec(bits);
  const AlphaIv a = alpha_at_cached(face, first, second, {to_q(c.x), to_q(c.y)}, c.phi, bits, p);
  out.degenerate = a.degenerate;
  if (!a.degenerate) {
    out.exact = str(a.exact);
    out.alpha = to_enclosure(a.alpha);
  }
  out.residual = cface_residual(item.face, c, bits).value;
  return out;
}

CArcPoint carc_point_at_phi(const CItem& item, const fast::Config& n_i, const fast::Config& n_g,
                            double phi, unsigned bits, double length) {
  CArcPoint out;
  const Feat face = feat(item.face), first = feat(item.first), second = feat(item.second);
  for (const Feat* g : {&face, &first, &second}) {
    if (g->input != InputStatus::ok) {
      out.input = g->input;
      return out;
    }
  }
  if (!finite(n_i) || !finite(n_g) || !std::isfinite(phi)) {
    out.input = InputStatus::not_finite;
    return out;
  }
  if (n_i.phi == n_g.phi) {
    out.degenerate = true;  // a translation: α is linear in the path parameter, not in φ
    return out;
  }
  const mpfr_prec_t p = working_prec(bits);
  const AlphaIv ai =
      alpha_at_cached(face, first, second, {to_q(n_i.x), to_q(n_i.y)}, n_i.phi, bits, p);
  const AlphaIv ag =
      alpha_at_cached(face, first, second, {to_q(n_g.x), to_q(n_g.y)}, n_g.phi, bits, p);
  const AlphaIv at = alpha_at(face, first, second, {Q(0), Q(0)}, phi, bits, p);
  if (ai.degenerate || ag.degenerate || at.degenerate) {
    out.degenerate = true;
    return out;
  }
  const Ival fi = Ival::of_double(n_i.phi, p);
  const Ival fg = Ival::of_double(n_g.phi, p);
  const Ival f = Ival::of_double(phi, p);
  const Ival alpha_d = (ag.alpha - ai.alpha) / (fg - fi);
  const Ival alpha = ai.alpha + alpha_d * (f - fi);
  out.alpha = to_enclosure(alpha);
  out.position = {to_enclosure(at.e1x + alpha * at.dx), to_enclosure(at.e1y + alpha * at.dy)};
  if (std::isfinite(length) && length > 0.0) {
    // c' = e₁' + α'(e₂ − e₁) + α(e₂' − e₁'), v_t = s·(c'_x, c'_y, 1)/√(|c'|² + L²).
    const Ival cx = at.e1dx + alpha_d * at.dx + alpha * at.ddx;
    const Ival cy = at.e1dy + alpha_d * at.dy + alpha * at.ddy;
    const Ival norm = sqrt(sqr(cx) + sqr(cy) + sqr(Ival::of_double(length, p)));
    const Ival s = Ival::of_double(n_g.phi > n_i.phi ? 1.0 : -1.0, p);
    out.tangent_x = to_enclosure(s * cx / norm);
    out.tangent_y = to_enclosure(s * cy / norm);
    out.tangent_phi = to_enclosure(s / norm);
    out.has_tangent = true;
  }
  return out;
}

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
