// The a priori error bounds of beta_max, contact_vertex, contact_edge and
// the observation placement: (1) the shipped constants recomputed from
// their derivations (they must be at least as large), and (2) every bounded
// output held against a long double (64-bit significand) evaluation of the
// same definition on random and near-degenerate inputs:
// |float − reference| ≤ bound + the reference's own error, and every
// decided float decision agrees with the reference.
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>

#include <rapidcheck/catch.h>

#include "gur/fast/beta_max.hpp"
#include "gur/fast/contact_edge.hpp"
#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/uncertainty.hpp"

using namespace gur::fast;

namespace {

using LD = long double;
const LD kU = 0x1p-53L;
LD gamma_ld(int n) { return n * kU / (1 - n * kU); }

struct LVec {
  LD x = 0, y = 0;
};
LVec operator+(LVec a, LVec b) { return {a.x + b.x, a.y + b.y}; }
LVec operator-(LVec a, LVec b) { return {a.x - b.x, a.y - b.y}; }
LVec operator*(LD s, LVec a) { return {s * a.x, s * a.y}; }
LD ldot(LVec a, LVec b) { return a.x * b.x + a.y * b.y; }
LD lcross(LVec a, LVec b) { return a.x * b.y - a.y * b.x; }
LD lnorm(LVec a) { return std::hypot(a.x, a.y); }
LVec lv(Vec2 p) { return {p.x, p.y}; }
LVec place_ld(const Config& c, Vec2 p) {
  const LD co = std::cos(static_cast<LD>(c.phi)), si = std::sin(static_cast<LD>(c.phi));
  return {c.x + (co * p.x - si * p.y), c.y + (si * p.x + co * p.y)};
}
LVec to_T_ld(const Config& c, LVec p) {
  const LD co = std::cos(static_cast<LD>(c.phi)), si = std::sin(static_cast<LD>(c.phi));
  const LVec d{p.x - c.x, p.y - c.y};
  return {co * d.x + si * d.y, -si * d.x + co * d.y};
}
// Distance on the circle of circumference `period`.
LD angle_diff(LD a, LD b, LD period) { return std::fabs(std::remainder(a - b, period)); }

const LD kPiL = 3.141592653589793238462643383279502884L;

}  // namespace

TEST_CASE("bounds: the shipped placement constants are at least their derivations",
          "[soundness][bounds]") {
  // kPlaceTranslation ≥ u, kPlaceRotation ≥ √2·γ₇, kRotateInverse ≥ √2·γ₆
  // (uncertainty.cpp, placed_point / to_frame_T), computed in long double.
  CHECK(static_cast<LD>(kPlaceTranslation) >= kU);
  CHECK(static_cast<LD>(kPlaceRotation) >= std::sqrt(2.0L) * gamma_ld(7));
  CHECK(static_cast<LD>(kRotateInverse) >= std::sqrt(2.0L) * gamma_ld(6));
  // …and not absurdly larger (a silent drift either way is caught).
  CHECK(static_cast<LD>(kPlaceRotation) <= 1.001L * std::sqrt(2.0L) * gamma_ld(7));
  CHECK(static_cast<LD>(kRotateInverse) <= 1.001L * std::sqrt(2.0L) * gamma_ld(6));
  // The libm model the bounds rest on: λ = 2 ulps = 4u relative.
  CHECK(static_cast<LD>(kLibmRelative) >= 4 * kU);
  // The bound-rounding factor of the rules (mr::sharp, gur/fast/midrad.hpp):
  // (1 + 16u)(1 − u)^13 > 1, so 12 roundings plus its own are covered.
  CHECK((1 + 16 * kU) * std::pow(1 - kU, 13) > 1.0L);
  // The magnitude range: products of two inputs stay normal and finite.
  CHECK(kObservationMaxMagnitude * kObservationMaxMagnitude < DBL_MAX);
  CHECK(kObservationMinMagnitude * 0x1p-52 * kObservationMinMagnitude * 0x1p-52 > DBL_MIN);
}

namespace {

struct Case {
  std::uint64_t seed = 0;
  ContactType type = ContactType::B;
  Vec2 a, b, v;  // edge in its own frame, vertex in its own frame
  double eps_e = 0, eps_te = 0, eps_v = 0;
  Config c;
  double beta_e = 0;

