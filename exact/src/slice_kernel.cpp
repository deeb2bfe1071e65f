// Exact numbers and the exact kernel of the slice: conversions, candidate
// C-face segments, and the exact overlap predicates (docs/cell-partition.md).
#include "slice_kernel.hpp"

#include <CGAL/Polygon_2_algorithms.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <optional>
#include <sstream>
#include <stdexcept>

#include "gur/fast/angle.hpp"

namespace gur::exact {

using slice_detail::Q;

namespace {

// Q is whatever exact rational Epeck was configured with (GMP's mpq_class,
// Boost.Multiprecision's or CGAL's Gmpq): everything goes through
// Fraction_traits so that the code does not depend on which.
using FracT = CGAL::Fraction_traits<Q>;
using Z = FracT::Numerator_type;

std::string z_str(const Z& z) {
  std::ostringstream os;
  os << z;
  return os.str();
}

// A decimal digit string as an integer. Leading zeros are stripped: some
// integer types read "0…" as octal.
Z z_of(std::string_view digits) {
  const auto first = digits.find_first_not_of('0');
  return first == std::string_view::npos ? Z(0) : Z(std::string{digits.substr(first)});
}

Q make_q(const Z& num, const Z& den) { return FracT::Compose()(num, den); }
Q make_q(const Z& num) { return FracT::Compose()(num, Z(1)); }

// The enclosure and the approximation of an exact rational.
Rational make_rational(const Q& q) {
  Rational r;
  Z n, d;
  FracT::Decompose()(q, n, d);
  if (d < 0) {
    n = -n;
    d = -d;
  }
  r.num = z_str(n);
  r.den = z_str(d);
  r.value = CGAL::to_double(q);
  const auto iv = CGAL::to_interval(q);
  r.lo = iv.first;
  r.hi = iv.second;
  return r;
}

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

[[noreturn]] void bad_number(std::string_view text, const char* why) {
  throw std::invalid_argument("not an exact rational number: \"" + std::string(text) + "\" (" +
                              why + ")");
}

Q parse_q(std::string_view text) {
  std::string_view s = text;
  bool negative = false;
  if (!s.empty() && (s.front() == '-' || s.front() == '+')) {
    negative = s.front() == '-';
    s.remove_prefix(1);
  }
  Q value;
  if (const auto slash = s.find('/'); slash != std::string_view::npos) {
    const std::string_view n = s.substr(0, slash);
    const std::string_view d = s.substr(slash + 1);
    if (!all_digits(n) || !all_digits(d)) bad_number(text, "expected p/q with decimal digits");
    const Z den = z_of(d);
    if (den == 0) bad_number(text, "zero denominator");
    value = make_q(z_of(n), den);
  } else {
    // Decimal: digits [. digits] [e [+-] digits].
    std::string_view mant = s;
    long exponent = 0;
    if (const auto e = s.find_first_of("eE"); e != std::string_view::npos) {
      mant = s.substr(0, e);
      std::string_view ex = s.substr(e + 1);
      bool eneg = false;
      if (!ex.empty() && (ex.front() == '-' || ex.front() == '+')) {
        eneg = ex.front() == '-';
        ex.remove_prefix(1);
      }
      if (!all_digits(ex) || ex.size() > 5) bad_number(text, "bad exponent");
      exponent = std::stol(std::string{ex});
      if (eneg) exponent = -exponent;
    }
    std::string digits;
    if (const auto dot = mant.find('.'); dot != std::string_view::npos) {
      const std::string_view ip = mant.substr(0, dot);
      const std::string_view fp = mant.substr(dot + 1);
      if ((!ip.empty() && !all_digits(ip)) || (!fp.empty() && !all_digits(fp)) ||
          (ip.empty() && fp.empty())) {
        bad_number(text, "bad decimal");
      }
      digits = std::string{ip} + std::string{fp};
      exponent -= static_cast<long>(fp.size());
    } else {
      if (!all_digits(mant)) bad_number(text, "expected digits");
      digits = std::string{mant};
    }
    if (digits.empty()) bad_number(text, "no digits");
    if (std::labs(exponent) > 100000) bad_number(text, "exponent too large");
    const Z ten_pow(std::string("1") +
                    std::string(static_cast<std::size_t>(std::labs(exponent)), '0'));
    value = exponent >= 0 ? make_q(z_of(digits) * ten_pow) : make_q(z_of(digits), ten_pow);
  }
  return negative ? Q(-value) : value;
}

// floor of a rational, as a rational.
Q floor_q(const Q& q) {
  Z n, d;
  FracT::Decompose()(q, n, d);
  if (d < 0) {
    n = -n;
    d = -d;
  }
  Z f = n / d;  // truncates toward zero
  if (n < 0 && f * d != n) f -= 1;
  return make_q(f);
}

// The rational of smallest denominator in [lo, hi], 0 ≤ lo ≤ hi (continued
// fractions; the smallest numerator among those of smallest denominator).
Q simplest_in(const Q& lo, const Q& hi) {
  const Q fl = floor_q(lo);
  if (fl == lo) return lo;
  if (fl + 1 <= hi) return fl + 1;
  // lo, hi in (fl, fl + 1): fl + 1 / simplest(1/(hi − fl), 1/(lo − fl)).
  return fl + Q(1) / simplest_in(Q(1) / (hi - fl), Q(1) / (lo - fl));
}

Q simplest_between(const Q& lo, const Q& hi) {
  if (lo <= 0 && hi >= 0) return Q(0);
  if (hi < 0) return Q(-simplest_in(Q(-hi), Q(-lo)));
  return simplest_in(lo, hi);
}

}  // namespace

std::string Rational::str() const { return den == "1" ? num : num + "/" + den; }

Rational parse_rational(std::string_view text) { return make_rational(parse_q(text)); }

Rational rational_from_double(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("rational_from_double: not a finite number");
  return make_rational(Q(x));
}

HalfAngle HalfAngle::near(double phi, double tol) {
  if (!std::isfinite(phi)) throw std::invalid_argument("HalfAngle::near: phi is not finite");
  if (!(tol > 0.0)) throw std::invalid_argument("HalfAngle::near: tol must be > 0");
  // φ reduced modulo 2π exactly, as the float path's sin and cos of φ are
  // (docs/float-cspace.md, "Reduction of an input angle"): within half an ulp,
  // so that both paths compute a slice at the same angle for any φ.
  double r = fast::reduce_two_pi(phi).value;
  if (r == -std::numbers::pi) r = std::numbers::pi;
  if (r == std::numbers::pi) return at_infinity();
  const double t0 = std::tan(r / 2.0);
  if (!std::isfinite(t0)) return at_infinity();
  const double width = tol * std::max(1.0, std::fabs(t0));
  const Q centre(t0);
  const Q half(width);
  return of(make_rational(simplest_between(centre - half, centre + half)));
}

double HalfAngle::phi() const noexcept {
  if (infinite) return std::numbers::pi;
  return 2.0 * std::atan(t.value);
}

Rational HalfAngle::cos() const {
  if (infinite) return make_rational(Q(-1));
  const Q q = parse_q(t.str());
  return make_rational((Q(1) - q * q) / (Q(1) + q * q));
}

Rational HalfAngle::sin() const {
  if (infinite) return make_rational(Q(0));
  const Q q = parse_q(t.str());
  return make_rational(Q(2) * q / (Q(1) + q * q));
}

std::string HalfAngle::str() const { return infinite ? "inf" : t.str(); }

HalfAngle HalfAngle::parse(std::string_view text) {
  if (text == "inf" || text == "infinity" || text == "+inf") return at_infinity();
  return of(parse_rational(text));
}

bool contact_less(const fast::Contact& a, const fast::Contact& b) noexcept {
  // enumerate_contacts: all type-A (edge of A, object, vertex of B), then all
  // type-B (vertex of A, object, edge of B).
  const auto key = [](const fast::Contact& c) {
    return c.type == fast::ContactType::A
               ? std::array<std::uint32_t, 4>{0, c.edge, c.object, c.vertex}
               : std::array<std::uint32_t, 4>{1, c.vertex, c.object, c.edge};
  };
  return key(a) < key(b);
}

std::string cedge_label(const std::vector<fast::Contact>& contacts) {
  std::string s = "{";
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (i) s += ",";
    s += fast::label(contacts[i]);
  }
  return s + "}";
}

