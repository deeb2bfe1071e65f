// Type-A's R_β under the sensing tolerance (SPEC §6), from the definition:
// per observation the set S of deviations β' whose line meets the disks
// D(V_a, ε_a), D(V_b, ε_b), D(V, ε_v), dilated by δ_φ, intersected with
// [−β_max, β_max] and with the other observations' sets (sensing.hpp).
//
// Method. For a fixed direction the lines meeting two disks are those of the
// pair's offset interval (Helly in one dimension, contact_edge.hpp), so S is
// the intersection of the pair sets [c_j − ξ_j, c_j + ξ_j] + kπ (c_j the
// angle from e to r_j = V − end_j modulo π, ξ_j = arcsin(ρ_j/|r_j|),
// ρ_j = ε_j + ε_v; a pair with |r_j| ≤ ρ_j admits every β'). Only β' within
// δ_φ of [−β_max, β_max] can matter, and there the pair (V_a, V_b) is
// implied: |sin β'| ≤ sin β_max + δ_φ ≤ (2ε_e + (|a| + |b|)·δ_φ)/l₀ ≤
// (ε_a + ε_b)/l₀ (β_max ≤ asin(2ε_e/l₀) < π/2 when l₀ > 2ε_e, no bound
// otherwise; ε_j ≥ ε_e + |end_j|·δ_φ). So S is computed inside
// W' = [−β_max − δ_φ, β_max + δ_φ]. Every end is an MPFI interval valid at
// φ_o: the pair's angle and radius are widened for the vertex displacement η
// between φ_t and φ_o as in edge_observation. Each decision (which of two
// ends is larger, whether an interval is empty, whether two dilated
// intervals overlap) needs separated enclosures; an exact tie is possible
// only between the window ends ±β_max themselves, which carry a tag.
#include <vector>

#include "contact_edge_internal.hpp"
#include "gur/exact/sensing.hpp"

