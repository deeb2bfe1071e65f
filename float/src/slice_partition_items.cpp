// The C-items of the float C-item list (docs/cell-partition.md §10): one
// float slice inside each interval between breakpoints, the critical
// breakpoints (where the slices' pieces change), and the C-items (maximal
// cyclic runs of intervals showing a piece).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gur/fast/slice.hpp"
#include "slice_partition_internal.hpp"

namespace gur::fast::partition_detail {

namespace {

// φ ∈ (−π, π] of θ.
double phi_of(double theta) {
  double p = theta;
  while (p > kPi) p -= 2 * kPi;
  while (p <= -kPi) p += 2 * kPi;
  return p;
}

// The rotation of an axis angle, exactly.
Rotation rotation_of_axis(AxisAngle a) {
  switch (a) {
    case AxisAngle::zero:
      return {1.0, 0.0};
    case AxisAngle::half_pi:
      return {0.0, 1.0};
    case AxisAngle::minus_half_pi:
      return {0.0, -1.0};
    case AxisAngle::pi:
      return {-1.0, 0.0};
    case AxisAngle::none:
      break;
  }
  return {1.0, 0.0};
}

// A slice piece by its contacts: the face, then those of its two ends.
std::string signature(const Slice& s, const ContactPiece& p) {
  std::string out = label(p.contact);
  out += " |";
  for (const Contact& c : s.vertices[p.source].contacts) {
    out += ' ';
    out += label(c);
  }
  out += " |";
  for (const Contact& c : s.vertices[p.target].contacts) {
    out += ' ';
    out += label(c);
  }
  return out;
}

}  // namespace

// One float slice inside each interval between breakpoints.
Samples Solver::interval_slices(const std::vector<Cluster>& cl, Partition& out) {
  const std::size_t nb = cl.size();
  Samples samples;
  samples.counts.resize(nb);
  std::vector<std::map<std::string, int>>& counts = samples.counts;
  std::map<std::string, SigInfo>& info = samples.info;
  stage("slices", nb);
  for (std::size_t k = 0; k < nb; ++k) {
    step();
    const double a = cl[k].hi;
    const double b = k + 1 < nb ? cl[k + 1].lo : cl[0].lo + 2 * kPi;
    // Away from the interval's middle (symmetric tasks have ties there that
    // concern the free cells, not C_contact), retried where the pieces of
    // the slice are uncertain: the combinatorics are the same all along.
    double phi = 0.0;
    Slice s;
    for (const double f : {0.4142135623730950, 0.2928932188134524, 0.6180339887498949,
                           0.1464466094067262, 0.8535533905932738}) {
      phi = phi_of(a + f * (b - a));
      s = compute_slice(task_, phi);
      ++stats_.slices;
      if (s.uncertain_decisions == s.uncertain_cell_decisions) break;
    }
    out.samples.push_back(phi);
    out.sample_uncertain.push_back(s.uncertain_decisions > s.uncertain_cell_decisions);
    for (const ContactPiece& p : s.pieces) {
      const std::string sig = signature(s, p);
      ++counts[k][sig];
      info.try_emplace(
          sig, SigInfo{{p.contact}, s.vertices[p.source].contacts, s.vertices[p.target].contacts});
    }
  }
  return samples;
}

// Critical breakpoints: breakpoint k lies between intervals k − 1 and k.
void Solver::critical_breakpoints(const Samples& samples, Partition& out) {
  const std::size_t nb = out.breakpoints.size();
  const std::vector<std::map<std::string, int>>& counts = samples.counts;
  for (std::size_t k = 0; k < nb; ++k) {
    Breakpoint& b = out.breakpoints[k];
    const std::size_t before = (k + nb - 1) % nb, after = k;
    b.critical = nb > 1 && counts[before] != counts[after];
    b.uncertain = out.sample_uncertain[before] || out.sample_uncertain[after];
    if (b.exact != AxisAngle::none) {
      progress_.check();
      const Slice s = compute_slice(task_, rotation_of_axis(b.exact), 0.0);
      ++stats_.slices;
      if (s.uncertain_decisions == s.uncertain_cell_decisions) {
        std::map<std::string, int> here;
        for (const ContactPiece& p : s.pieces) ++here[signature(s, p)];
        b.point_known = true;
        b.point_differs = here != counts[before] || here != counts[after];
        b.critical = b.critical || b.point_differs;
      }
    }
  }
}

// C-items: maximal cyclic runs of intervals showing a signature.
// Sorted by the face's label, then by the angle they start at.
void c_items(const Samples& samples, Partition& out) {
  const std::size_t nb = out.breakpoints.size();
  const std::vector<std::map<std::string, int>>& counts = samples.counts;
  const std::map<std::string, SigInfo>& info = samples.info;
  for (const auto& entry : info) {
    // Not a structured binding: clang 14 (the fuzz preset) cannot capture
    // one in a lambda.
    const auto& sig = entry.first;
    const auto& si = entry.second;
    int levels = 0;
    for (const auto& c : counts) {
      const auto it = c.find(sig);
      if (it != c.end()) levels = std::max(levels, it->second);
    }
    for (int level = 1; level <= levels; ++level) {
      std::vector<bool> present(nb);
      for (std::size_t k = 0; k < nb; ++k) {
        const auto it = counts[k].find(sig);
        present[k] = it != counts[k].end() && it->second >= level;
      }
      const auto make = [&](std::size_t first_interval) {
        PartitionItem item;
        item.face = si.face;
        item.edge_from = si.from;
        item.edge_to = si.to;
        item.sample_phi = out.samples[first_interval];
        return item;
      };
      if (std::all_of(present.begin(), present.end(), [](bool x) { return x; })) {
        PartitionItem item = make(0);
        item.full_circle = true;
        item.uncertain = std::any_of(out.sample_uncertain.begin(), out.sample_uncertain.end(),
                                     [](bool x) { return x; });
        out.items.push_back(std::move(item));
        continue;
      }
      for (std::size_t k = 0; k < nb; ++k) {
        if (!present[k] || present[(k + nb - 1) % nb]) continue;
        std::size_t e = k;
        while (present[(e + 1) % nb]) e = (e + 1) % nb;
        PartitionItem item = make(k);
        item.from = static_cast<std::uint32_t>(k);
        item.to = static_cast<std::uint32_t>((e + 1) % nb);
        bool unc = out.sample_uncertain[(k + nb - 1) % nb] || out.sample_uncertain[(e + 1) % nb];
        for (std::size_t x = k;; x = (x + 1) % nb) {
          unc = unc || out.sample_uncertain[x] || out.breakpoints[x].multiple;
          if (x == e) break;
        }
        unc = unc || out.breakpoints[item.to].multiple || out.breakpoints[item.from].multiple;
        item.uncertain = unc;
        out.items.push_back(std::move(item));
      }
    }
  }
  std::stable_sort(out.items.begin(), out.items.end(),
                   [&](const PartitionItem& x, const PartitionItem& y) {
                     const std::string lx = label(x.face.front()), ly = label(y.face.front());
                     if (lx != ly) return lx < ly;
                     const double px = x.full_circle ? -kPi : out.breakpoints[x.from].phi;
                     const double py = y.full_circle ? -kPi : out.breakpoints[y.from].phi;
                     return px < py;
                   });
}

// One uncertain decision per breakpoint that may hold several
// orientations, per breakpoint next to an uncertain sample, and per
// uncertain sample.
void count_uncertain(Partition& out) {
  for (const Breakpoint& b : out.breakpoints) {
    if (b.multiple) ++out.uncertain_decisions;
    if (b.uncertain) ++out.uncertain_decisions;
  }
  for (bool s : out.sample_uncertain) {
    if (s) ++out.uncertain_decisions;
  }
  out.uncertain = out.uncertain_decisions > 0;
}

}  // namespace gur::fast::partition_detail
