// Hand-made contact features for the test suites: one basic contact's
// vertex and edge given directly (no task), and the default task's contact
// used as a running example.
#pragma once

#include "gur/fast/task.hpp"

namespace gur::testing {

/// The features of a basic contact of type t: vertex v with radius eps_v,
/// edge a → b with radius eps_e and orientation tolerance eps_te.
inline fast::ContactFeatures features(fast::ContactType t, fast::Vec2 v, double eps_v, fast::Vec2 a,
                                      fast::Vec2 b, double eps_e, double eps_te) {
  fast::ContactFeatures f;
  f.type = t;
  f.vertex.p = v;
  f.vertex.eps = eps_v;
  f.edge.a = a;
  f.edge.b = b;
  f.edge.eps = eps_e;
  f.edge.eps_t = eps_te;
  return f;
}

/// A type-B contact: A's vertex vT (in {T}) against B's edge a → b (in {W}).
inline fast::ContactFeatures features_b(fast::Vec2 vT, double eps_v, fast::Vec2 a, fast::Vec2 b,
                                        double eps_e, double eps_te = 0.0) {
  return features(fast::ContactType::B, vT, eps_v, a, b, eps_e, eps_te);
}

/// The peg-in-hole's corner v1 = (5, 0) of A against the hole's bottom
/// e4 = (5.2, −15) → (−5.2, −15) (type-B, B:A.v1-B0.e4).
inline fast::ContactFeatures peg_bottom() {
  const fast::Task t = fast::default_task();
  return fast::contact_features(t, {fast::ContactType::B, 1, 4, 0});
}

}  // namespace gur::testing