bool interiors_overlap(const std::vector<Point>& p, const std::vector<Point>& q) {
  std::vector<slice_detail::Point_2> pp, qq;
  for (const Point& x : p) pp.push_back(slice_detail::to_point(x));
  for (const Point& x : q) qq.push_back(slice_detail::to_point(x));
  return slice_detail::interiors_overlap_exact(pp, qq);
}

bool placement_overlaps(const fast::Task& task, const HalfAngle& t, const Point& position) {
  const int shift = slice_detail::scale_shift(task);
  const slice_detail::ExactTask et = slice_detail::exact_task(task, shift);
  const slice_detail::ExactRotation r = slice_detail::rotation(t);
  const slice_detail::Q f = slice_detail::pow2(-shift);
  const std::vector<slice_detail::Point_2> placed = slice_detail::placed_moving(
      et.a, r,
      slice_detail::leaf_point(slice_detail::Q(slice_detail::to_q(position.x) * f),
                               slice_detail::Q(slice_detail::to_q(position.y) * f)));
  for (const slice_detail::ExactPolygon& b : et.b) {
    if (slice_detail::interiors_overlap_exact(placed, b.v)) return true;
  }
  return false;
}

namespace slice_detail {

Q to_q(const Rational& r) { return parse_q(r.str()); }
Rational from_q(const Q& q) { return make_rational(q); }

namespace {

[[noreturn]] void bad_task(const std::string& what) {
  throw std::invalid_argument("invalid task for the exact slice: " + what);
}

ExactPolygon exact_polygon(const fast::Polygon& poly, const std::string& path, int shift) {
  ExactPolygon p;
  const Q scale = pow2(-shift);
  const std::size_t n = poly.size();
  if (n < 3) bad_task(path + ": fewer than 3 vertices");
  for (std::size_t i = 0; i < n; ++i) {
    const fast::Vec2 v = poly.vertices[i];
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
      bad_task(path + ".vertices[" + std::to_string(i) + "]: not finite");
    }
    if (shift == 0) {
      p.v.emplace_back(FT(v.x), FT(v.y));
    } else {
      p.v.push_back(leaf_point(Q(Q(v.x) * scale), Q(Q(v.y) * scale)));
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (p.at(i) == p.at(i + 1)) {
      bad_task(path + ".vertices[" + std::to_string(i) + "]: repeated consecutive vertex");
    }
  }
  // Exact simplicity: non-adjacent edges are disjoint; adjacent edges meet only
  // at their shared vertex.
  for (std::size_t i = 0; i < n; ++i) {
    const Segment_2 ei(p.at(i), p.at(i + 1));
    for (std::size_t j = i + 1; j < n; ++j) {
      const Segment_2 ej(p.at(j), p.at(j + 1));
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (!adjacent) {
        if (CGAL::do_intersect(ei, ej)) {
          bad_task(path + ": edges " + std::to_string(i) + " and " + std::to_string(j) +
                   " intersect (the polygon is not simple)");
        }
      } else {
        // Overlap of adjacent edges: a fold-back (collinear, opposite directions).
        const std::size_t a = (j == i + 1) ? i : j;  // edge a ends where edge a+1 starts
        const Point_2& u = p.at(a);
        const Point_2& w = p.at(a + 1);
        const Point_2& x = p.at(a + 2);
        if (CGAL::collinear(u, w, x) && !CGAL::collinear_are_ordered_along_line(u, w, x)) {
          bad_task(path + ": edges " + std::to_string(a) + " and " + std::to_string((a + 1) % n) +
                   " fold back on each other");
        }
      }
    }
  }
  FT area2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    area2 += p.at(i).x() * p.at(i + 1).y() - p.at(i + 1).x() * p.at(i).y();
  }
  if (area2 <= 0) bad_task(path + ": clockwise or degenerate (reverse the vertex order)");
  p.convex.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point_2& prev = p.at(i + n - 1);
    p.convex[i] = CGAL::orientation(prev, p.at(i), p.at(i + 1)) != CGAL::RIGHT_TURN;
  }
  return p;
}

}  // namespace