namespace gur::exact {
inline namespace online {

using namespace detail;

namespace {

// An end of an interval: its value, and whether it is exactly −β_max (−1)
// or β_max (+1).
struct End {
  Ival v;
  int tag = 0;
};

struct Piece {
  End lo;
  End hi;
};

using Set = std::vector<Piece>;

class Dilated {
 public:
  explicit Dilated(const BetaMaxData& bm) : bm_(bm) {}

  bool undecided = false;

  // -1: x < y; +1: x > y; 0: x = y exactly; 2: not separated.
  int cmp(const End& x, const End& y) const {
    if (x.tag != 0 && y.tag != 0) {
      if (x.tag == y.tag || bm_.zero) return 0;
      return x.tag < y.tag ? -1 : 1;
    }
    if (hi_q(x.v) < lo_q(y.v)) return -1;
    if (lo_q(x.v) > hi_q(y.v)) return 1;
    return 2;
  }

  End larger(const End& x, const End& y) {
    const int c = cmp(x, y);
    if (c == 0 || c == 1) return x;
    if (c == -1) return y;
    undecided = true;
    return End{max(x.v, y.v), 0};
  }
  End smaller(const End& x, const End& y) {
    const int c = cmp(x, y);
    if (c == 0 || c == -1) return x;
    if (c == 1) return y;
    undecided = true;
    return End{min(x.v, y.v), 0};
  }

  // A ∩ B for sorted disjoint A and B: sorted and disjoint, in (i, j) order.
  Set intersect(const Set& a, const Set& b) {
    Set out;
    for (const Piece& x : a) {
      for (const Piece& y : b) {
        Piece z{larger(x.lo, y.lo), smaller(x.hi, y.hi)};
        const int c = cmp(z.lo, z.hi);
        if (c == 1) continue;
        if (c == 2) undecided = true;
        out.push_back(z);
      }
    }
    return out;
  }

  // {β : [β − δ, β + δ] meets S}: every piece widened by δ, overlaps merged.
  Set dilate(const Set& s, const Ival& delta, bool zero) {
    Set out;
    for (const Piece& x : s) {
      Piece z = x;
      if (!zero) {
        z.lo = End{x.lo.v - delta, 0};
        z.hi = End{x.hi.v + delta, 0};
      }
      if (!out.empty()) {
        const int c = cmp(out.back().hi, z.lo);
        if (c != -1) {
          if (c == 2) undecided = true;
          out.back().hi = z.hi;
          continue;
        }
      }
      out.push_back(z);
    }
    return out;
  }

 private:
  const BetaMaxData& bm_;
};

// The set of one pair, {[c − ξ, c + ξ] + kπ}, within |β'| < 3π; empty
// optional-like flag `all` when the pair admits every β'.
struct PairSet {
  bool all = false;
  bool decided = true;
  Set pieces;
};

PairSet pair_set(const Obs& o, const Q2& end, const Q& rho, mpfr_prec_t p) {
  PairSet out;
  const Q2 e = o.b - o.a;
  const Q2 r = o.v - end;
  const Q r2 = norm2(r);
  const Ival rt = sqrt(Ival(r2, p));
  const Ival rn = widen(rt, o.eta);
  const Ival rho_iv(rho, p);
  if (!o.rot.exact && !(abs(rt - rho_iv) - o.eta).positive()) out.decided = false;
  if (!(r2 > rho * rho)) {
    out.all = true;
    return out;
  }
  const Q X = dot(e, r);
  const Q Y = cross(e, r);
  const Ival pi_iv = pi(p);
  const Ival half_pi = pi_iv / Ival(Q(2), p);
  Ival c(p);
  if (sign(X) == 0) {
    c = half_pi;
  } else if (sign(X) > 0) {
    c = atan2(Ival(Y, p), Ival(X, p));
  } else {
    c = atan2(Ival(-Y, p), Ival(-X, p));
  }
  if (!o.rot.exact) {
    if ((rt - upper(o.eta)).positive()) {
      c = widen(c, asin(min(Ival(Q(1), p), upper(o.eta) / rt)));
    } else {
      c = join(-half_pi, half_pi);
      out.decided = false;
    }
  }
  const Ival xi = asin(min(Ival(Q(1), p), rho_iv / rn));
  // Consecutive copies are disjoint iff 2ξ < π (c's width aside).
  if (!(pi_iv - (Ival(Q(2), p) * xi) - (c - c)).positive()) out.decided = false;
  for (int k = -3; k <= 3; ++k) {
    const Ival shift = Ival(Q(k), p) * pi_iv;
    out.pieces.push_back(Piece{End{c - xi + shift, 0}, End{c + xi + shift, 0}});
  }
  return out;
}

struct Attempt {
  BetaRange range;
  bool decided = true;
};

Attempt attempt(const fast::ContactFeatures& f, const Q& eps_a, const Q& eps_b, double delta_phi,
                std::span<const fast::Config> observations, unsigned bits) {
  Attempt out;
  const mpfr_prec_t p = working_prec(bits);
  const Obs first = place(f, fast::Config{}, bits);
  if (first.input != InputStatus::ok) {
    out.range.input = first.input;
    return out;
  }
  const BetaMaxData bm = beta_max_data(first.a, first.b, first.eps_e, first.eps_te, p);
  const bool zero = delta_phi == 0.0;
  const Ival delta = Ival::of_double(delta_phi, p);
  Dilated d(bm);
  const Ival bmv = bm.pi ? pi(p) : bm.value;
  Set range{Piece{End{-bmv, -1}, End{bmv, 1}}};
  // W': the window widened by δ_φ (the window itself when δ_φ = 0).
  const Set wide{Piece{End{-bmv - delta, zero ? -1 : 0}, End{bmv + delta, zero ? 1 : 0}}};
  std::vector<fast::Config> seen;
  std::uint32_t count = 0;
  for (const fast::Config& c : observations) {
    const Obs o = place(f, c, bits);
    if (o.input != InputStatus::ok) {
      out.range = BetaRange{};
      out.range.input = o.input;
      return out;
    }
    ++count;
    bool repeated = false;
    for (const fast::Config& s : seen) {
      repeated = repeated || (s.x == c.x && s.y == c.y && s.phi == c.phi);
    }
    if (repeated || range.empty()) continue;
    seen.push_back(c);
    Set s = wide;
    for (int j = 0; j < 2; ++j) {
      const PairSet ps = pair_set(o, j == 0 ? o.a : o.b, (j == 0 ? eps_a : eps_b) + o.eps_v, p);
      if (!ps.decided) d.undecided = true;
      if (!ps.all) s = d.intersect(s, ps.pieces);
    }
    range = d.intersect(range, d.dilate(s, delta, zero));
  }
  BetaRange& r = out.range;
  r.observations = count;
  r.verified = false;
  if (range.empty()) {
    r.kind = RangeKind::empty;
  } else {
    r.kind = RangeKind::nonempty;
    for (const Piece& x : range) {
      BetaInterval iv;
      iv.lo = to_enclosure(x.lo.v);
      iv.hi = to_enclosure(x.hi.v);
      iv.lo_is_window = x.lo.tag == -1;
      iv.hi_is_window = x.hi.tag == 1;
      r.intervals.push_back(iv);
    }
    const Ival& lo = range.front().lo.v;
    const Ival& hi = range.back().hi.v;
    r.beta_m = to_enclosure(lo);
    r.beta_M = to_enclosure(hi);
    r.beta_e = count == 0 ? Enclosure{0.0, 0.0} : to_enclosure((lo + hi) / Ival(Q(2), p));
    r.width = to_enclosure(max(Ival(Q(0), p), hi - lo));
  }
  out.decided = !d.undecided;
  r.decided_at_phi = out.decided;
  return out;
}

}  // namespace

SensedEdge sensed_edge(const fast::ContactFeatures& f, const fast::SensingTolerance& s,
                       unsigned bits) {
  SensedEdge out;
  out.f = f;
  out.eps_a = out.eps_b = f.edge.eps;
  if (f.type != fast::ContactType::A || fast::is_zero(s)) return out;
  out.active = true;
  out.eps_a = sensed_radius(f.edge.eps, f.edge.a, s, bits).hi;
  out.eps_b = sensed_radius(f.edge.eps, f.edge.b, s, bits).hi;
  out.delta_phi = s.delta_phi;
  return out;
}

EdgeObservation edge_observation(const SensedEdge& e, const fast::Config& c_o, unsigned bits) {
  if (!e.active) return edge_observation(e.f, c_o, bits);
  EdgeObservation out;
  const Obs o = place(e.f, c_o, bits);
  out.input = o.input;
  if (o.input != InputStatus::ok) return out;
  out.orientation = orientation(c_o.phi, bits);
  const Q rho_a = to_q(e.eps_a) + o.eps_v;
  const Q rho_b = to_q(e.eps_b) + o.eps_v;
  out.a = pair_bound(o, o.a, rho_a, o.prec);
  out.b = pair_bound(o, o.b, rho_b, o.prec);
  if (!o.rot.exact) {
    auto clear = [&](const Q2& end, const Q& rho) {
      const Ival m = sqrt(Ival(norm2(o.v - end), o.prec)) - Ival(rho, o.prec);
      return (abs(m) - o.eta).positive();
    };
    out.decided_at_phi = clear(o.a, rho_a) && clear(o.b, rho_b);
  }
  return out;
}

BetaRange dilated_beta_range(const fast::ContactFeatures& f, double eps_a, double eps_b,
                             double delta_phi, std::span<const fast::Config> observations,
                             unsigned bits) {
  Attempt a;
  for (unsigned k = 0; k < 4; ++k) {
    a = attempt(f, to_q(eps_a), to_q(eps_b), delta_phi, observations, bits << k);
    if (a.decided || a.range.input != InputStatus::ok) break;
  }
  return a.range;
}

BetaRange beta_range(const SensedEdge& e, std::span<const fast::Config> observations,
                     unsigned bits) {
  if (!e.active) return beta_range(e.f, observations, bits);
  return dilated_beta_range(e.f, e.eps_a, e.eps_b, e.delta_phi, observations, bits);
}

}  // namespace online
}  // namespace gur::exact
