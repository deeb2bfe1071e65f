// The breakpoints of the float C-item list (docs/cell-partition.md §10):
// the roots' enclosures merged where they overlap, circularly, from the half
// turn on; each breakpoint's events and whether it is one orientation; and
// the public angles normalized to φ ∈ (−π, π].
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "slice_partition_internal.hpp"

namespace gur::fast::partition_detail {

// Breakpoints: overlapping root enclosures merged, circularly, starting at
// the half turn and unrolled so that the θ ranges increase.
std::vector<Cluster> Solver::root_clusters() {
  std::sort(roots_.begin(), roots_.end(), [](const Root& x, const Root& y) { return x.lo < y.lo; });
  std::vector<Cluster> cl;
  for (std::size_t i = 0; i < roots_.size(); ++i) {
    if (!cl.empty() && roots_[i].lo <= cl.back().hi) {
      cl.back().hi = std::max(cl.back().hi, roots_[i].hi);
      cl.back().members.push_back(i);
    } else {
      cl.push_back({roots_[i].lo, roots_[i].hi, {i}});
    }
  }
  while (cl.size() > 1 && cl.back().hi - 2 * kPi >= cl.front().lo) {
    Cluster& f = cl.front();
    f.lo = turn_lo(cl.back().lo, -1);
    f.members.insert(f.members.end(), cl.back().members.begin(), cl.back().members.end());
    cl.pop_back();
  }
  // Start at the cluster holding the half turn.
  std::size_t first = 0;
  for (std::size_t c = 0; c < cl.size(); ++c) {
    for (std::size_t m : cl[c].members) {
      if (roots_[m].kind == EventKind::half_turn) first = c;
    }
  }
  std::rotate(cl.begin(), cl.begin() + static_cast<std::ptrdiff_t>(first), cl.end());
  // Unroll so that the θ ranges increase from the half turn on.
  for (std::size_t c = 1; c < cl.size(); ++c) {
    while (cl[c].lo < cl[c - 1].lo) {
      cl[c].lo = turn_lo(cl[c].lo, 1);
      cl[c].hi = turn_hi(cl[c].hi, 1);
    }
  }
  return cl;
}

// One breakpoint per cluster: its θ enclosure, its events, the axis angle
// it is proved at, or whether it may hold several orientations.
void Solver::breakpoints(const std::vector<Cluster>& cl, Partition& out) {
  const std::size_t nb = cl.size();
  stage("breakpoints", nb);
  for (const Cluster& c : cl) {
    step();
    Breakpoint b;
    b.lo = c.lo;
    b.hi = c.hi;
    AxisAngle ax = roots_[c.members.front()].exact;
    bool all_exact = true;
    for (std::size_t m : c.members) {
      const Root& r = roots_[m];
      b.events.push_back(r.kind);
      if (r.exact == AxisAngle::none || r.exact != ax) all_exact = false;
    }
    std::sort(b.events.begin(), b.events.end());
    b.events.erase(std::unique(b.events.begin(), b.events.end()), b.events.end());
    if (all_exact) {
      b.exact = ax;
    } else {
      b.multiple = std::any_of(c.members.begin(), c.members.end(),
                               [&](std::size_t m) { return !roots_[m].simple; });
      // Several simple roots: one orientation when each is proved equal to
      // the first (an exact common factor with a root in both enclosures).
      for (std::size_t m = 1; m < c.members.size() && !b.multiple; ++m) {
        if (!same_root(roots_[c.members.front()], roots_[c.members[m]])) b.multiple = true;
      }
    }
    b.phi = 0.5 * (b.lo + b.hi);
    if (b.exact != AxisAngle::none) {
      // The axis angle, moved by the turns the cluster was unrolled by.
      b.phi = theta_of_axis(b.exact);
      while (b.phi < b.lo - 1.0) b.phi += 2 * kPi;
      while (b.phi > b.hi + 1.0) b.phi -= 2 * kPi;
    }
    out.breakpoints.push_back(b);
  }
}

// Normalize the public angles to φ ∈ (−π, π] (the enclosure moves along).
void normalize_angles(Partition& out) {
  for (Breakpoint& b : out.breakpoints) {
    if (b.exact == AxisAngle::pi) {
      b.phi = kPi;
      b.lo = kPiLo;
      b.hi = kPiHi;
      continue;
    }
    int turns = 0;
    while (b.phi + turns * (2 * kPi) > kPi) --turns;
    while (b.phi + turns * (2 * kPi) <= -kPi) ++turns;
    if (b.exact != AxisAngle::none) {
      // Proved exact: the axis angle's own enclosure.
      b.phi = theta_of_axis(b.exact);
      b.lo = b.exact == AxisAngle::zero ? 0.0 : std::nextafter(b.phi, -kInfinity);
      b.hi = b.exact == AxisAngle::zero ? 0.0 : std::nextafter(b.phi, kInfinity);
      continue;
    }
    if (turns == 0) continue;
    b.phi += turns * (2 * kPi);
    b.lo = turn_lo(b.lo, turns);
    b.hi = turn_hi(b.hi, turns);
  }
}

}  // namespace gur::fast::partition_detail