ExactTask exact_task(const fast::Task& task, int shift) {
  ExactTask t;
  t.a = exact_polygon(task.moving, "moving", shift);
  if (task.statics.empty()) bad_task("no static object");
  for (std::size_t k = 0; k < task.statics.size(); ++k) {
    t.b.push_back(exact_polygon(task.statics[k], "static[" + std::to_string(k) + "]", shift));
  }
  return t;
}

int scale_shift(const fast::Task& task) {
  double m = 0.0;
  const auto add = [&](const fast::Polygon& p) {
    for (const fast::Vec2& v : p.vertices) {
      if (std::isfinite(v.x)) m = std::max(m, std::fabs(v.x));
      if (std::isfinite(v.y)) m = std::max(m, std::fabs(v.y));
    }
  };
  add(task.moving);
  for (const fast::Polygon& b : task.statics) add(b);
  if (!(m >= 0x1p64)) return 0;
  return std::ilogb(m);
}

Q pow2(int k) { return Q(std::ldexp(1.0, k)); }

void unscale(Slice& s, int shift) {
  if (shift == 0) return;
  const Q f = pow2(shift);
  const auto r = [&](Rational& x) { x = from_q(Q(to_q(x) * f)); };
  const auto p = [&](Point& x) {
    r(x.x);
    r(x.y);
  };
  const auto d = [&](double& x) { x = std::ldexp(x, shift); };
  for (CFaceSegment& c : s.candidates) {
    p(c.source);
    p(c.target);
  }
  for (SliceFace& f2 : s.faces) p(f2.sample);
  for (SliceVertex& v : s.vertices) p(v.p);
  for (FreeCell& c : s.cells) {
    if (!c.left_unbounded) r(c.x_left);
    if (!c.right_unbounded) r(c.x_right);
    p(c.sample);
    d(c.y_bottom_left);
    d(c.y_bottom_right);
    d(c.y_top_left);
    d(c.y_top_right);
  }
  for (FreeAdjacency& a : s.free_adjacency) r(a.x);
}

