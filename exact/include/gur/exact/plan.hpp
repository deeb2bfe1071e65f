// The C-path planner of `gur plan` (SPEC §7; docs/plan.md): a compliant
// plan within the exact C-slice of one orientation, searched with
// Boost.Graph's Dijkstra over the slice's contact graph G_contact. CGAL-free
// header; the search is in exact/src/plan.cpp.
//
// The plan is the natural compliant one: from a free start, one free motion
// (the approach) to the nearest contact configuration — the shortest
// straight motion onto C_contact, which lies in C_free since the open disk
// it spans holds no point of C_contact — then C-arcs along the pieces of
// C_contact (each piece of the exact slice is one C-item restricted to the
// slice: one C-face between two C-edges), along the shortest path of
// G_contact, to the goal; a free goal is left by the mirror image of the
// approach (the departure from the goal's nearest contact configuration).
// Cost: path length in (x, y, L·φ) (here φ is constant: the length in
// (x, y)). Free transfers between contact configurations (G_free) are never
// planned: that is the choice of the compliant planners the paper cites,
// which replace ambiguous free motions by contact motions.
#pragma once

#include <string>

#include "gur/exact/slice.hpp"
#include "gur/fast/budget.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"
#include "gur/motion/plan.hpp"

namespace gur::exact {

struct PlanRequest {
  fast::Config from;
  fast::Config to;
  /// The L that scales φ in path lengths; 0: characteristic_length(task.moving).
  double length = 0.0;
  /// Distances within relative_tolerance · motion::task_scale(task) count
  /// as equal (a configuration on a piece, at a C-edge).
  double relative_tolerance = 1e-9;
};

enum class PlanStatus : unsigned char {
  ok,
  invalid_request,      ///< a non-finite configuration or length
  orientations_differ,  ///< from.phi ≠ to.phi: only one C-slice is planned in
  same_configuration,   ///< from and to are the same configuration (within the tolerance)
  start_inside,         ///< from is in the interior of the C-obstacle
  goal_inside,          ///< to is in the interior of the C-obstacle
  not_connected,        ///< no compliant path: another component of G_contact
};
/// "ok", "invalid_request", "orientations_differ", "same_configuration",
/// "start_inside", "goal_inside", "not_connected".
const char* to_string(PlanStatus s) noexcept;

/// Where a configuration lies in the slice.
enum class Place : unsigned char { free, contact, inside };

struct PlanResult {
  PlanStatus status = PlanStatus::invalid_request;
  std::string message;  ///< why, when not ok
  motion::Plan plan;    ///< the plan, when ok (task, length, segments)
  double cost = 0.0;    ///< its length in (x, y, L·φ)
  Place start = Place::free;
  Place goal = Place::free;
  /// The exact C-slice searched, at the rational t = tan(φ/2) nearest
  /// from.phi (HalfAngle::near(φ, 1e-12)); empty when the request was refused
  /// before it was computed.
  Slice slice;
};

/// Plans from `request.from` to `request.to` in the C-slice at from.phi.
/// Precondition: a valid task (fast::validate without errors).
PlanResult plan_path(const fast::Task& task, const PlanRequest& request);
/// The same under a budget (the exact slice's stages; throws
/// fast::BudgetExceeded).
PlanResult plan_path(const fast::Task& task, const PlanRequest& request,
                     const fast::Budget& budget);

}  // namespace gur::exact
