// Internal to gur::exact: the exact kernel shared by the slice, the Minkowski
// second opinion and the partition (Epeck; conversions between the
// CGAL-free public numbers and CGAL's; the candidate C-face segments; the
// exact overlap predicates). Included only by exact/src/*.cpp.
#pragma once

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <cstdint>
#include <vector>

#include "gur/exact/slice.hpp"
#include "gur/fast/task.hpp"

namespace gur::exact::slice_detail {

using K = CGAL::Epeck;
using FT = K::FT;
using Q = FT::Exact_type;  // an exact rational (GMP)
using Point_2 = K::Point_2;
using Vector_2 = K::Vector_2;
using Segment_2 = K::Segment_2;

Q to_q(const Rational& r);
Rational from_q(const Q& q);
inline FT to_ft(const Rational& r) { return FT(to_q(r)); }
inline Rational from_ft(const FT& x) { return from_q(CGAL::exact(x)); }
inline Point_2 to_point(const Point& p) { return Point_2(to_ft(p.x), to_ft(p.y)); }
inline Point from_point(const Point_2& p) { return {from_ft(p.x()), from_ft(p.y())}; }

/// A polygon with exact vertices and, per vertex, whether it is convex or
/// straight (interior angle ≤ π: the only vertices that can touch from
/// outside).
struct ExactPolygon {
  std::vector<Point_2> v;
  std::vector<bool> convex;
  std::size_t size() const noexcept { return v.size(); }
  const Point_2& at(std::size_t i) const { return v[i % v.size()]; }
};

/// A task with every double converted to the rational it is.
struct ExactTask {
  ExactPolygon a;               ///< moving, in {T}
  std::vector<ExactPolygon> b;  ///< static, in {W}
};
/// The task scaled by 2^−shift (exactly), see scale_shift.
ExactTask exact_task(const fast::Task& task, int shift = 0);

/// The exact slice's combinatorics do not change when every coordinate is
/// multiplied by a power of two; its CGAL sweep does not survive interval
/// filters that overflow (coordinates near 1e200 have products beyond the
/// double range, and CGAL's SSE interval code then loses the enclosure:
/// inconsistent predicates, a segfault inside the sweep). The shift k ≥ 0
/// with which the task's largest coordinate magnitude, times 2^−k, lies in
/// [1, 2) when it is at least 2^64 (0 otherwise: ordinary tasks are computed
/// unscaled). Small magnitudes need no shift (underflow is sound in the
/// filters).
int scale_shift(const fast::Task& task);
/// 2^k as an exact rational, |k| ≤ 1023.
Q pow2(int k);
/// Every exact number of a slice computed on the task scaled by 2^−shift,
/// multiplied back by 2^shift (the doubles for drawing too).
void unscale(Slice& s, int shift);

/// Exact values as leaves of the lazy kernel: computed on Q and wrapped, so
/// that reading them back (CGAL::exact) costs nothing. Constructions on FT
/// build lazy DAGs whose exact evaluation dominates the slice's cost.
inline Point_2 leaf_point(const Q& x, const Q& y) { return Point_2(FT(x), FT(y)); }
inline Q qx(const Point_2& p) { return CGAL::exact(p.x()); }
inline Q qy(const Point_2& p) { return CGAL::exact(p.y()); }

/// R(φ) at a rational t (or t = ∞), exactly.
struct ExactRotation {
  Q c = 1;
  Q s = 0;
  Vector_2 apply(const Vector_2& v) const {
    const Q x = CGAL::exact(v.x()), y = CGAL::exact(v.y());
    return Vector_2(FT(Q(c * x - s * y)), FT(Q(s * x + c * y)));
  }
  /// p + R v, as a leaf point.
  Point_2 place(const Point_2& p, const Point_2& v) const {
    const Q x = qx(v), y = qy(v);
    return leaf_point(Q(qx(p) + c * x - s * y), Q(qy(p) + s * x + c * y));
  }
  /// p − R v, as a leaf point.
  Point_2 place_reflected(const Point_2& p, const Point_2& v) const {
    const Q x = qx(v), y = qy(v);
    return leaf_point(Q(qx(p) - c * x + s * y), Q(qy(p) - s * x - c * y));
  }
};
ExactRotation rotation(const HalfAngle& t);

/// The outward normal of edge i of a CCW polygon (not normalized): the edge
/// direction turned by −90°.
inline Vector_2 outward_normal(const ExactPolygon& p, std::size_t i) {
  const Vector_2 d = p.at(i + 1) - p.at(i);
  return Vector_2(d.y(), -d.x());
}

/// Whether u lies in the closed cone spanned by m1 then m2 counter-clockwise,
/// whose opening angle is in [0, π) (the normal cone of a convex or straight
/// vertex).
bool in_closed_cone(const Vector_2& m1, const Vector_2& m2, const Vector_2& u);

/// A candidate C-face segment (see CFaceSegment).
struct Candidate {
  fast::Contact contact;
  Point_2 source;
  Point_2 target;
};

/// Every candidate segment of the task at rotation r, in the order of
/// fast::enumerate_contacts.
std::vector<Candidate> candidates(const ExactTask& task, const ExactRotation& r);

/// The vertices of A placed at position p with rotation r: p + R a_i.
std::vector<Point_2> placed_moving(const ExactPolygon& a, const ExactRotation& r, const Point_2& p);

/// Interiors of two simple CCW polygons overlap: exact in every case
/// (touching along edges or at vertices included), by a vertical slab sweep.
bool interiors_overlap_exact(const std::vector<Point_2>& p, const std::vector<Point_2>& q);

/// The closed polygons intersect. Equals interiors_overlap_exact whenever the
/// placement is not a contact configuration (a point off every candidate
/// segment); much cheaper.
bool closed_polygons_intersect(const std::vector<Point_2>& p, const std::vector<Point_2>& q);

}  // namespace gur::exact::slice_detail
