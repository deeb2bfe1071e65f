// Actual geometry inside the tolerances, and contacts realized with it: the
// ground truth that soundness checks need (SPEC §5), shared by the CLI demo,
// the compare/ generators and users' own property tests. Standard library
// only; computations in long double.
//
// The constraint set sampled (SPEC §3, with a margin m, default 2⁻²⁰):
//   * every actual vertex i of every polygon lies in the closed disk of
//     radius ε_i·(1 − m) around its nominal position;
//   * every actual edge j (from vertex j to j+1) has a length within
//     l_j ± 2·ε_te,j·(1 − m), ε_te,j = max(ε_t[j], ε_t[j+1]) (the edge's ε_te,
//     task.hpp), l_j the nominal length.
// Each polygon is drawn on its own (A in {T}, each B_k in {W}); the task's
// name, units and radii are copied. The margin keeps the actual geometry
// strictly inside the model, so that rounding a realized configuration to
// doubles (which moves the contact by ~u·|c|) still leaves a contact of a
// geometry inside the model; with ε = 0 there is no margin and a realized
// contact is exact only for exactly representable inputs.
//
// How it is sampled (draw_actual_task): vertex 0 uniformly in its disk (or on
// its boundary with probability `boundary_probability`); vertex i = 1 … n−2
// on the circle of radius L around vertex i−1, L uniform in the admissible
// lengths of edge i−1 that reach disk i (an end of that range with
// probability boundary_probability), at an angle uniform on the arc of that
// circle inside disk i (an end of the arc, i.e. on disk i's boundary, with
// probability boundary_probability); the last vertex at an intersection of
// the circles of admissible radii around vertices n−2 and 0, kept when it is
// in its disk. A polygon that fails `max_restarts` times is drawn with the
// fallback: every vertex within min(ε_i, ε_t,i)·(1 − m) of nominal, which
// always satisfies both constraints (|Δl_j| ≤ ε_t[j] + ε_t[j+1] ≤ 2ε_te,j).
// Every drawn polygon is checked in long double after rounding to doubles
// and redrawn if the rounding left the constraint set (the check uses the
// margin m/2). Random numbers: the raw output of std::mt19937_64 (fully
// specified by the standard) turned into doubles by gur itself, not by
// std::uniform_real_distribution (whose output differs between standard
// libraries); results can still differ in the last bits between libms
// (cosl, sinl).
//
// A realized contact (realize_contact): the configuration at which the
// actual contact vertex lies on the actual contact edge's supporting line,
// at a given orientation, either at a given point of the actual edge or
// nearest to an approximate configuration; with the actual deviation β of
// the contact edge, the actual vertex in {W} and a residual that says how
// well the rounded configuration realizes the contact.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"

namespace gur::fast {

struct ActualOptions {
  /// Relative margin inside every disk and length tolerance (≥ 0, < 1).
  double margin = 0x1p-20;
  /// Probability that a sampled vertex is put on the boundary of the region
  /// it may lie in (the extremes are where soundness bugs show).
  double boundary_probability = 0.3;
  /// Attempts per polygon before the fallback.
  int max_restarts = 200;
};

/// An actual task: the nominal task with actual vertices.
struct ActualTask {
  Task task;
  /// How many polygons were drawn with the fallback (see above).
  std::uint32_t fallbacks = 0;
};

/// Draws an actual task inside the tolerances of `nominal` (see above).
/// Deterministic for a given seed (on one platform). Precondition: nominal
/// is valid (validate()).
ActualTask draw_actual_task(const Task& nominal, std::uint64_t seed, const ActualOptions& opt = {});
/// The same with a caller's generator (advanced by the draw).
ActualTask draw_actual_task(const Task& nominal, std::mt19937_64& rng,
                            const ActualOptions& opt = {});

/// How far an actual task is from its nominal one, relative to the
/// tolerances: vertex_ratio = max |actual − nominal|/ε over the vertices,
/// length_ratio = max |l − l₀|/(2ε_te) over the edges (0/0 counts as 0, a
/// non-zero deviation with a zero tolerance as +∞). `inside` when both are
/// at most 1 (and the structure matches); `worst` names the largest.
struct ToleranceCheck {
  bool inside = false;
  double vertex_ratio = 0.0;
  double length_ratio = 0.0;
  std::string worst;
};
ToleranceCheck check_tolerances(const Task& nominal, const Task& actual);

/// The actual deviation β of an edge's orientation: the angle from the
/// nominal edge direction to the actual one, in (−π, π] (own frame).
/// Precondition: c exists in both tasks.
double actual_beta(const Task& nominal, const Task& actual, const Contact& c);

/// A basic contact realized with an actual geometry.
struct RealizedContact {
  /// false when the contact does not exist in both tasks (or their polygons
  /// differ in size), the actual edge is degenerate or an input is not
  /// finite (then every other field is 0).
  bool ok = false;
  /// The configuration (doubles) at which the actual contact holds, up to
  /// `residual`.
  Config c;
  /// The actual contact vertex in its own frame ({T} for type-B, {W} for
  /// type-A) and in {W} at c.
  Vec2 vertex_own;
  Vec2 vertex_W;
  /// The actual contact edge's endpoints in its own frame.
  Vec2 edge_a;
  Vec2 edge_b;
  /// The actual deviation of the contact edge's orientation (actual_beta).
  double beta = 0.0;
  /// Where the contact point lies on the actual edge: a + t(b − a).
  double t = 0.0;
  /// The signed distance of the actual vertex, placed by the rounded c, from
  /// the actual edge's supporting line (positive on the edge polygon's outer
  /// side), in long double: the realized contact is exact up to it.
  double residual = 0.0;
  /// Whether, at c.phi and with t strictly inside (0, 1), the actual wedge of
  /// the vertex's polygon at the contact vertex lies on the outer side of
  /// the actual edge (the contact is locally realizable without
  /// interpenetration). False when t is not inside (0, 1).
  bool free_side = false;
};

/// The configuration at orientation phi at which the actual contact vertex
/// touches the actual edge at a + t(b − a) (t may be outside [0, 1]: then
/// only the supporting line is touched).
RealizedContact realize_contact(const Task& nominal, const Task& actual, const Contact& c,
                                double phi, double t);

/// The configuration at approx.phi nearest to approx (moved along the
/// actual C-face's normal) at which the actual contact vertex lies on the
/// actual edge's supporting line.
RealizedContact realize_contact_near(const Task& nominal, const Task& actual, const Contact& c,
                                     const Config& approx);

}  // namespace gur::fast
