// The cross-check of the float C-item list against the exact partition
// (docs/cell-partition.md §9.2).
//
// The float partition claims: its critical breakpoints (the float slices on
// both sides differ) each enclose a critical orientation of the exact
// partition; every orientation where the exact slices on both sides differ
// lies in one of its critical breakpoints; its C-items are the C-items of
// the generic orientations, each from one critical orientation to another.
// The exact side of the comparison is therefore the exact partition's
// C-items of the generic orientations: the exact slices at the exact
// partition's samples (one per interval between critical orientations),
// runs of intervals showing one signature. What holds AT a critical
// orientation (closed ends, C-items at one orientation only) is not a float
// claim and is not compared.
#include <gmp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "gur/compare/slice_check.hpp"
#include "gur/fast/bounds.hpp"

namespace gur::compare {

namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kPiLo = 0x1.921fb54442d18p+1;
constexpr double kPiHi = 0x1.921fb54442d19p+1;

struct PhiRange {
  double lo = 0.0, hi = 0.0;
};

double atan_down(double t) {
  const double v = 2.0 * std::atan(t);
  return v - (std::fabs(v) * (2.0 * fast::kLibmRelative + 4.0 * fast::kUnitRoundoff) + 0x1p-1000);
}
double atan_up(double t) {
  const double v = 2.0 * std::atan(t);
  return v + (std::fabs(v) * (2.0 * fast::kLibmRelative + 4.0 * fast::kUnitRoundoff) + 0x1p-1000);
}

// An exact polynomial in t (GMP integers) and its sign at a rational.
struct ZPoly {
  std::vector<mpz_t> c;
  explicit ZPoly(const std::vector<std::string>& coeffs) : c(coeffs.size()) {
    for (std::size_t i = 0; i < coeffs.size(); ++i) mpz_init_set_str(c[i], coeffs[i].c_str(), 10);
  }
  ~ZPoly() {
    for (auto& x : c) mpz_clear(x);
  }
  ZPoly(const ZPoly&) = delete;
  ZPoly& operator=(const ZPoly&) = delete;
  int sign_at(const mpq_t t) const {
    mpq_t v, ci;
    mpq_init(v);
    mpq_init(ci);
    for (std::size_t i = c.size(); i-- > 0;) {
      mpq_mul(v, v, t);
      mpq_set_z(ci, c[i]);
      mpq_add(v, v, ci);
    }
    const int s = mpq_sgn(v);
    mpq_clear(v);
    mpq_clear(ci);
    return s;
  }
};

void set_rational(mpq_t q, const exact::Rational& r) {
  const std::string s = r.num + "/" + r.den;
  mpq_set_str(q, s.c_str(), 10);
  mpq_canonicalize(q);
}

// A φ enclosure of an exact orientation: its t refined by exact bisection
// to ~2⁻⁸⁰ relative, then 2·atan with outward rounding.
PhiRange phi_range(const exact::AlgebraicT& a) {
  if (a.infinite) return {kPiLo, kPiHi};
  if (a.rational) return {atan_down(a.value.lo), atan_up(a.value.hi)};
  const ZPoly p(a.polynomial);
  mpq_t lo, hi, mid, width, limit;
  mpq_inits(lo, hi, mid, width, limit, nullptr);
  set_rational(lo, a.lo);
  set_rational(hi, a.hi);
  const int s_lo = p.sign_at(lo);
  for (int it = 0; it < 200; ++it) {
    mpq_sub(width, hi, lo);
    // limit = 2⁻⁸⁰·max(1, |lo|)
    mpq_abs(limit, lo);
    if (mpq_cmp_ui(limit, 1, 1) < 0) mpq_set_ui(limit, 1, 1);
    mpq_div_2exp(limit, limit, 80);
    if (mpq_cmp(width, limit) <= 0) break;
    mpq_add(mid, lo, hi);
    mpq_div_2exp(mid, mid, 1);
    const int s = p.sign_at(mid);
    if (s == 0) {
      mpq_set(lo, mid);
      mpq_set(hi, mid);
      break;
    }
    if (s == s_lo) {
      mpq_set(lo, mid);
    } else {
      mpq_set(hi, mid);
    }
  }
  const double tl = std::nextafter(mpq_get_d(lo), -fast::kInfinity);
  const double th = std::nextafter(mpq_get_d(hi), fast::kInfinity);
  mpq_clears(lo, hi, mid, width, limit, nullptr);
  return {atan_down(tl), atan_up(th)};
}

bool overlap(const PhiRange& a, double lo, double hi) {
  for (const double shift : {0.0, 2 * kPi, -2 * kPi}) {
    if (a.lo + shift <= hi && lo <= a.hi + shift) return true;
  }
  return false;
}

std::string labels(const std::vector<fast::Contact>& cs) { return exact::cedge_label(cs); }

// A generic signature: kind, face, C-edges (exact channels included, which
// the float path never reports).
std::string generic_sig(const std::string& kind, const std::vector<fast::Contact>& face,
                        const std::vector<fast::Contact>& from,
                        const std::vector<fast::Contact>& to) {
  return kind + " " + labels(face) + " " + labels(from) + " " + labels(to);
}

std::string num(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

struct Run {
  std::string sig;
  bool full = false;
  std::size_t from = 0, to = 0;  // breakpoint indices (exact: critical indices)
};

// Maximal cyclic runs of intervals showing each signature (interval k runs
// from breakpoint k to breakpoint k + 1).
std::vector<Run> runs_of(const std::vector<std::map<std::string, int>>& counts) {
  std::vector<Run> out;
  const std::size_t n = counts.size();
  std::set<std::string> sigs;
  for (const auto& c : counts) {
    for (const auto& [s, k] : c) sigs.insert(s);
  }
  for (const std::string& sig : sigs) {
    int levels = 0;
    for (const auto& c : counts) {
      const auto it = c.find(sig);
      if (it != c.end()) levels = std::max(levels, it->second);
    }
    for (int level = 1; level <= levels; ++level) {
      std::vector<bool> present(n);
      for (std::size_t k = 0; k < n; ++k) {
        const auto it = counts[k].find(sig);
        present[k] = it != counts[k].end() && it->second >= level;
      }
      if (std::all_of(present.begin(), present.end(), [](bool b) { return b; })) {
        out.push_back({sig, true, 0, 0});
        continue;
      }
      for (std::size_t k = 0; k < n; ++k) {
        if (!present[k] || present[(k + n - 1) % n]) continue;
        std::size_t e = k;
        while (present[(e + 1) % n]) e = (e + 1) % n;
        out.push_back({sig, false, k, (e + 1) % n});
      }
    }
  }
  return out;
}

using SignatureCount = std::map<std::string, int>;

// The exact generic signatures per interval, from exact slices at the
// exact samples; the float slices there are compared too.
std::vector<SignatureCount> sample_signatures(const fast::Task& task, const exact::Partition& ex,
                                              const std::string& where, SliceReport& rep) {
  std::vector<SignatureCount> ecount;
  for (const exact::HalfAngle& t : ex.samples) {
    const exact::Slice s = exact::compute_slice(task, t);
    SignatureCount c;
    for (const exact::ContactPiece& p : s.pieces) {
      ++c[generic_sig(p.kind == exact::PieceKind::boundary ? "boundary" : "channel", p.contacts,
                      s.vertices[p.source].contacts, s.vertices[p.target].contacts)];
    }
    ecount.push_back(std::move(c));
    const FloatRotation fr = float_rotation(s);
    rep.merge(check_slice(s, fast::compute_slice(task, fr.r, fr.err), where + " sample"));
  }
  return ecount;
}

// Float critical breakpoints: each holds an exact critical orientation.
void check_float_critical(const fast::Partition& fl, const std::vector<PhiRange>& crit,
                          const std::string& where, SliceReport& rep) {
  for (const fast::Breakpoint& bp : fl.breakpoints) {
    if (!bp.critical) continue;
    bool found = false;
    for (std::size_t k = 0; k < crit.size() && !found; ++k) found = overlap(crit[k], bp.lo, bp.hi);
    rep.add(SliceQuantity::partition_critical, found, bp.uncertain,
            where + ": float critical orientation " + num(bp.phi) + " [" + num(bp.lo) + ", " +
                num(bp.hi) + "] has no exact one");
  }
}

// Exact critical orientations: inside a float breakpoint that says the same.
void check_exact_critical(const exact::Partition& ex, const fast::Partition& fl,
                          const std::vector<PhiRange>& crit, const std::vector<bool>& sides_differ,
                          const std::string& where, SliceReport& rep) {
  const std::size_t nb = fl.breakpoints.size();
  for (std::size_t k = 0; k < crit.size(); ++k) {
    std::vector<std::size_t> holders;
    for (std::size_t b = 0; b < nb; ++b) {
      if (overlap(crit[k], fl.breakpoints[b].lo, fl.breakpoints[b].hi)) holders.push_back(b);
    }
    const std::string at = where + ": exact critical orientation " + ex.critical[k].t.str() +
                           " (phi " + num(0.5 * (crit[k].lo + crit[k].hi)) + ")";
    if (holders.empty()) {
      rep.add(SliceQuantity::partition_critical, false, false, at + " is in no float breakpoint");
      continue;
    }
    bool critical = false, uncertain = holders.size() > 1, known_point = false;
    for (std::size_t b : holders) {
      const fast::Breakpoint& bp = fl.breakpoints[b];
      critical = critical || bp.critical;
      uncertain = uncertain || bp.uncertain || bp.multiple;
      known_point = known_point || bp.point_known;
    }
    if (sides_differ[k]) {
      rep.add(SliceQuantity::partition_critical, critical, uncertain,
              at + ": the exact slices on its sides differ, the float breakpoint is not critical");
    } else if (critical) {
      // The float sides differ where the exact ones do not: only a point
      // difference (an exact slice AT the orientation) can explain it.
      bool point_differs = false;
      for (std::size_t b : holders)
        point_differs = point_differs || fl.breakpoints[b].point_differs;
      rep.add(SliceQuantity::partition_critical, point_differs, uncertain,
              at + ": the float slices on its sides differ, the exact ones do not");
    } else {
      // Critical only at the orientation itself: the float path decides
      // that only where it computed a certified slice there.
      rep.add(SliceQuantity::partition_critical, false, !known_point || uncertain,
              at + ": critical at the orientation itself, the float slice there says not");
    }
  }
}

// C-items of the generic orientations: each float item has an exact twin
// (a run eruns[r] with the same signature and ends), each exact run a float
// one.
void check_items(const exact::Partition& ex, const fast::Partition& fl,
                 const std::vector<PhiRange>& crit, const std::vector<Run>& eruns,
                 const std::string& where, SliceReport& rep) {
  std::vector<bool> matched(eruns.size(), false);
  for (const fast::PartitionItem& it : fl.items) {
    const std::string sig = generic_sig("boundary", it.face, it.edge_from, it.edge_to);
    bool ok = false;
    for (std::size_t r = 0; r < eruns.size() && !ok; ++r) {
      const Run& e = eruns[r];
      if (matched[r] || e.sig != sig || e.full != it.full_circle) continue;
      if (!e.full) {
        const fast::Breakpoint& f = fl.breakpoints[it.from];
        const fast::Breakpoint& t = fl.breakpoints[it.to];
        if (!overlap(crit[e.from], f.lo, f.hi) || !overlap(crit[e.to], t.lo, t.hi)) continue;
      }
      matched[r] = ok = true;
    }
    std::string desc = " over the whole circle";
    if (!it.full_circle) {
      desc = " from ";
      desc += num(fl.breakpoints[it.from].phi);
      desc += " to ";
      desc += num(fl.breakpoints[it.to].phi);
    }
    std::string message = where;
    message += ": float C-item ";
    message += sig;
    message += desc;
    message += " has no exact twin";
    rep.add(SliceQuantity::partition_items, ok, it.uncertain, message);
  }
  for (std::size_t r = 0; r < eruns.size(); ++r) {
    if (matched[r]) continue;
    const Run& e = eruns[r];
    // Uncertain when the float path said so about the orientations the
    // item spans or ends at.
    bool uncertain = false;
    for (const fast::PartitionItem& it : fl.items) {
      if (generic_sig("boundary", it.face, it.edge_from, it.edge_to) == e.sig && it.uncertain) {
        uncertain = true;
      }
    }
    for (std::size_t b = 0; b < fl.breakpoints.size() && !uncertain; ++b) {
      const fast::Breakpoint& bp = fl.breakpoints[b];
      if (!(bp.multiple || bp.uncertain)) continue;
      if (!e.full && (overlap(crit[e.from], bp.lo, bp.hi) || overlap(crit[e.to], bp.lo, bp.hi))) {
        uncertain = true;
      }
    }
    rep.add(
        SliceQuantity::partition_items, false, uncertain,
        where + ": exact C-item " + e.sig +
            (e.full ? std::string(" over the whole circle")
                    : " from " + ex.critical[e.from].t.str() + " to " + ex.critical[e.to].t.str()) +
            " has no float twin");
  }
}

}  // namespace

SliceReport check_partition(const fast::Task& task, const exact::Partition& ex,
                            const fast::Partition& fl, const std::string& context) {
  SliceReport rep;
  const std::string where = context.empty() ? std::string("partition") : context;

  // The exact critical orientations, as φ enclosures.
  const std::size_t nc = ex.critical.size();
  std::vector<PhiRange> crit(nc);
  for (std::size_t k = 0; k < nc; ++k) crit[k] = phi_range(ex.critical[k].t);

  const std::vector<SignatureCount> ecount = sample_signatures(task, ex, where, rep);
  // With no critical orientation the one sample is the whole circle.
  const bool no_critical = nc == 0;
  std::vector<bool> sides_differ(nc, false);
  for (std::size_t k = 0; k < nc; ++k) {
    sides_differ[k] = ecount[(k + nc - 1) % nc] != ecount[k];
  }

  check_float_critical(fl, crit, where, rep);
  check_exact_critical(ex, fl, crit, sides_differ, where, rep);
  const std::vector<Run> eruns = no_critical ? runs_of({ecount.front()}) : runs_of(ecount);
  check_items(ex, fl, crit, eruns, where, rep);
  return rep;
}

SliceReport check_partition(const fast::Task& task, const std::string& context) {
  const exact::Partition ex = exact::compute_partition(task);
  const fast::Partition fl = fast::compute_partition(task);
  return check_partition(task, ex, fl, context);
}

}  // namespace gur::compare
