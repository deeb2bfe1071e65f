// Whether a plan (a C-path, SPEC §7) fits a task: gur::motion::check_plan.
// Standard library and gur::fast only; not for the control cycle (it
// allocates), but for `gur plan --check` and for `gur execute`, which
// refuses a plan with any issue before it starts.
//
// What is checked (docs/plan.md, "Checking a plan"), with a tolerance
// `tol = relative_tolerance · task_scale(task)` on every distance:
//   - the plan's task name is the task's, its length L is positive and
//     finite, it has segments and they meet (n_g of k is n_i of k + 1);
//   - every contact label exists in the task (fast::in_range);
//   - a `free` segment lists no contacts, and its straight path (x, y, φ
//     linear) does not pass through the interior of the nominal C-obstacle:
//     A placed at points of the path at most a quarter of the shortest edge
//     of the task apart (in (x, y, L·φ)) overlaps no B_k by more than tol;
//   - a `carc` segment lists at least one contact; each holds at n_i and at
//     n_g (the configuration on its nominal C-face within tol plus the
//     C-face's float error bound, and the contact point within the edge);
//     at `arc_samples` interior points of its path (the straight path at
//     fixed φ; the C-arc (8)–(9) over the C-item face/edge_from/edge_to when
//     φ changes) every listed contact holds, no other basic contact of the
//     task holds (else the arc crosses a C-edge: it is not within one
//     C-item, or the list misses a contact of the item), and A overlaps no
//     B_k by more than tol (the contact configuration is on the boundary of
//     the C-obstacle, not inside it); where edge_from / edge_to are given,
//     the C-edge of the first contact with the first of them exists at n_i's
//     orientation, every contact of the face and of the C-edge holds there,
//     and n_i, n_g lie between the two C-edges (0 ≤ α ≤ 1 within tol).
// Sampled checks are checks at those points, not certificates between them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"
#include "gur/motion/plan.hpp"

namespace gur::motion {

/// One reason a plan does not fit a task: the JSON path of the offending
/// value in the plan's gur-plan/1 document ("segments[2].contacts[0]",
/// "segments[0].n_g", "task") and what is wrong.
struct PlanIssue {
  std::string path;
  std::string message;

  friend bool operator==(const PlanIssue&, const PlanIssue&) = default;
};

struct PlanCheckOptions {
  /// Distances are accepted within relative_tolerance · task_scale(task).
  double relative_tolerance = 1e-9;
  /// Interior points of each C-arc at which its contacts are checked.
  std::size_t arc_samples = 8;
  /// Whether the plan's "task" must be the task's name.
  bool check_task_name = true;
};

/// The task's size: the largest |coordinate| of a vertex of A (in {T}) and
/// of the B_k (in {W}); 1 for an empty task.
double task_scale(const fast::Task& task) noexcept;

/// relative · task_scale(task): the distance under which two configurations
/// or a configuration and a C-face count as the same.
double plan_tolerance(const fast::Task& task, double relative = 1e-9) noexcept;

/// Whether basic contact c holds at configuration q: |signed distance of q
/// from c's nominal C-face| ≤ tol + the C-face's float error bound, and the
/// contact point lies within the edge (its parameter along the edge within
/// tol of [0, length]). Precondition: fast::in_range(task, c).
struct ContactHold {
  bool holds = false;
  double distance = 0.0;  ///< signed distance from the C-face (positive: free side)
  bool on_edge = false;   ///< the contact point lies within the edge
};
ContactHold contact_holds(const fast::Task& task, const fast::Contact& c, const fast::Config& q,
                          double tol);

/// Whether A placed at q overlaps some B_k by more than tol (q in the
/// interior of the nominal C-obstacle, away from its boundary): a vertex or
/// an edge midpoint of one polygon inside the other farther than tol from
/// its boundary, or two edges crossing with every end farther than tol from
/// the other's line. Touching (a contact configuration) is no overlap.
bool overlaps_obstacle(const fast::Task& task, const fast::Config& q, double tol);

/// Every issue of `plan` against `task`, in document order; empty: the plan
/// fits the task.
std::vector<PlanIssue> check_plan(const Plan& plan, const fast::Task& task,
                                  const PlanCheckOptions& options = {});

}  // namespace gur::motion
