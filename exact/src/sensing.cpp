// The sensing tolerance in the exact reference (sensing.hpp): the grown radii
// and the grown features.
#include "gur/exact/sensing.hpp"

#include "numeric.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

using namespace detail;

Enclosure sensed_radius(double eps, fast::Vec2 q0, const fast::SensingTolerance& s, unsigned bits) {
  if (fast::is_zero(s)) return {eps, eps};
  const mpfr_prec_t p = working_prec(bits);
  const Q qx = to_q(q0.x), qy = to_q(q0.y);
  const Ival h = sqrt(Ival(qx * qx + qy * qy, p));  // |q₀|, enclosed
  const Ival e = Ival::of_double(eps, p);
  const Ival r = e + Ival::of_double(s.delta_p, p) + (h + e) * Ival::of_double(s.delta_phi, p);
  return to_enclosure(r);
}

fast::ContactFeatures sensed_features(const fast::ContactFeatures& f,
                                      const fast::SensingTolerance& s, unsigned bits) {
  if (f.type != fast::ContactType::B || fast::is_zero(s)) return f;
  fast::ContactFeatures g = f;
  g.vertex.eps = sensed_radius(f.vertex.eps, f.vertex.p, s, bits).hi;
  return g;
}

SensedEdge sensed_edge(const fast::ContactFeatures& f, const fast::SensingTolerance& s,
                       unsigned bits) {
  SensedEdge out;
  out.f = f;
  out.eps_a = out.eps_b = f.edge.eps;
  if (f.type != fast::ContactType::A || fast::is_zero(s)) return out;
  out.active = true;
  out.eps_a = sensed_radius(f.edge.eps, f.edge.a, s, bits).hi;
  out.eps_b = sensed_radius(f.edge.eps, f.edge.b, s, bits).hi;
  out.delta_phi = s.delta_phi;
  return out;
}

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
