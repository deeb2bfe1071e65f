// The float C-item list over all orientations (docs/cell-partition.md §10):
// event polynomials with bounded coefficients, their roots isolated on two
// charts with an exact tier for ties, breakpoints, one float slice per
// interval, critical orientations and C-items. This file runs the stages in
// order (Solver::run); slice_partition_internal.hpp describes the charts and
// names the file of each stage.
#include "gur/fast/slice_partition.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "slice_partition_internal.hpp"

namespace gur::fast {

namespace partition_detail {

std::vector<Sector> make_sectors() {
  std::vector<Sector> s;
  for (int chart = 0; chart < 2; ++chart) {
    const double ext = chart == 0 ? kChart1 : kChart2;
    for (int k = 0; k < kSectorsPerChart; ++k) {
      Sector sc;
      sc.chart = chart;
      sc.x_lo = k == 0 ? -ext : -1.0 + 2.0 * k / kSectorsPerChart;
      sc.x_hi = k == kSectorsPerChart - 1 ? ext : -1.0 + 2.0 * (k + 1) / kSectorsPerChart;
      sc.lo = theta_lo(chart, sc.x_lo, sc.x_hi) - 1e-12;
      sc.hi = theta_hi(chart, sc.x_lo, sc.x_hi) + 1e-12;
      s.push_back(sc);
    }
  }
  return s;
}

// The task times 2^k, with k such that the largest coordinate magnitude
// lies in [1, 2), when that magnitude is outside [2^−32, 2^32] and every
// number scales exactly (no bit lost to the
// subnormal range); the task itself otherwise. The partition does not change
// under a uniform scaling (its output holds orientations and contacts, no
// coordinate), but its bounds do: the event polynomials have coefficients of
// degree up to 3 in the coordinates, whose error bounds carry absolute
// floors near the underflow threshold (tiny tasks: every value within its
// bound of zero, no root isolated, the subdivision running to its budget on
// every polynomial) and which overflow for large ones. At scale 1 they are
// the bounds the partition was built for.
Task normalized(const Task& task) {
  double m = 0.0;
  const auto each = [&](const auto& f) {
    f(task.moving);
    for (const Polygon& b : task.statics) f(b);
  };
  each([&](const Polygon& p) {
    for (const Vec2& v : p.vertices) m = std::max({m, std::fabs(v.x), std::fabs(v.y)});
  });
  // Ordinary magnitudes are left alone (the results are the same; this keeps
  // them bit for bit what they were).
  if (!(m > 0.0) || !std::isfinite(m) || (m >= 0x1p-32 && m <= 0x1p32)) return task;
  const int k = -std::ilogb(m);
  Task t = task;
  bool exact = true;
  const auto sc = [&](double& x) {
    const double y = std::ldexp(x, k);
    exact = exact && std::isfinite(y) && std::ldexp(y, -k) == x;
    x = y;
  };
  const auto scale = [&](Polygon& p) {
    for (Vec2& v : p.vertices) {
      sc(v.x);
      sc(v.y);
    }
    for (double& e : p.eps) sc(e);
    for (double& e : p.eps_t) sc(e);
  };
  scale(t.moving);
  for (Polygon& b : t.statics) scale(b);
  return exact ? t : task;
}

// The stages in order (docs/cell-partition.md §10): the candidates, the
// events and their roots, the breakpoints, one slice per interval and the
// C-items.
Partition Solver::run() {
  const auto start = std::chrono::steady_clock::now();
  Partition out;
  potential_candidates();
  stage("parallel-edge events", 0);
  const std::vector<Root> par = parallel_edge_roots();
  candidacy_cells(par);
  cell_candidacy(par);
  const Pairs pairs = meeting_pairs(candidates());
  endpoint_events(pair_events(pairs));
  triple_events(pairs);
  half_turn();
  stats_.roots = roots_.size();

  const std::vector<Cluster> cl = root_clusters();
  breakpoints(cl, out);
  const Samples samples = interval_slices(cl, out);
  critical_breakpoints(samples, out);
  normalize_angles(out);
  c_items(samples, out);
  count_uncertain(out);
  stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.stats = stats_;
  return out;
}

}  // namespace partition_detail

using partition_detail::Solver;

const char* to_string(EventKind k) noexcept {
  switch (k) {
    case EventKind::parallel_edges:
      return "parallel_edges";
    case EventKind::concurrent_faces:
      return "concurrent_faces";
    case EventKind::coincident_faces:
      return "coincident_faces";
    case EventKind::endpoint_on_face:
      return "endpoint_on_face";
    case EventKind::half_turn:
      return "half_turn";
  }
  return "unknown";
}

std::vector<std::uint32_t> Partition::critical() const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t k = 0; k < breakpoints.size(); ++k) {
    if (breakpoints[k].critical) out.push_back(k);
  }
  return out;
}

Partition compute_partition(const Task& task) { return Solver(task, Budget{}).run(); }
Partition compute_partition(const Task& task, const Budget& budget) {
  return Solver(task, budget).run();
}

std::string citem_table(const Partition& p) {
  std::ostringstream os;
  os.precision(17);
  os << "face\tedge_from\tedge_to\tphi_from\tphi_to\tfrom_lo\tfrom_hi\tto_lo\tto_hi\tstatus\n";
  const auto labels = [](const std::vector<Contact>& cs) {
    std::string s = "{";
    for (std::size_t i = 0; i < cs.size(); ++i) {
      if (i) s += ',';
      s += label(cs[i]);
    }
    s += '}';
    return s;
  };
  for (const PartitionItem& it : p.items) {
    os << labels(it.face) << '\t' << labels(it.edge_from) << '\t' << labels(it.edge_to) << '\t';
    if (it.full_circle) {
      os << "all\tall\t\t\t\t\t";
    } else {
      const Breakpoint& f = p.breakpoints[it.from];
      const Breakpoint& t = p.breakpoints[it.to];
      os << f.phi << '\t' << t.phi << '\t' << f.lo << '\t' << f.hi << '\t' << t.lo << '\t' << t.hi
         << '\t';
    }
    os << (it.uncertain ? "uncertain" : "certified") << '\n';
  }
  return os.str();
}

}  // namespace gur::fast
