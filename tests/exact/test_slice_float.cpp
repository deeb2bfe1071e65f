// The cross-check of the float C-slice (gur::fast::compute_slice) against the
// exact one: a float slice that does not say "uncertain" has exactly the
// exact slice's boundary pieces, contacts and C-edge labels, and its vertices
// lie within their stated bounds of the exact ones. (This lives here until
// compare/ takes it over.)
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <sstream>

#include "gur/exact/slice.hpp"
#include "gur/fast/slice.hpp"
#include "gur/fast/task.hpp"
#include "task_gen.hpp"

using namespace gur;
using exact::HalfAngle;

namespace {

fast::Polygon with_eps(std::vector<fast::Vec2> v) {
  fast::Polygon p;
  p.vertices = std::move(v);
  p.eps.assign(p.vertices.size(), 0.001);
  p.eps_t.assign(p.vertices.size(), 0.0);
  return p;
}

// The float rotation of a rational t: the doubles nearest-ish the exact
// cosine and sine, with the width of their enclosures as the bound.
struct FloatRotation {
  fast::Rotation r;
  double err;
};
FloatRotation float_rotation(const exact::Slice& s) {
  return {{s.cos.value, s.sin.value}, std::max(s.cos.hi - s.cos.lo, s.sin.hi - s.sin.lo)};
}

std::multiset<std::string> exact_signatures(const exact::Slice& s) {
  std::multiset<std::string> out;
  for (const auto& p : s.pieces) {
    if (p.kind != exact::PieceKind::boundary) continue;
    out.insert(exact::cedge_label(p.contacts) + " " +
               exact::cedge_label(s.vertices[p.source].contacts) + " " +
               exact::cedge_label(s.vertices[p.target].contacts));
  }
  return out;
}

std::multiset<std::string> float_signatures(const fast::Slice& s) {
  std::multiset<std::string> out;
  for (const auto& p : s.pieces) {
    out.insert(exact::cedge_label({p.contact}) + " " +
               exact::cedge_label(s.vertices[p.source].contacts) + " " +
               exact::cedge_label(s.vertices[p.target].contacts));
  }
  return out;
}

struct Outcome {
  bool certified = false;
  bool agrees = true;
  std::string why;
};

// Compares the float slice at the rounded rotation of t with the exact slice.
Outcome compare(const fast::Task& task, const HalfAngle& t) {
  Outcome o;
  const exact::Slice ex = exact::compute_slice(task, t);
  const FloatRotation fr = float_rotation(ex);
  const fast::Slice fl = fast::compute_slice(task, fr.r, fr.err);
  if (fl.uncertain) return o;
  o.certified = true;
  if (exact_signatures(ex) != float_signatures(fl)) {
    o.agrees = false;
    o.why = "the pieces differ";
    return o;
  }
  for (const auto& v : fl.vertices) {
    // Only vertices of reported pieces are compared (the float slice also
    // lists the ends of pieces it found not to be on the boundary).
    const bool used = std::any_of(fl.pieces.begin(), fl.pieces.end(), [&](const auto& p) {
      return &fl.vertices[p.source] == &v || &fl.vertices[p.target] == &v;
    });
    if (!used) continue;
    const auto it =
        std::find_if(ex.vertices.begin(), ex.vertices.end(),
                     [&](const exact::SliceVertex& e) { return e.contacts == v.contacts; });
    if (it == ex.vertices.end()) {
      o.agrees = false;
      o.why = "a float vertex has no exact twin: " + exact::cedge_label(v.contacts);
      return o;
    }
    const auto off = [](double x, const exact::Rational& r) {
      return x < r.lo ? r.lo - x : (x > r.hi ? x - r.hi : 0.0);
    };
    if (off(v.p.x, it->p.x) > v.err || off(v.p.y, it->p.y) > v.err) {
      std::ostringstream os;
      os.precision(17);
      os << "vertex " << exact::cedge_label(v.contacts) << " at (" << v.p.x << ", " << v.p.y
         << ") is farther than " << v.err << " from (" << it->p.x.value << ", " << it->p.y.value
         << ")";
      o.agrees = false;
      o.why = os.str();
      return o;
    }
  }
  return o;
}

std::vector<fast::Vec2> star(std::mt19937& rng, fast::Vec2 c, double radius, int n) {
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<fast::Vec2> v;
  const double turn = unit(rng);
  for (int i = 0; i < n; ++i) {
    const double th = 2 * std::numbers::pi * (i + turn + 0.45 * unit(rng)) / n;
    const double r = radius * (0.3 + 0.7 * unit(rng));
    v.push_back({c.x + r * std::cos(th), c.y + r * std::sin(th)});
  }
  return v;
}

}  // namespace