ExactRotation rotation(const HalfAngle& t) {
  if (t.infinite) return {Q(-1), Q(0)};
  const Q q = to_q(t.t);
  const Q w = Q(1) + q * q;
  return {Q((Q(1) - q * q) / w), Q(Q(2) * q / w)};
}

bool in_closed_cone(const Vector_2& m1, const Vector_2& m2, const Vector_2& u) {
  // For an opening angle in [0, π): u is in the cone iff it is not clockwise
  // of m1, not counter-clockwise of m2, and not in the opposite cone (the
  // two cross tests alone also accept −m1 when the cone is a single ray).
  if (CGAL::orientation(m1, u) == CGAL::RIGHT_TURN) return false;
  if (CGAL::orientation(u, m2) == CGAL::RIGHT_TURN) return false;
  return CGAL::is_positive(m1 * u) || CGAL::is_positive(m2 * u);
}

std::vector<Candidate> candidates(const ExactTask& task, const ExactRotation& r) {
  std::vector<Candidate> out;
  const ExactPolygon& a = task.a;
  const std::size_t na = a.size();
  // Type-A: edge i of A against convex vertex j of B_k; −R m_i in N_B(b_j).
  for (std::size_t i = 0; i < na; ++i) {
    const Vector_2 rm = r.apply(outward_normal(a, i));
    for (std::size_t k = 0; k < task.b.size(); ++k) {
      const ExactPolygon& b = task.b[k];
      const std::size_t nb = b.size();
      for (std::size_t j = 0; j < nb; ++j) {
        if (!b.convex[j]) continue;
        if (!in_closed_cone(outward_normal(b, j + nb - 1), outward_normal(b, j), -rm)) continue;
        out.push_back({{fast::ContactType::A, static_cast<std::uint32_t>(j),
                        static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(k)},
                       r.place_reflected(b.at(j), a.at(i)),
                       r.place_reflected(b.at(j), a.at(i + 1))});
      }
    }
  }
  // Type-B: convex vertex i of A against edge j of B_k; −n_j in R·N_A(a_i).
  for (std::size_t i = 0; i < na; ++i) {
    if (!a.convex[i]) continue;
    const Vector_2 m1 = r.apply(outward_normal(a, i + na - 1));
    const Vector_2 m2 = r.apply(outward_normal(a, i));
    for (std::size_t k = 0; k < task.b.size(); ++k) {
      const ExactPolygon& b = task.b[k];
      for (std::size_t j = 0; j < b.size(); ++j) {
        if (!in_closed_cone(m1, m2, -outward_normal(b, j))) continue;
        out.push_back({{fast::ContactType::B, static_cast<std::uint32_t>(i),
                        static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(k)},
                       r.place_reflected(b.at(j), a.at(i)),
                       r.place_reflected(b.at(j + 1), a.at(i))});
      }
    }
  }
  return out;
}

std::vector<Point_2> placed_moving(const ExactPolygon& a, const ExactRotation& r,
                                   const Point_2& p) {
  std::vector<Point_2> out;
  out.reserve(a.size());
  for (const Point_2& v : a.v) out.push_back(r.place(p, v));
  return out;
}

