// The C-items of the exact partition (docs/cell-partition.md §6), CGAL-free:
// the exact slice at every rational station, what the irrational
// breakpoints show, the critical orientations, one sample per interval
// between them, and the C-items as maximal cyclic runs of stations showing a
// piece signature. The stations come from the algebra in
// slice_partition.cpp (slice_partition_internal.hpp).
#include <algorithm>
#include <cstddef>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "slice_partition_internal.hpp"

namespace gur::exact {

namespace partition_detail {

namespace {

/// What every piece with one signature is: its kind and contacts.
struct PieceInfo {
  PieceKind kind;
  std::vector<fast::Contact> face, from, to;
};

/// The exact slice at every sliced station ("exact slices" stage): each
/// station's count of pieces per signature, and what each signature is.
std::map<std::string, PieceInfo> slice_stations(const fast::Task& task, const Slice& at_infinity,
                                                std::vector<Station>& st, Progress& progress,
                                                PartitionStats& stats) {
  std::map<std::string, PieceInfo> info;
  progress.begin("exact slices",
                 static_cast<std::size_t>(std::count_if(
                     st.begin(), st.end(), [](const Station& s) { return s.sliced; })));
  for (Station& s : st) {
    if (!s.sliced) continue;
    progress.step();
    const Slice sl = s.t.infinite ? at_infinity : compute_slice(task, s.t);
    ++stats.slices;
    for (const ContactPiece& p : sl.pieces) {
      const std::string sig = piece_signature(sl, p);
      ++s.count[sig];
      info.try_emplace(sig, PieceInfo{p.kind, p.contacts, sl.vertices[p.source].contacts,
                                      sl.vertices[p.target].contacts});
    }
  }
  return info;
}

/// An irrational breakpoint continues what both neighbours show.
void continue_irrational(std::vector<Station>& st, std::size_t nb) {
  for (std::size_t j = 1; j < nb; ++j) {
    Station& s = st[2 * j];
    if (s.sliced) continue;
    for (const auto& [sig, n] : st[2 * j - 1].count) {
      const auto it = st[2 * j + 1].count.find(sig);
      if (it != st[2 * j + 1].count.end()) s.count[sig] = std::min(n, it->second);
    }
  }
}

/// Which breakpoints are critical orientations (appended to out.critical).
std::vector<bool> critical_orientations(const Breakpoints& bp, Partition& out) {
  const std::vector<Station>& st = bp.stations;
  const std::size_t nb = bp.t.size(), ns = st.size();
  std::vector<bool> critical(nb, false);
  for (std::size_t j = 0; j < nb; ++j) {
    const auto& before = st[(2 * j + ns - 1) % ns].count;
    const auto& here = st[2 * j].count;
    const auto& after = st[2 * j + 1].count;
    critical[j] = before != after || (st[2 * j].sliced && (here != before || here != after));
    if (nb == 1) critical[j] = here != after;
    if (critical[j]) {
      CriticalOrientation c;
      c.t = bp.t[j];
      c.events = j == 0 ? std::vector<EventKind>{EventKind::half_turn} : bp.kinds[j - 1];
      out.critical.push_back(std::move(c));
    }
  }
  return critical;
}

/// One sample per interval between consecutive critical orientations.
void interval_samples(const std::vector<Station>& st, const std::vector<bool>& critical,
                      Partition& out) {
  const std::size_t nb = critical.size();
  std::size_t first = nb;
  for (std::size_t j = 0; j < nb; ++j) {
    if (critical[j]) {
      first = j;
      break;
    }
  }
  if (first == nb) {
    out.samples.push_back(st[1].t);
  } else {
    for (std::size_t m = 0; m < nb; ++m) {
      const std::size_t j = (first + m) % nb;
      if (critical[j]) out.samples.push_back(st[2 * j + 1].t);
    }
  }
}

/// The C-items of one signature: for each multiplicity level, the maximal
/// cyclic runs of stations showing the signature at least that often.
void items_of(const std::string& sig, const PieceInfo& pi, const Breakpoints& bp, Partition& out) {
  const std::vector<Station>& st = bp.stations;
  const std::size_t nb = bp.t.size(), ns = st.size();
  int levels = 0;
  for (const Station& s : st) {
    const auto it = s.count.find(sig);
    if (it != s.count.end()) levels = std::max(levels, it->second);
  }
  for (int level = 1; level <= levels; ++level) {
    std::vector<bool> present(ns);
    for (std::size_t s = 0; s < ns; ++s) {
      const auto it = st[s].count.find(sig);
      present[s] = it != st[s].count.end() && it->second >= level;
    }
    const auto make_item = [&](std::size_t sa, std::size_t sb) {
      PartitionItem item;
      item.kind = pi.kind;
      item.face = pi.face;
      item.edge_from = pi.from;
      item.edge_to = pi.to;
      for (std::size_t s = sa;; s = (s + 1) % ns) {
        if (st[s].sliced) {
          item.sample = st[s].t;
          break;
        }
        if (s == sb) break;
      }
      return item;
    };
    if (std::all_of(present.begin(), present.end(), [](bool b) { return b; })) {
      PartitionItem item = make_item(1, 1);
      item.full_circle = true;
      out.items.push_back(std::move(item));
      continue;
    }
    std::size_t s0 = 0;
    while (present[s0]) ++s0;
    for (std::size_t m = 1; m <= ns; ++m) {
      const std::size_t s = (s0 + m) % ns;
      if (!present[s] || present[(s + ns - 1) % ns]) continue;
      std::size_t e = s;
      while (present[(e + 1) % ns]) e = (e + 1) % ns;
      PartitionItem item = make_item(s, e);
      if (s % 2 == 0) {
        item.from = bp.t[s / 2];
        item.from_closed = true;
      } else {
        item.from = bp.t[(s - 1) / 2];
      }
      if (e % 2 == 0) {
        item.to = bp.t[e / 2];
        item.to_closed = true;
      } else {
        item.to = bp.t[((e - 1) / 2 + 1) % nb];
      }
      out.items.push_back(std::move(item));
    }
  }
}

/// The items by face, then by where they start.
void sort_items(std::vector<PartitionItem>& items) {
  std::stable_sort(items.begin(), items.end(), [](const PartitionItem& x, const PartitionItem& y) {
    if (x.face != y.face) {
      return std::lexicographical_compare(x.face.begin(), x.face.end(), y.face.begin(),
                                          y.face.end(), contact_less);
    }
    return x.from.phi < y.from.phi;
  });
}

}  // namespace

void partition_items(const fast::Task& task, const Slice& at_infinity, Breakpoints& bp,
                     Progress& progress, Partition& out) {
  const std::map<std::string, PieceInfo> info =
      slice_stations(task, at_infinity, bp.stations, progress, out.stats);
  continue_irrational(bp.stations, bp.t.size());
  const std::vector<bool> critical = critical_orientations(bp, out);
  interval_samples(bp.stations, critical, out);
  // C-items: maximal cyclic runs of stations showing a signature.
  for (const auto& [sig, pi] : info) items_of(sig, pi, bp, out);
  sort_items(out.items);
}

}  // namespace partition_detail

std::string AlgebraicT::str() const {
  if (infinite) return "inf";
  if (rational) return value.str();
  std::string s = "root of ";
  for (std::size_t i = 0; i < polynomial.size(); ++i) {
    if (i) s += " + ";
    s += polynomial[i];
    if (i == 1) s += "*t";
    if (i > 1) s += "*t^" + std::to_string(i);
  }
  return s + " in ]" + lo.str() + ", " + hi.str() + "[";
}

std::string citem_table(const Partition& p) {
  std::ostringstream os;
  os.precision(17);
  os << "kind\tface\tedge_from\tedge_to\tfrom\tto\tphi_from\tphi_to\n";
  for (const PartitionItem& c : p.items) {
    os << (c.kind == PieceKind::boundary ? "boundary" : "channel") << '\t' << cedge_label(c.face)
       << '\t' << cedge_label(c.edge_from) << '\t' << cedge_label(c.edge_to) << '\t';
    if (c.full_circle) {
      os << "all\tall\t-3.1415926535897931\t3.1415926535897931\n";
      continue;
    }
    os << (c.from_closed ? "[" : "(") << c.from.str() << '\t' << c.to.str()
       << (c.to_closed ? "]" : ")") << '\t' << c.from.phi << '\t' << c.to.phi << '\n';
  }
  return os.str();
}

}  // namespace gur::exact