  std::string describe() const {
    std::ostringstream s;
    s.precision(17);
    s << "seed " << seed << " type " << (type == ContactType::B ? "B" : "A") << " edge (" << a.x
      << ", " << a.y << ") -> (" << b.x << ", " << b.y << ") vertex (" << v.x << ", " << v.y
      << ") eps_e " << eps_e << " eps_te " << eps_te << " eps_v " << eps_v << " c_o (" << c.x
      << ", " << c.y << ", " << c.phi << ") beta_e " << beta_e;
    return s.str();
  }
};

// Random and near-degenerate inputs: vertex on the edge line, at an end,
// past an end, at the thresholds D = |ε_v − ε_e| and D = ε_v + ε_e; short
// edges, ε_te at the thresholds of (11); φ = 0 exactly; scales 10⁻³…10³.
Case draw_case(std::uint64_t seed) {
  std::mt19937_64 g(seed);
  auto uni = [&g](double lo, double hi) {
    return lo + (hi - lo) * std::uniform_real_distribution<double>(0, 1)(g);
  };
  auto logu = [&uni](double lo, double hi) { return std::exp(uni(std::log(lo), std::log(hi))); };
  auto chance = [&uni](double p) { return uni(0, 1) < p; };
  Case k;
  k.seed = seed;
  k.type = chance(0.5) ? ContactType::B : ContactType::A;
  const double scale = chance(0.3) ? 1.0 : logu(1e-3, 1e3);
  k.eps_e = scale * logu(1e-6, 0.5);
  k.eps_v = chance(0.2) ? k.eps_e : scale * logu(1e-6, 0.5);
  const double l0 = std::max(k.eps_e * logu(0.3, 1e4), 1e-3 * scale);
  const double q = uni(0, 1);
  if (q < 0.2) {
    k.eps_te = 0.0;
  } else if (q < 0.3) {
    k.eps_te = k.eps_e;
  } else if (q < 0.45 && l0 > 2 * k.eps_e) {
    // near the boundary l₀ε_te = ε_e² + ε_te² of (11): ε_te ≈ (l₀ − √(l₀² − 4ε_e²))/2
    k.eps_te = 0.5 * (l0 - std::sqrt(l0 * l0 - 4 * k.eps_e * k.eps_e)) * (1 + uni(-1e-12, 1e-12));
    if (k.eps_te > k.eps_e) k.eps_te = k.eps_e;
  } else {
    k.eps_te = k.eps_e * uni(0, 1);
  }
  const double th = chance(0.3) ? M_PI / 2 * std::floor(uni(0, 4)) : uni(-M_PI, M_PI);
  k.a = {scale * uni(-10, 10), scale * uni(-10, 10)};
  k.b = {k.a.x + l0 * std::cos(th), k.a.y + l0 * std::sin(th)};
  if (k.a.x == k.b.x && k.a.y == k.b.y) k.b.x += scale;
  k.c.phi = chance(0.3) ? 0.0 : uni(-M_PI, M_PI);
  k.c.x = scale * uni(-10, 10);
  k.c.y = scale * uni(-10, 10);
  // Vertex (in its own frame) so that, placed at c, it is near the placed edge.
  const LVec aw = k.type == ContactType::A ? place_ld(k.c, k.a) : lv(k.a);
  const LVec bw = k.type == ContactType::A ? place_ld(k.c, k.b) : lv(k.b);
  const LVec e = bw - aw;
  const LD len = lnorm(e);
  const LVec ue{e.x / len, e.y / len};
  const LVec n{ue.y, -ue.x};
  const double r = uni(0, 1);
  LD along = len * uni(-0.2, 1.2);
  LD off = 0;
  const LD dsum = k.eps_e + k.eps_v;
  const LD ddif = std::fabs(static_cast<LD>(k.eps_v) - k.eps_e);
  if (r < 0.15) {
    off = 0;  // on the edge line
  } else if (r < 0.3) {
    off = dsum * (1 + uni(-1e-12, 1e-12)) * (chance(0.5) ? 1 : -1);
    along = len * uni(0.1, 0.9);
  } else if (r < 0.45) {
    off = ddif * (1 + uni(-1e-12, 1e-12));
    along = len * uni(0.1, 0.9);
  } else if (r < 0.55) {
    along = chance(0.5) ? 0 : len;  // at an end
  } else {
    off = dsum * uni(-3, 3);
  }
  const LVec vw = aw + along * ue + off * n;
  if (k.type == ContactType::B) {
    const LVec vt = to_T_ld(k.c, vw);
    k.v = {static_cast<double>(vt.x), static_cast<double>(vt.y)};
  } else {
    k.v = {static_cast<double>(vw.x), static_cast<double>(vw.y)};
  }
  k.beta_e = uni(-0.05, 0.05);
  return k;
}

ContactFeatures features(const Case& k) {
  ContactFeatures f;
  f.type = k.type;
  f.vertex.p = k.v;
  f.vertex.eps = k.eps_v;
  f.edge.a = k.a;
  f.edge.b = k.b;
  f.edge.eps = k.eps_e;
  f.edge.eps_t = k.eps_te;
  return f;
}

// Compares every bounded output with the long double reference. Returns
// what failed, or an empty string.
std::string compare(const Case& k) {
  std::ostringstream fail;
  fail.precision(17);
  const ObservedContact o = observe_contact(features(k), k.c);
  if (o.input != InputStatus::ok) return std::string("refused: ") + to_string(o.input);
  // Reference placement.
  const LVec aw = k.type == ContactType::A ? place_ld(k.c, k.a) : lv(k.a);
  const LVec bw = k.type == ContactType::A ? place_ld(k.c, k.b) : lv(k.b);
  const LVec vw = k.type == ContactType::B ? place_ld(k.c, k.v) : lv(k.v);
  const LD mag = 1 + std::max({std::fabs(aw.x), std::fabs(aw.y), std::fabs(bw.x), std::fabs(bw.y),
                               std::fabs(vw.x), std::fabs(vw.y), std::fabs(static_cast<LD>(k.c.x)),
                               std::fabs(static_cast<LD>(k.c.y))});
  const LD tol = 256 * LDBL_EPSILON * mag;  // the reference's own error, absolute
  auto check = [&](const char* what, LD ref, const Bounded& b, LD t) {
    const LD d = std::fabs(static_cast<LD>(b.value) - ref);
    if (!(d <= static_cast<LD>(b.err) + t)) {
      fail << what << ": float " << b.value << " ± " << b.err << ", reference "
           << static_cast<double>(ref) << " (|diff| " << static_cast<double>(d) << ")\n";
    }
  };
  auto check_pt = [&](const char* what, LVec ref, const BoundedPoint& p) {
    const LD d = std::hypot(p.p.x - ref.x, p.p.y - ref.y);
    if (!(d <= static_cast<LD>(p.err) + tol)) {
      fail << what << ": float (" << p.p.x << ", " << p.p.y << ") ± " << p.err << ", reference ("
           << static_cast<double>(ref.x) << ", " << static_cast<double>(ref.y) << ")\n";
    }
  };
  if (k.type == ContactType::B) {
    check_pt("placed vertex", vw, {o.v, o.vertex_err});
  } else {
    check_pt("placed edge start", aw, {o.a, o.edge_err});
    check_pt("placed edge end", bw, {o.b, o.edge_err});
  }

  // β_max.
  const LD l0 = lnorm(lv(k.b) - lv(k.a));
  const LD ee = k.eps_e, et = k.eps_te, evv = k.eps_v;
  const BetaMax bm = beta_max(o);
  {
    const LD m = l0 - ee - et;
    const LD gg = et * (l0 - et) - ee * ee;
    LD ref;
    if (m <= 0) {
      ref = kPiL;
    } else if (gg >= 0) {
      ref = std::asin(2 * ee / l0);
    } else {
      ref = 2 * std::asin(std::sqrt((ee - et) * (ee + et) / (l0 * (l0 - 2 * et))));
    }
    check("beta_max", ref, bm.value, 1e-15L);  // asin near 1 in long double: ~√(2·10⁻¹⁹)
    const LD mt = 64 * LDBL_EPSILON * (l0 + ee + et);
    const LD gt = 64 * LDBL_EPSILON * (l0 + ee + et) * (ee + et);
    if (bm.kind == BetaMaxCase::unbounded && m > mt)
      fail << "unbounded but m = " << double(m) << "\n";
    if (bm.kind == BetaMaxCase::tangent && (m <= -mt || gg < -gt)) fail << "tangent wrongly\n";
    if (bm.kind == BetaMaxCase::length && (m <= -mt || gg > gt)) fail << "length wrongly\n";
  }

  // Contact vertex.
  const ContactVertex cv = contact_vertex(o);
  const LVec e = bw - aw;
  const LVec r = vw - aw;
  const LD tau = ldot(r, e) / ldot(e, e);
  const LD sigma = std::clamp<LD>(tau, 0, 1);
  const LVec w = sigma * e - r;
  const LD D = lnorm(w);
  check("D", D, cv.distance, tol);
  const LD s = -lcross(e, r) / lnorm(e);
  check("offset", s, cv.offset, tol);
  const LD rstar = std::min({evv, ee, (evv + ee - D) / 2});
  check("radius", rstar, cv.radius, tol);
  const LD delta_v = evv - ee;
  const LVec centre = D > 0 ? vw + (std::clamp<LD>((D + delta_v) / 2, 0, D) / D) * w : vw;
  // The foot of a short edge amplifies the reference's own error by
  // (1 + 2D/ℓ): allow for it.
  const LD foot_tol = tol * (1 + 2 * (D + 1) / lnorm(e));
  {
    const LD d = std::hypot(cv.estimate.p.x - centre.x, cv.estimate.p.y - centre.y);
    if (!(d <= static_cast<LD>(cv.estimate.err) + foot_tol)) {
      fail << "estimate: float (" << cv.estimate.p.x << ", " << cv.estimate.p.y << ") ± "
           << cv.estimate.err << ", reference (" << double(centre.x) << ", " << double(centre.y)
           << ")\n";
    }
  }
  const LD wref = std::max<LD>(0, std::min(s + evv, ee) - std::max(s - evv, -ee));
  check("normal width", wref, cv.normal_width, tol);
  if (cv.kind == RegionKind::nonempty && evv > 0 && ee > 0 && rstar < -tol)
    fail << "nonempty wrongly\n";
  if (cv.kind == RegionKind::empty && rstar > tol && D < evv + ee - tol) fail << "empty wrongly\n";
  if (k.type == ContactType::B) {
    const PointInT pt = vertex_estimate_in_T(cv, k.c);
    const LVec ct = to_T_ld(k.c, centre);
    check_pt("estimate in T", ct, pt.p);
    check("h", lnorm(ct), pt.h, foot_tol);
    if (std::isfinite(pt.gamma.err) &&
        !(angle_diff(pt.gamma.value, std::atan2(ct.y, ct.x), 2 * kPiL) <=
          pt.gamma.err + foot_tol / std::max<LD>(lnorm(ct), 1e-300))) {
      fail << "gamma\n";
    }
  }

  // Pairs.
  const EdgeObservation eo = edge_observation(o);
  for (int which = 0; which < 2; ++which) {
    const PairBound& p = which == 0 ? eo.a : eo.b;
    const LVec rr = vw - (which == 0 ? aw : bw);
    const LD rn = lnorm(rr);
    check(which == 0 ? "|r_A|" : "|r_B|", rn, p.r_norm, tol);
    const LD S = ee + evv;
    if (p.kind == PairKind::bounds && rn - S < -tol) fail << "pair bounds wrongly\n";
    if (p.kind == PairKind::no_bound && rn - S > tol) fail << "pair no_bound wrongly\n";
    if (rn <= S + tol || rn < 1e-300L) continue;
    const LD dt = ldot(e, rr), cr = lcross(e, rr);
    const LD sg = dt < 0 ? -1 : 1;
    LD dref = std::atan2(sg * cr, sg * dt);
    const LD dtol = tol / rn + tol / lnorm(e);
    if (std::isfinite(p.delta.err) &&
        !(angle_diff(p.delta.value, dref, kPiL) <= p.delta.err + dtol)) {
      fail << "delta: float " << p.delta.value << " ± " << p.delta.err << ", reference "
           << double(dref) << "\n";
    }
    const LD x = S / rn;
    const LD xref = std::asin(x);
    const LD xtol = 1e-15L;  // asin near 1 from a long double argument
    if (p.kind == PairKind::bounds) check("xi", xref, p.xi, xtol);
    // The principal copy: outer ⊇ [δ − ξ, δ + ξ] ⊇ inner, with the
    // reference δ taken as the representative nearest the float one.
    dref += kPiL * std::nearbyint((p.delta.value - dref) / kPiL);
    if (p.kind == PairKind::bounds && !p.outer_all) {
      if (!(p.outer_lo <= dref - xref + dtol + xtol && dref + xref - dtol - xtol <= p.outer_hi)) {
        fail << "outer copy [" << p.outer_lo << ", " << p.outer_hi << "] misses ["
             << double(dref - xref) << ", " << double(dref + xref) << "]\n";
      }
    }
    if (!p.inner_all && p.inner_lo <= p.inner_hi) {
      if (!(dref - xref <= p.inner_lo + dtol + xtol && p.inner_hi <= dref + xref + dtol + xtol)) {
        fail << "inner copy [" << p.inner_lo << ", " << p.inner_hi << "] not inside ["
             << double(dref - xref) << ", " << double(dref + xref) << "]\n";
      }
    }
  }

  // Estimated edge with an exact β_e and the float vertex estimate.
  const EstimatedEdge ed = estimated_edge(o, {k.beta_e, 0.0}, cv.estimate);
  {
    const LD psi_own =
        std::atan2(-(static_cast<LD>(k.b.x) - k.a.x), static_cast<LD>(k.b.y) - k.a.y);
    const LD psi_W = k.type == ContactType::B ? psi_own : psi_own + k.c.phi + kPiL;
    const LD psi_T = k.type == ContactType::B ? psi_own - k.c.phi - kPiL : psi_own;
    const LD pw = psi_W + k.beta_e, ptt = psi_T + k.beta_e;
    if (!(angle_diff(ed.psi_W.value, pw, 2 * kPiL) <= ed.psi_W.err + 1e-18L)) fail << "psi_W\n";
    if (!(angle_diff(ed.psi_T.value, ptt, 2 * kPiL) <= ed.psi_T.err + 1e-18L)) fail << "psi_T\n";
    // d with the float estimate as the (exact) point: the estimate's own
    // error is inside the bound already.
    const LVec ve = lv(cv.estimate.p);
    check("d_W", std::cos(pw) * ve.x + std::sin(pw) * ve.y, ed.d_W, tol);
    const LVec vt = to_T_ld(k.c, ve);
    check("d_T", std::cos(ptt) * vt.x + std::sin(ptt) * vt.y, ed.d_T, tol);
  }
  return fail.str();
}

std::uint64_t env_or(const char* name, std::uint64_t dflt) {
  const char* v = std::getenv(name);
  return v ? std::strtoull(v, nullptr, 10) : dflt;
}

}  // namespace