namespace {

CGAL::Bbox_2 bbox_of(const std::vector<Point_2>& p) {
  CGAL::Bbox_2 b = p.front().bbox();
  for (const Point_2& x : p) b += x.bbox();
  return b;
}

// Exact points without the lazy machinery: the overlap test decides
// touching configurations, which always need the exact values, so it runs
// on plain rationals.
struct QP {
  Q x, y;
};

std::vector<QP> exact_points(const std::vector<Point_2>& p) {
  std::vector<QP> out;
  out.reserve(p.size());
  for (const Point_2& v : p) out.push_back({CGAL::exact(v.x()), CGAL::exact(v.y())});
  return out;
}

// The ordinates at which the edges of polygon p cross the vertical line x,
// sorted; x must not be the abscissa of a vertex of p.
std::vector<Q> crossings_at(const std::vector<QP>& p, const Q& x) {
  std::vector<Q> ys;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const QP& u = p[i];
    const QP& w = p[(i + 1) % n];
    if ((u.x < x && x < w.x) || (w.x < x && x < u.x)) {
      ys.push_back(u.y + (w.y - u.y) * (x - u.x) / (w.x - u.x));
    }
  }
  std::sort(ys.begin(), ys.end());
  return ys;
}

}  // namespace

bool interiors_overlap_exact(const std::vector<Point_2>& pp, const std::vector<Point_2>& qq) {
  if (!CGAL::do_overlap(bbox_of(pp), bbox_of(qq))) return false;
  const std::vector<QP> p = exact_points(pp);
  const std::vector<QP> q = exact_points(qq);
  // Within an open vertical slab free of vertices and edge crossings, the
  // vertical cross-sections of both polygons keep their combinatorics, so
  // the interiors overlap iff their cross-sections at the slab's middle
  // abscissa overlap, for some slab.
  std::vector<Q> xs;
  for (const QP& v : p) xs.push_back(v.x);
  for (const QP& v : q) xs.push_back(v.x);
  const std::size_t n = p.size();
  const std::size_t m = q.size();
  for (std::size_t i = 0; i < n; ++i) {
    const QP& p0 = p[i];
    const QP& p1 = p[(i + 1) % n];
    for (std::size_t j = 0; j < m; ++j) {
      const QP& q0 = q[j];
      const QP& q1 = q[(j + 1) % m];
      // p0 + s (p1 − p0) = q0 + u (q1 − q0); parallel edges meet, if at all,
      // in a stretch whose ends are vertices (already events).
      const Q d = (p1.x - p0.x) * (q1.y - q0.y) - (p1.y - p0.y) * (q1.x - q0.x);
      if (d == 0) continue;
      const Q s = ((q0.x - p0.x) * (q1.y - q0.y) - (q0.y - p0.y) * (q1.x - q0.x)) / d;
      const Q u = ((q0.x - p0.x) * (p1.y - p0.y) - (q0.y - p0.y) * (p1.x - p0.x)) / d;
      if (s < 0 || s > 1 || u < 0 || u > 1) continue;
      xs.push_back(p0.x + s * (p1.x - p0.x));
    }
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  for (std::size_t s = 0; s + 1 < xs.size(); ++s) {
    const Q xm = (xs[s] + xs[s + 1]) / 2;
    const std::vector<Q> yp = crossings_at(p, xm);
    if (yp.empty()) continue;
    const std::vector<Q> yq = crossings_at(q, xm);
    if (yq.empty()) continue;
    // Interior intervals (yp[0], yp[1]), (yp[2], yp[3]), ... ; both lists sorted.
    std::size_t i = 0, j = 0;
    while (i + 1 < yp.size() && j + 1 < yq.size()) {
      const Q& lo = yp[i] < yq[j] ? yq[j] : yp[i];
      const Q& hi = yp[i + 1] < yq[j + 1] ? yp[i + 1] : yq[j + 1];
      if (lo < hi) return true;
      if (yp[i + 1] < yq[j + 1]) {
        i += 2;
      } else {
        j += 2;
      }
    }
  }
  return false;
}

bool closed_polygons_intersect(const std::vector<Point_2>& p, const std::vector<Point_2>& q) {
  if (!CGAL::do_overlap(bbox_of(p), bbox_of(q))) return false;
  const std::size_t n = p.size();
  const std::size_t m = q.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Segment_2 ep(p[i], p[(i + 1) % n]);
    for (std::size_t j = 0; j < m; ++j) {
      if (CGAL::do_intersect(ep, Segment_2(q[j], q[(j + 1) % m]))) return true;
    }
  }
  // No boundary contact: one contains the other or they are disjoint.
  return CGAL::bounded_side_2(q.begin(), q.end(), p.front(), K()) != CGAL::ON_UNBOUNDED_SIDE ||
         CGAL::bounded_side_2(p.begin(), p.end(), q.front(), K()) != CGAL::ON_UNBOUNDED_SIDE;
}

}  // namespace slice_detail

}  // namespace gur::exact
