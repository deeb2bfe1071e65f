// Private to gur::exact: the contact vertex of a placed observation with its
// exact centre and radius, as the estimator needs them (contact_vertex.cpp).
#pragma once

#include "gur/exact/contact_vertex.hpp"
#include "numeric.hpp"
#include "uncertainty_internal.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {
namespace detail {

/// The contact vertex of a placed observation, with the exact centre (in the
/// own frame) and radius at φ_t.
struct VertexExact {
  ContactVertex out;
  QS2 centre_own;
  QS radius;
};
VertexExact vertex_exact(const Obs& o, unsigned bits);

}  // namespace detail
}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