TEST_CASE("bounds: every bounded output is within its bound of a long double reference",
          "[soundness][bounds]") {
  rc::prop("|float − long double reference| ≤ the exposed bound, and decided decisions agree",
           [](std::uint64_t seed) {
             const Case k = draw_case(seed);
             const std::string f = compare(k);
             RC_LOG() << k.describe() << "\n" << f;
             RC_ASSERT(f == std::string{});
           });
  // A seeded sweep (GUR_BOUNDS_SEED, GUR_BOUNDS_CASES).
  const std::uint64_t base = env_or("GUR_BOUNDS_SEED", 424242);
  const std::uint64_t cases = env_or("GUR_BOUNDS_CASES", 20000);
  std::uint64_t failures = 0;
  for (std::uint64_t i = 0; i < cases; ++i) {
    const Case k = draw_case(base + i);
    const std::string f = compare(k);
    if (!f.empty() && ++failures <= 3) FAIL_CHECK(k.describe() << "\n" << f);
  }
  CHECK(failures == 0);
}

TEST_CASE("bounds: the bounds are tight enough to be useful", "[bounds]") {
  // On the peg-in-hole (unit scale), every bound is within a few hundred
  // ulps of the values: the bounds are not vacuous.
  const ContactFeatures f{
      ContactType::B,
      {1, {5, 0}, 0.05, 0.01, 5, 0},
      {3, {5.2, 0}, {5.2, -15}, {0, -1}, {-1, 0}, M_PI, -5.2, 15, 0.05, 0.01, true}};
  const ObservedContact o = observe_contact(f, {0.21, -5, 0.001});
  const ContactVertex cv = contact_vertex(o);
  CHECK(cv.estimate.err < 1e-13);
  CHECK(cv.radius.err < 1e-13);
  const EdgeObservation eo = edge_observation(o);
  CHECK(eo.a.delta.err < 1e-14);
  CHECK(eo.a.xi.err < 1e-14);
  CHECK(beta_max(o).value.err < 1e-16);
}