TEST_CASE("float slice: the peg-in-hole is certified at 0.05 and uncertain at 0",
          "[slice][float]") {
  const fast::Task task = fast::default_task();
  // At φ = 0 the peg's sides lie along the hole's walls: exact ties, which a
  // float path cannot certify.
  const exact::Slice ex0 = exact::compute_slice(task, HalfAngle::of("0"));
  const fast::Slice fl0 = fast::compute_slice(task, {1.0, 0.0}, 0.0);
  CHECK(fl0.uncertain);
  CHECK(fl0.uncertain_decisions > 0);
  (void)ex0;
  const Outcome o = compare(task, HalfAngle::near(0.05, 1e-9));
  CHECK(o.certified);
  INFO(o.why);
  CHECK(o.agrees);
  // compute_slice(task, φ) uses libm's cos and sin: same pieces.
  const fast::Slice a = fast::compute_slice(task, 0.05);
  CHECK_FALSE(a.uncertain);
  CHECK(float_signatures(a) ==
        exact_signatures(exact::compute_slice(task, HalfAngle::near(0.05, 1e-9))));
}

TEST_CASE("float slice: certified on most generic random tasks, and then equal to the exact one",
          "[slice][float]") {
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> nv(3, 6), num(-50, 50), den(1, 16);
  int certified = 0;
  const int cases = 60;
  for (int i = 0; i < cases; ++i) {
    fast::Task task;
    task.moving = with_eps(star(rng, {0, 0.5}, 1.0, nv(rng)));
    task.statics.push_back(with_eps(star(rng, {0.3, -0.8}, 1.0, nv(rng))));
    if (i % 3 == 0) task.statics.push_back(with_eps(star(rng, {2.5, 0.0}, 1.0, nv(rng))));
    const HalfAngle t = HalfAngle::of(std::to_string(num(rng)) + "/" + std::to_string(den(rng)));
    const Outcome o = compare(task, t);
    INFO("case " << i << " at t = " << t.str() << ": " << o.why);
    CHECK(o.agrees);
    certified += o.certified;
  }
  // Random inputs are generic: nearly all slices should be certified.
  CHECK(certified >= cases * 9 / 10);
}

TEST_CASE("float slice: never wrong, certified or not", "[slice][float][random]") {
  rc::prop(
      "at random rational t on random valid tasks, a float slice that is not "
      "uncertain has the exact slice's pieces, labels and C-edges, within its bounds",
      [] {
        fast::Task task;
        const bool snap = *rc::gen::arbitrary<bool>();
        task.moving = *gur::testing::star_polygon({0.0, 0.5}, 1.0, 3, 7, snap);
        const int statics = *rc::gen::inRange(1, 3);
        for (int k = 0; k < statics; ++k) {
          task.statics.push_back(*gur::testing::star_polygon({2.5 * k, -0.5}, 1.0, 3, 7, snap));
        }
        const int n = *rc::gen::inRange(-60, 61);
        const int d = *rc::gen::inRange(1, 13);
        const HalfAngle t = HalfAngle::of(std::to_string(n) + "/" + std::to_string(d));
        const Outcome o = compare(task, t);
        RC_CLASSIFY(o.certified, "certified");
        RC_ASSERT(o.agrees);
      });
  rc::prop(
      "on rectilinear tasks at t in {0, 1, -1, inf} (ties everywhere) a float slice "
      "that is not uncertain is the exact one",
      [] {
        fast::Task task;
        const int w = *rc::gen::inRange(1, 4), h = *rc::gen::inRange(1, 4);
        task.moving = with_eps({{0, 0}, {1.0 * w, 0}, {1.0 * w, 1.0 * h}, {0, 1.0 * h}});
        const int bw = *rc::gen::inRange(2, 6), bh = *rc::gen::inRange(1, 4);
        task.statics.push_back(
            with_eps({{-3, -4}, {-3.0 + bw, -4}, {-3.0 + bw, -4.0 + bh}, {-3, -4.0 + bh}}));
        const HalfAngle t = *rc::gen::element(HalfAngle::of("0"), HalfAngle::of("1"),
                                              HalfAngle::of("-1"), HalfAngle::at_infinity());
        const Outcome o = compare(task, t);
        RC_ASSERT(o.agrees);
      });
}
