// Helpers shared by the estimator and identification tests: every double of
// an estimator state (to check that none is a NaN), the default task's
// contacts by name, and estimators built from them.
#pragma once

#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "gur/fast/estimator.hpp"
#include "gur/fast/task.hpp"

namespace estimator_test {

using namespace gur::fast;

inline void push(std::vector<double>& v, double x) { v.push_back(x); }
inline void push(std::vector<double>& v, Vec2 p) {
  v.push_back(p.x);
  v.push_back(p.y);
}
inline void push(std::vector<double>& v, const Bounded& b) {
  v.push_back(b.value);
  v.push_back(b.err);
}
inline void push(std::vector<double>& v, const BoundedPoint& b) {
  push(v, b.p);
  v.push_back(b.err);
}

/// Every double of a state (the fields of estimator.hpp and of the structs
/// they hold).
inline std::vector<double> doubles_of(const EstimatorState& s) {
  std::vector<double> v;
  for (const BetaSet* set : {&s.beta_range.outer, &s.beta_range.inner}) {
    for (const BetaInterval& i : set->iv) {
      push(v, i.lo);
      push(v, i.hi);
    }
  }
  push(v, s.beta_e);
  push(v, s.c_o.x);
  push(v, s.c_o.y);
  push(v, s.c_o.phi);
  const ContactVertex& cv = s.vertex;
  push(v, cv.region.vertex);
  push(v, cv.region.vertex_err);
  push(v, cv.region.eps_v);
  push(v, cv.region.a);
  push(v, cv.region.b);
  push(v, cv.region.edge_err);
  push(v, cv.region.eps_e);
  push(v, cv.distance);
  push(v, cv.offset);
  push(v, cv.estimate);
  push(v, cv.radius);
  push(v, cv.normal_width);
  push(v, s.vertex_T);
  push(v, s.edge.psi_W);
  push(v, s.edge.d_W);
  push(v, s.edge.psi_T);
  push(v, s.edge.d_T);
  push(v, s.geometry.vertex);
  push(v, s.geometry.edge_normal);
  push(v, s.geometry.edge_d);
  push(v, s.geometry_err.vertex);
  push(v, s.geometry_err.normal);
  push(v, s.geometry_err.d);
  push(v, s.face.phi);
  push(v, s.face.normal);
  push(v, s.face.normal_err);
  push(v, s.face.psi);
  push(v, s.face.d);
  push(v, s.face.dpsi_dphi);
  push(v, s.face.dd_dphi);
  push(v, s.face_residual);
  return v;
}

/// Every field of a ContactVertex as bits (enums by value, doubles by their
/// bits), to compare two bit for bit.
inline std::vector<std::uint64_t> vertex_bits(const ContactVertex& cv) {
  std::vector<std::uint64_t> b{static_cast<std::uint64_t>(cv.input),
                               static_cast<std::uint64_t>(cv.kind),
                               static_cast<std::uint64_t>(cv.estimate_case)};
  const VertexRegion& r = cv.region;
  for (double x : {r.vertex.x,
                   r.vertex.y,
                   r.vertex_err,
                   r.eps_v,
                   r.a.x,
                   r.a.y,
                   r.b.x,
                   r.b.y,
                   r.edge_err,
                   r.eps_e,
                   cv.distance.value,
                   cv.distance.err,
                   cv.offset.value,
                   cv.offset.err,
                   cv.estimate.p.x,
                   cv.estimate.p.y,
                   cv.estimate.err,
                   cv.radius.value,
                   cv.radius.err,
                   cv.normal_width.value,
                   cv.normal_width.err}) {
    b.push_back(std::bit_cast<std::uint64_t>(x));
  }
  return b;
}

inline bool has_nan(const EstimatorState& s) {
  for (const double x : doubles_of(s)) {
    if (std::isnan(x)) return true;
  }
  return false;
}

/// The default peg-in-hole's contacts used by the hand-worked cases (see
/// float/src/default_task.cpp): A = [(−5, 0), (5, 0), (5, 40), (−5, 40)],
/// B = [w0 (−30, −20), w1 (30, −20), w2 (30, 0), w3 (5.2, 0), w4 (5.2, −15),
/// w5 (−5.2, −15), w6 (−5.2, 0), w7 (−30, 0)], ε = 0.05, ε_t = 0.01.
/// Contact{type, vertex, edge, object}.
inline constexpr Contact kLeftWall{ContactType::B, 0, 5, 0};   // A.v0 on w5→w6 (x = −5.2)
inline constexpr Contact kRightWall{ContactType::B, 1, 3, 0};  // A.v1 on w3→w4 (x = 5.2)
inline constexpr Contact kBottomV1{ContactType::B, 1, 4, 0};   // A.v1 on w4→w5 (y = −15)
inline constexpr Contact kRightSide{ContactType::A, 3, 1, 0};  // A.e1 (x_T = 5) on w3
inline constexpr Contact kLeftSide{ContactType::A, 6, 3, 0};   // A.e3 (x_T = −5) on w6

inline ContactEstimator make(const Task& t, const Contact& c) {
  EstimatorCreated made = ContactEstimator::create(t, c);
  REQUIRE(made);
  return *made.estimator;
}

inline ContactEstimator make(const Contact& c) { return make(default_task(), c); }

}  // namespace estimator_test
