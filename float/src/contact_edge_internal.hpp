// Private entry points of contact_edge.cpp for the estimator's hot path.
// Not installed, not part of the API.
#pragma once

#include "gur/fast/contact_edge.hpp"

namespace gur::fast::detail {

/// update(old, obs) written into `out` (which may not alias `old`):
/// out = update(old, obs).range, returns update(old, obs).kind. The same
/// operations as update(), without building the RangeUpdate.
RangeKind update_into(const BetaRange& old, const EdgeObservation& obs, BetaRange& out) noexcept;

}  // namespace gur::fast::detail

namespace gur::fast::detail {

/// estimated_edge(o, beta_e, V_e) with V_e already expressed in {T} at c_o:
/// vertex_estimate_T = to_frame_T(o.c_o, V_e).p (identical results).
EstimatedEdge estimated_edge(const ObservedContact& o, const Bounded& beta_e,
                             const BoundedPoint& vertex_estimate_W,
                             const BoundedPoint& vertex_estimate_T) noexcept;

}  // namespace gur::fast::detail
