// The cross-check of one case (crosscheck.hpp): the float estimator and the
// float C-space functions against the exact reference, step by step.
#include "gur/compare/crosscheck.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>
#include <string>

#include "gur/exact/beta_max.hpp"
#include "gur/exact/contact_edge.hpp"
#include "gur/exact/contact_vertex.hpp"
#include "gur/exact/cspace.hpp"
#include "gur/exact/estimator.hpp"
#include "gur/exact/sensing.hpp"
#include "gur/exact/uncertainty.hpp"
#include "gur/fast/beta_max.hpp"
#include "gur/fast/contact_edge.hpp"
#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/midrad.hpp"
#include "gur/fast/uncertainty.hpp"
#include "gur/io/format.hpp"
#include "rotation.hpp"
#include "twin.hpp"

namespace gur::compare {

namespace ex = gur::exact;
namespace fa = gur::fast;
using io::strf;

namespace {

struct NameOf {
  Quantity q;
  const char* name;
};

constexpr NameOf kNames[] = {
    {Quantity::beta_max_case, "beta_max.case"},
    {Quantity::beta_max_value, "beta_max.value"},
    {Quantity::status, "estimator.status"},
    {Quantity::region_kind, "vertex.region"},
    {Quantity::estimate_case, "vertex.case"},
    {Quantity::vertex_distance, "vertex.distance"},
    {Quantity::vertex_offset, "vertex.offset"},
    {Quantity::vertex_estimate, "vertex.estimate"},
    {Quantity::vertex_radius, "vertex.radius"},
    {Quantity::vertex_normal_width, "vertex.normal_width"},
    {Quantity::vertex_estimate_T, "vertex.estimate_T"},
    {Quantity::vertex_h, "vertex.h"},
    {Quantity::vertex_gamma, "vertex.gamma"},
    {Quantity::pair_kind, "pair.kind"},
    {Quantity::pair_r_norm, "pair.r_norm"},
    {Quantity::pair_delta, "pair.delta"},
    {Quantity::pair_xi, "pair.xi"},
    {Quantity::pair_beta_min, "pair.beta_min"},
    {Quantity::pair_beta_max, "pair.beta_max"},
    {Quantity::range_kind, "range.kind"},
    {Quantity::range_outer, "range.outer"},
    {Quantity::range_inner, "range.inner"},
    {Quantity::beta_m, "range.beta_m"},
    {Quantity::beta_M, "range.beta_M"},
    {Quantity::beta_e, "range.beta_e"},
    {Quantity::range_width, "range.width"},
    {Quantity::edge_psi_W, "edge.psi_W"},
    {Quantity::edge_d_W, "edge.d_W"},
    {Quantity::edge_psi_T, "edge.psi_T"},
    {Quantity::edge_d_T, "edge.d_T"},
    {Quantity::cface_normal, "cface.normal"},
    {Quantity::cface_psi, "cface.psi"},
    {Quantity::cface_d, "cface.d"},
    {Quantity::cface_dpsi, "cface.dpsi_dphi"},
    {Quantity::cface_dd, "cface.dd_dphi"},
    {Quantity::cface_residual, "cface.residual"},
    {Quantity::mcface_normal, "mcface.normal"},
    {Quantity::mcface_psi, "mcface.psi"},
    {Quantity::mcface_d, "mcface.d"},
    {Quantity::mcface_dd, "mcface.dd_dphi"},
    {Quantity::mcface_residual, "mcface.residual"},
    {Quantity::cedge_kind, "cedge.kind"},
    {Quantity::cedge_point, "cedge.point"},
    {Quantity::cedge_dpoint, "cedge.dpoint_dphi"},
    {Quantity::cedge_det, "cedge.det"},
    {Quantity::mcedge_kind, "mcedge.kind"},
    {Quantity::mcedge_point, "mcedge.point"},
    {Quantity::mcedge_dpoint, "mcedge.dpoint_dphi"},
    {Quantity::mcedge_det, "mcedge.det"},
    {Quantity::citem_kind, "citem.kind"},
    {Quantity::citem_alpha, "citem.alpha"},
    {Quantity::carc_point, "carc.point"},
    {Quantity::carc_tangent, "carc.tangent"},
    {Quantity::sound_status, "sound.status"},
    {Quantity::sound_vertex, "sound.vertex"},
    {Quantity::sound_beta, "sound.beta"},
    {Quantity::reference, "reference"},
};
static_assert(std::size(kNames) == kQuantityCount, "every quantity has a name");

constexpr std::size_t kMaxFailures = 16;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string enc(const ex::Enclosure& x) { return strf("[%.17g, %.17g]", x.lo, x.hi); }
std::string enc(const ex::EnclosedPoint& x) {
  std::string s = "(";
  s.append(enc(x.x));
  s.append(", ");
  s.append(enc(x.y));
  s.append(")");
  return s;
}

const char* cedge_name(fa::CStatus s) {
  return s == fa::CStatus::ok ? "point" : (s == fa::CStatus::parallel ? "parallel" : "other");
}

const char* status_name(ex::Status s) { return ex::to_string(s); }

// One attempt of the cross-check at a fixed precision.
//
// `feature_bits`: the precision of the sensed radii (ex::sensed_features,
// ex::sensed_edge), whose upper ends become the features every other
// reference call is made on; the exact path uses its working precision, the
// filter tier the exact path's first precision, so that both hold the same
// features. `filter`: the attempt is the filter tier's (cross_check below):
// a check whose pass depends on the enclosures' width one-sidedly (the
// soundness rows) then sets `indecisive` unless it passes whatever point of
// the enclosure the exact value is.
class Run {
 public:
  Run(const Case& c, unsigned bits, bool explain, unsigned feature_bits = 0, bool filter = false)
      : c_(c),
        bits_(bits),
        feature_bits_(feature_bits == 0 ? bits : feature_bits),
        explain_(explain),
        filter_(filter) {
    out.bits = bits;
  }

  CaseResult out;
  /// Filter tier: a soundness row passed on the enclosure but not on every
  /// point of it (the exact path must decide the case).
  bool indecisive = false;

  void go() {
    try {
      body();
    } catch (const std::exception& e) {
      fail(Quantity::reference, std::string("the reference threw: ") + e.what());
    }
  }

 private:
  const Case& c_;
  unsigned bits_;
  unsigned feature_bits_;
  bool explain_;
  bool filter_;
  int step_ = -1;
  /// The case's type-B contact is certified under its sensing tolerance
  /// against ex::sensed_features() (set by body()).
  bool sensed_certified_ = false;

  // --- Recording -----------------------------------------------------------

  template <class F>
  void rec(Quantity q, const Check& ch, F&& detail) {
    Tally& t = out.tally[static_cast<std::size_t>(q)];
    if (explain_ && !std::isnan(ch.ratio) &&
        (ch.outcome == Outcome::certified || ch.outcome == Outcome::violation) &&
        (out.worst[static_cast<std::size_t>(q)].empty() || ch.ratio > t.worst_ratio)) {
      out.worst[static_cast<std::size_t>(q)] =
          strf("ratio %.9g at observation %d: ", ch.ratio, step_) + detail();
    }
    t.add(ch);
    if ((ch.outcome == Outcome::violation || ch.outcome == Outcome::undecided) &&
        out.failures.size() < kMaxFailures) {
      out.failures.push_back({q, step_, std::string(to_string(ch.outcome)) + ": " + detail()});
    }
  }

  void fail(Quantity q, const std::string& what) {
    rec(q, Check{Outcome::violation, kInf}, [&] { return what; });
  }

  void value(Quantity q, double v, double err, const ex::Enclosure& x, Period p = Period::none) {
    const Check ch = check_value(v, err, x, p);
    rec(q, ch, [&] { return strf("float %.17g ± %.17g, exact ", v, err) + enc(x); });
  }
  void value(Quantity q, const fa::Bounded& b, const ex::Enclosure& x, Period p = Period::none) {
    value(q, b.value, b.err, x, p);
  }
  void point(Quantity q, const fa::BoundedPoint& b, const ex::EnclosedPoint& x) {
    const Check ch = check_point(b, x);
    rec(q, ch,
        [&] { return strf("float (%.17g, %.17g) ± %.17g, exact ", b.p.x, b.p.y, b.err) + enc(x); });
  }
  void components(Quantity q, fa::Vec2 v, double err, const ex::EnclosedPoint& x) {
    const Check ch = check_components(v, err, x);
    rec(q, ch, [&] {
      return strf("float (%.17g, %.17g) ± %.17g per component, exact ", v.x, v.y, err) + enc(x);
    });
  }
  void decision(Quantity q, bool f_uncertain, bool x_decided, std::string_view f,
                std::string_view x) {
    const Check ch = check_decision(f_uncertain, x_decided, f == x);
    rec(q, ch, [&] {
      return "float " + std::string(f) + ", exact " + std::string(x) +
             (x_decided ? "" : " (not decided at phi)");
    });
  }
  void uncertain(Quantity q) { out.tally[static_cast<std::size_t>(q)].add({Outcome::uncertain}); }
  void reference(bool ok, const char* what) {
    if (ok) {
      out.tally[static_cast<std::size_t>(Quantity::reference)].add({Outcome::certified});
    } else {
      fail(Quantity::reference, std::string("the reference's own check failed: ") + what);
    }
  }
  template <class F>
  void soundness(Quantity q, bool ok, F&& detail) {
    Tally& t = out.tally[static_cast<std::size_t>(q)];
    ++t.checks;
    if (ok) {
      ++t.certified;
    } else {
      ++t.soundness_failures;
      if (out.failures.size() < kMaxFailures) {
        out.failures.push_back({q, step_, "soundness failure: " + detail()});
      }
    }
  }

  // --- The quantities ------------------------------------------------------

  void beta_max(const fa::BetaMax& fb, const ex::BetaMax& xb) {
    if (fb.input != fa::InputStatus::ok || xb.input != ex::InputStatus::ok) {
      if (fb.input == fa::InputStatus::out_of_range && xb.input == ex::InputStatus::ok) {
        uncertain(Quantity::beta_max_case);
        uncertain(Quantity::beta_max_value);
      } else {
        decision(Quantity::beta_max_case, false, true, fa::to_string(fb.input),
                 ex::to_string(xb.input));
      }
      return;
    }
    decision(Quantity::beta_max_case, fb.kind == fa::BetaMaxCase::uncertain, true,
             fa::to_string(fb.kind), ex::to_string(xb.kind));
    if (xb.kind == ex::BetaMaxCase::unbounded) {
      // β_max = π exactly: compare with π itself, not its enclosure by
      // adjacent doubles.
      const Check ch = check_multiple_of_pi(fb.value.value, fb.value.err, 1);
      rec(Quantity::beta_max_value, ch, [&] {
        return strf("float %.17g ± %.17g, exact pi (unbounded)", fb.value.value, fb.value.err);
      });
    } else {
      value(Quantity::beta_max_value, fb.value, xb.value);
    }
    reference(xb.certified, "beta_max certificate");
  }

  void vertex(const fa::ContactVertex& fv, const ex::ContactVertex& xv, const fa::Config& co) {
    decision(Quantity::region_kind, fv.kind == fa::RegionKind::uncertain, xv.decided_at_phi,
             fa::to_string(fv.kind), ex::to_string(xv.kind));
    decision(Quantity::estimate_case, fv.estimate_case == fa::EstimateCase::uncertain,
             xv.decided_at_phi, fa::to_string(fv.estimate_case), ex::to_string(xv.estimate_case));
    value(Quantity::vertex_distance, fv.distance, xv.distance);
    value(Quantity::vertex_offset, fv.offset, xv.offset);
    point(Quantity::vertex_estimate, fv.estimate, xv.estimate);
    value(Quantity::vertex_radius, fv.radius, xv.radius);
    value(Quantity::vertex_normal_width, fv.normal_width, xv.normal_width);
    if (c_.contact.type == fa::ContactType::B) {
      const fa::PointInT t = fa::vertex_estimate_in_T(fv, co);
      point(Quantity::vertex_estimate_T, t.p, xv.estimate_T);
      value(Quantity::vertex_h, t.h, xv.h);
      value(Quantity::vertex_gamma, t.gamma, xv.gamma, Period::two_pi);
    }
    if (xv.kind != ex::RegionKind::empty) reference(xv.certified, "contact_vertex certificate");
  }

  // The tapered region of SPEC §6 (type-A under δ with different endpoint
  // radii): kind, estimate case, estimate and radius against the exact
  // reference of V_v ∩ conv(D(V_a, ε_a) ∪ D(V_b, ε_b)); D, s and the
  // normal width are the containing stadium's (radius max(ε_a, ε_b)), as
  // the float defines them, against xs.
  void tapered_vertex(const fa::ContactVertex& fv, const ex::SensedVertex& xt,
                      const ex::ContactVertex& xs) {
    decision(Quantity::region_kind, fv.kind == fa::RegionKind::uncertain, xt.decided,
             fa::to_string(fv.kind), ex::to_string(xt.kind));
    decision(Quantity::estimate_case, fv.estimate_case == fa::EstimateCase::uncertain, xt.decided,
             fa::to_string(fv.estimate_case), ex::to_string(xt.estimate_case));
    value(Quantity::vertex_distance, fv.distance, xs.distance);
    value(Quantity::vertex_offset, fv.offset, xs.offset);
    point(Quantity::vertex_estimate, fv.estimate, xt.estimate);
    value(Quantity::vertex_radius, fv.radius, xt.radius);
    value(Quantity::vertex_normal_width, fv.normal_width, xs.normal_width);
    if (xt.decided && xt.kind != ex::RegionKind::empty) {
      reference(xt.consistent, "sensed_contact_vertex certificate");
    }
  }

  void pair(const fa::PairBound& fp, const ex::PairBound& xp, bool decided) {
    decision(Quantity::pair_kind, fp.kind == fa::PairKind::uncertain, decided,
             fa::to_string(fp.kind), ex::to_string(xp.kind));
    value(Quantity::pair_r_norm, fp.r_norm, xp.r_norm);
    if (fp.kind == fa::PairKind::bounds && xp.kind == ex::PairKind::bounds) {
      value(Quantity::pair_delta, fp.delta, xp.delta, Period::pi);
      value(Quantity::pair_xi, fp.xi, xp.xi);
      value(Quantity::pair_beta_min, fp.beta_min, xp.beta_min, Period::pi);
      value(Quantity::pair_beta_max, fp.beta_max, xp.beta_max, Period::pi);
    }
  }

  // outer ⊇ the real R_β: every exact interval inside one outer interval.
  void range_outer(const fa::BetaSet& outer, const ex::BetaRange& xr) {
    Check ch{Outcome::certified};
    for (const ex::BetaInterval& x : xr.intervals) {
      bool full = false, sure = false;
      const bool has_sure = x.lo.hi <= x.hi.lo;
      for (std::uint8_t i = 0; i < outer.n; ++i) {
        const fa::BetaInterval& o = outer.iv[i];
        full = full || (o.lo <= x.lo.lo && x.hi.hi <= o.hi);
        sure = sure || (o.lo <= x.lo.hi && x.hi.lo <= o.hi);
      }
      if (full) continue;
      // Outer intervals are disjoint and closed: a real interval not inside
      // one of them has a point outside them all. The sure part
      // [lo.hi, hi.lo] is certainly in R_β.
      ch = worse(ch, Check{has_sure && !sure ? Outcome::violation : Outcome::undecided});
    }
    rec(Quantity::range_outer, ch, [&] { return "outer " + set(outer) + ", exact " + set(xr); });
  }

  // inner ⊆ the real R_β: every inner interval inside one exact interval.
  void range_inner(const fa::BetaSet& inner, const ex::BetaRange& xr) {
    Check ch{Outcome::certified};
    for (std::uint8_t i = 0; i < inner.n; ++i) {
      const fa::BetaInterval& in = inner.iv[i];
      bool sure = false;
      for (const ex::BetaInterval& x : xr.intervals) {
        sure = sure || (x.lo.hi <= in.lo && in.hi <= x.hi.lo);
      }
      if (sure) continue;
      // Covered by the union of the possible extents [lo.lo, hi.hi]? If not,
      // a point of the inner interval is certainly outside R_β.
      double reach = in.lo;
      bool covered = false;
      for (const ex::BetaInterval& x : xr.intervals) {
        if (x.lo.lo <= reach && reach <= x.hi.hi) reach = x.hi.hi;
        if (reach >= in.hi) {
          covered = true;
          break;
        }
      }
      ch = worse(ch, Check{covered ? Outcome::undecided : Outcome::violation});
    }
    rec(Quantity::range_inner, ch, [&] { return "inner " + set(inner) + ", exact " + set(xr); });
  }

  static std::string set(const fa::BetaSet& s) {
    std::string t = "{";
    for (std::uint8_t i = 0; i < s.n; ++i) {
      t += strf("%s[%.17g, %.17g]", i ? ", " : "", s.iv[i].lo, s.iv[i].hi);
    }
    return t + "}";
  }
  static std::string set(const ex::BetaRange& r) {
    std::string t = "{";
    for (std::size_t i = 0; i < r.intervals.size(); ++i) {
      if (i > 0) t.append(", ");
      t.append("[");
      t.append(enc(r.intervals[i].lo));
      t.append(", ");
      t.append(enc(r.intervals[i].hi));
      t.append("]");
    }
    return t + "}";
  }

  // `verify`: the reference checked its ends against the definition (the
  // δ = 0 reference does; the dilated one of SPEC §6 does not, sensing.hpp).
  void range(const fa::BetaRange& fr, const ex::BetaRange& xr, bool verify = true) {
    decision(Quantity::range_kind, fr.kind() == fa::RangeKind::uncertain, xr.decided_at_phi,
             fa::to_string(fr.kind()), ex::to_string(xr.kind));
    if (xr.kind == ex::RangeKind::empty || fr.kind() == fa::RangeKind::empty) return;
    range_outer(fr.outer, xr);
    range_inner(fr.inner, xr);
    value(Quantity::beta_m, fr.beta_m(), xr.beta_m);
    value(Quantity::beta_M, fr.beta_M(), xr.beta_M);
    value(Quantity::beta_e, fr.beta_e(), xr.beta_e);
    value(Quantity::range_width, fr.width(), xr.width);
    if (verify) reference(xr.verified, "R_beta ends against the definition");
  }

  void edge(const fa::EstimatedEdge& fe, const ex::EstimatedEdge& xe) {
    if (fe.input != fa::InputStatus::ok) {
      for (Quantity q :
           {Quantity::edge_psi_W, Quantity::edge_d_W, Quantity::edge_psi_T, Quantity::edge_d_T}) {
        uncertain(q);
      }
      return;
    }
    value(Quantity::edge_psi_W, fe.psi_W, xe.psi_W, Period::two_pi);
    value(Quantity::edge_d_W, fe.d_W, xe.d_W);
    value(Quantity::edge_psi_T, fe.psi_T, xe.psi_T, Period::two_pi);
    value(Quantity::edge_d_T, fe.d_T, xe.d_T);
  }

  struct FaceRows {
    Quantity normal, psi, d, dpsi, dd;
  };

  // A per-component check against the reference's box and, when given, a
  // tightened fine enclosure of the same vector.
  void components_tight(Quantity q, fa::Vec2 v, double err, const ex::EnclosedPoint& x,
                        const detail::FinePoint& tight) {
    bool cx = false, cy = false;
    const Check ch = worse(either(check_value(v.x, err, x.x), check_fine(v.x, err, tight.x), cx),
                           either(check_value(v.y, err, x.y), check_fine(v.y, err, tight.y), cy));
    reference(!cx && !cy, "the reference's enclosure and the tightened one are disjoint");
    rec(q, ch, [&] {
      const ex::EnclosedPoint t = detail::coarse(tight);
      return strf("float (%.17g, %.17g) ± %.17g per component, exact ", v.x, v.y, err) + enc(x) +
             ", tightened " + enc(t);
    });
  }

  void face(const fa::CFace& ff, const ex::CFace& xf, const FaceRows& rows,
            const detail::FinePoint* tight_normal = nullptr) {
    if (ff.status != fa::CStatus::ok || xf.input != ex::InputStatus::ok) {
      if (xf.input == ex::InputStatus::ok) {
        // The float path refused (a magnitude beyond its range, or a bound
        // that is not finite): it said it does not know.
        for (Quantity q : {rows.normal, rows.psi, rows.d, rows.dd}) uncertain(q);
      } else {
        fail(rows.d, std::string("the reference refused the C-face: ") + ex::to_string(xf.input));
      }
      return;
    }
    if (tight_normal != nullptr) {
      components_tight(rows.normal, ff.normal, ff.normal_err, xf.normal, *tight_normal);
    } else {
      components(rows.normal, ff.normal, ff.normal_err, xf.normal);
    }
    value(rows.psi, ff.psi, xf.psi, Period::two_pi);
    value(rows.d, ff.d, xf.d);
    if (rows.dpsi != Quantity::count_) value(rows.dpsi, ff.dpsi_dphi, xf.dpsi_dphi);
    value(rows.dd, ff.dd_dphi, xf.dd_dphi);
  }

  struct EdgeRows {
    Quantity kind, point, dpoint, det;
  };

  // `kind`/`decided`: the exact decision (the reference's own unless a
  // tighter one is known, see body()).
  void cedge(const fa::CEdge& fc, const ex::CEdge& xc, const EdgeRows& rows,
             std::optional<ex::CEdgeKind> kind = std::nullopt, bool kind_decided = true,
             std::optional<FineEnclosure> tight_det = std::nullopt) {
    const bool f_unc = fc.status == fa::CStatus::uncertain ||
                       (fc.status == fa::CStatus::invalid_input && xc.input == ex::InputStatus::ok);
    const ex::CEdgeKind xk = kind ? *kind : xc.kind;
    const bool decided =
        kind ? kind_decided : xc.decided_at_phi && xc.kind != ex::CEdgeKind::undetermined;
    decision(rows.kind, f_unc, decided, cedge_name(fc.status), ex::to_string(xk));
    if (fc.status == fa::CStatus::ok && xc.kind == ex::CEdgeKind::point) {
      components(rows.point, fc.point, fc.point_err, xc.point);
      components(rows.dpoint, fc.dpoint_dphi, fc.dpoint_err, xc.dpoint_dphi);
    }
    if (fc.status != fa::CStatus::invalid_input && xc.input == ex::InputStatus::ok) {
      if (tight_det) {
        bool contra = false;
        const Check ch = either(check_value(fc.det, xc.det),
                                check_fine(fc.det.value, fc.det.err, *tight_det), contra);
        reference(!contra, "the reference's determinant and the tightened one are disjoint");
        rec(rows.det, ch, [&] {
          return strf("float %.17g ± %.17g, exact ", fc.det.value, fc.det.err) + enc(xc.det) +
                 ", tightened " + enc(detail::coarse(*tight_det));
        });
      } else {
        value(rows.det, fc.det, xc.det);
      }
    }
  }

  // --- The case ------------------------------------------------------------

  // What body() carries from one observation to the next: the case's
  // features and float estimators (and its C-space partners'), the exact
  // estimated geometry, and the observations accepted so far.
  struct CaseState {
    fa::ContactFeatures f;
    fa::EstimatorCreated created;
    std::optional<fa::ContactEstimator> est2, est3;
    fa::ContactFeatures f2, f3;
    ex::EnclosedGeometry xg, xg2;
    // The reference's estimated geometry carries ψ + β_e as an enclosure by
    // doubles, which bounds its normals to about an ulp of ψ absolutely. The
    // tight reference of the modified normal is R(β_e) applied to the exact
    // nominal normal (docs/certification.md, "Tightening"): n0 is the C-face
    // normal at φ = 0 (type-B: B's normal n_B; type-A: −n_T), the modified
    // C-face normal at φ is R(β_e)n0 (type-B) or R(φ + β_e)n0 (type-A).
    // β_e is known to be exactly 0 before any observation and when both ends
    // of R_β's hull are the window ±β_max; then the modified normal is the
    // nominal one exactly.
    ex::EnclosedPoint n0;
    ex::Enclosure xbeta_e{0.0, 0.0};
    bool xbeta_zero = true;
    std::vector<fa::Config> accepted;

    fa::ContactEstimator& est() { return *created.estimator; }
    detail::FinePoint modified_normal(double phi) const {
      const ex::Enclosure beta = xbeta_zero ? ex::Enclosure{0.0, 0.0} : xbeta_e;
      return detail::rotated(n0, f.type == fa::ContactType::A ? phi : 0.0, beta);
    }
  };

  // The case's estimators and exact geometry; false (a reference failure
  // recorded) when the case cannot be run.
  bool prepare(CaseState& cs) {
    const fa::Task& task = c_.task;
    if (!fa::in_range(task, c_.contact)) {
      fail(Quantity::reference, "the contact is out of range of the task");
      return false;
    }
    cs.f = fa::contact_features(task, c_.contact);
    // Under a sensing tolerance, a type-B contact is certified against the
    // exact reference at the grown radius (docs/certification.md §5):
    // ex::sensed_features() puts ε_v at the upper end ε_hi of the enclosure
    // of ε_v + ρ_v, and the float path's bounds hold for every radius in
    // [ε̃ − excess, ε̃] ∋ ε_hi (docs/estimator.md, "Sensing tolerance").
    // Otherwise (type-A, or ε_hi above the float radius) the δ = 0 path is
    // certified and soundness under δ is checked on the float path alone.
    sensed_certified_ = false;
    fa::EstimatorOptions options;
    if (!fa::is_zero(c_.sensing) && c_.contact.type == fa::ContactType::B) {
      options.sensing = c_.sensing;
    }
    cs.created = fa::ContactEstimator::create(task, c_.contact, options);
    if (!cs.created) {
      fail(Quantity::reference, "the float estimator refused the task: " + cs.created.message);
      return false;
    }
    if (cs.created.estimator->sensed_radii().active) {
      const fa::ContactFeatures g = ex::sensed_features(cs.f, c_.sensing, feature_bits_);
      if (g.vertex.eps <= cs.created.estimator->sensed_radii().eps_v) {
        cs.f = g;
        sensed_certified_ = true;
      } else {
        cs.created = fa::ContactEstimator::create(task, c_.contact);
      }
    }
    beta_max(cs.est().beta_max(), ex::beta_max(cs.f.edge, bits_));

    // The C-space partners.
    if (c_.cspace) {
      const CSpaceExtras& extras = *c_.cspace;
      if (!fa::in_range(task, extras.second) || !fa::in_range(task, extras.third)) {
        fail(Quantity::reference, "a C-space contact is out of range of the task");
        return false;
      }
      cs.f2 = fa::contact_features(task, extras.second);
      cs.f3 = fa::contact_features(task, extras.third);
      cs.est2 = fa::ContactEstimator::create(task, extras.second).estimator;
      cs.est3 = fa::ContactEstimator::create(task, extras.third).estimator;
      if (!cs.est2 || !cs.est3) {
        fail(Quantity::reference, "the float estimator refused a C-space contact");
        return false;
      }
      cs.xg2 = ex::enclosed_geometry(cs.f2, bits_);
    }

    cs.xg = ex::enclosed_geometry(cs.f, bits_);
    cs.n0 = ex::cface(cs.f, 0.0, bits_).normal;
    return true;
  }

  // A refused configuration (by either path): its status compared; false
  // when only one path refused it (the estimators' states then differ).
  bool refused(const fa::EstimatorStep& fs, const ex::ContactVertex& xv) {
    // The float path's magnitude limits are its own (the reference has
    // none): then it said it does not know.
    const bool f_limit =
        fs.input == fa::InputStatus::out_of_range && xv.input == ex::InputStatus::ok;
    if (f_limit) {
      uncertain(Quantity::status);
    } else {
      decision(Quantity::status, false, true, fa::to_string(fs.input), ex::to_string(xv.input));
    }
    return (fs.input != fa::InputStatus::ok) == (xv.input != ex::InputStatus::ok);
  }

  // The observation's pair bounds, as the estimator grows them under a
  // certified sensing tolerance (estimator.cpp).
  void pair_bounds(CaseState& cs, const fa::Config& co) {
    fa::ContactEstimator& est = cs.est();
    fa::ObservedContact fo = fa::observe_contact(fa::detail::prepared(est), co);
    fa::EdgeObservation fe;
    if (sensed_certified_ && fo.input == fa::InputStatus::ok) {
      // The observation as the estimator grows it (estimator.cpp).
      const fa::SensedRadii& sr = est.sensed_radii();
      fo.eps_v = sr.eps_v;
      fo.vertex_err = fa::mr::up(fo.vertex_err + sr.excess);
      fe = fa::edge_observation(fo, sr.eps_a, sr.eps_b, sr.excess);
    } else {
      fe = fa::edge_observation(fo);
    }
    const ex::EdgeObservation xe = ex::edge_observation(cs.f, co, bits_);
    pair(fe.a, xe.a, xe.decided_at_phi);
    pair(fe.b, xe.b, xe.decided_at_phi);
  }

  // The exact decision of the step, with R_β when the region is not empty.
  struct ExactStep {
    ex::Status status = ex::Status::ok;
    std::optional<ex::BetaRange> range;
  };

  // The step's status compared with the exact decision.
  ExactStep step_status(const CaseState& cs, const fa::EstimatorStep& fs,
                        const ex::ContactVertex& xv, const fa::Config& co) {
    ExactStep x;
    ex::Status& xs = x.status;
    std::optional<ex::BetaRange>& xr = x.range;
    bool decided = xv.decided_at_phi;
    std::vector<fa::Config> trial = cs.accepted;
    trial.push_back(co);
    if (xv.kind == ex::RegionKind::empty) {
      xs = ex::Status::inconsistent_vertex;
    } else {
      xr = ex::beta_range(cs.f, trial, bits_);
      decided = decided && xr->decided_at_phi;
      if (xr->kind == ex::RangeKind::empty) xs = ex::Status::inconsistent_beta;
    }
    // A float "inconsistent_beta" after an undecided region is right when
    // R_β with this observation is empty, whatever the region is.
    bool equal = std::string_view(fa::to_string(fs.status)) == status_name(xs);
    if (!equal && fs.status == fa::EstimatorStatus::inconsistent_beta &&
        xs == ex::Status::inconsistent_vertex) {
      const ex::BetaRange r = ex::beta_range(cs.f, trial, bits_);
      equal = r.kind == ex::RangeKind::empty;
      decided = decided && r.decided_at_phi;
    }
    const Check sc = check_decision(fs.status == fa::EstimatorStatus::uncertain, decided, equal);
    rec(Quantity::status, sc, [&] {
      return std::string("float ") + fa::to_string(fs.status) + ", exact " + status_name(xs) +
             (decided ? "" : " (not decided at phi)");
    });
    return x;
  }

  // The nominal C-face at φ_o and the residual of c_o.
  void nominal_face(CaseState& cs, const fa::Config& co) {
    fa::ContactEstimator& est = cs.est();
    const fa::CFace ff = fa::cface(est.nominal_geometry(), co.phi, est.nominal_geometry_error());
    const ex::CFace xf = ex::cface(cs.f, co.phi, bits_);
    face(ff, xf,
         {Quantity::cface_normal, Quantity::cface_psi, Quantity::cface_d, Quantity::cface_dpsi,
          Quantity::cface_dd});
    if (ff.status == fa::CStatus::ok) {
      value(Quantity::cface_residual, fa::cface_residual(ff, co),
            ex::cface_residual(cs.f, co, bits_).value);
    }
  }

  // An observation both paths accepted: R_β, the estimated edge, and the
  // modified C-face against the exact estimated geometry, as
  // gur::exact::Estimator builds it.
  void accepted_step(CaseState& cs, const fa::Config& co, const ex::ContactVertex& xv,
                     const ex::BetaRange& xr) {
    fa::ContactEstimator& est = cs.est();
    const fa::ContactFeatures& f = cs.f;
    ex::EnclosedGeometry& xg = cs.xg;
    cs.accepted.push_back(co);
    range(est.beta_range(), xr);
    const ex::EstimatedEdge xee = ex::estimated_edge(f, co, xr.beta_e, xv.estimate, bits_);
    edge(est.edge(), xee);
    // The exact estimated geometry, as gur::exact::Estimator builds it.
    xg.type = f.type;
    if (f.type == fa::ContactType::B) {
      xg.vertex = xv.estimate_T;
      xg.edge_psi = xee.psi_W;
      xg.edge_d = xee.d_W;
    } else {
      xg.vertex = xv.estimate;
      xg.edge_psi = xee.psi_T;
      xg.edge_d = xee.d_T;
    }
    cs.xbeta_e = xr.beta_e;
    cs.xbeta_zero = !xr.intervals.empty() && xr.intervals.front().lo_is_window &&
                    xr.intervals.back().hi_is_window;
    const ex::CFace xmf = ex::cface(xg, co.phi, bits_);
    const detail::FinePoint tight = cs.modified_normal(co.phi);
    face(est.modified_cface(), xmf,
         {Quantity::mcface_normal, Quantity::mcface_psi, Quantity::mcface_d, Quantity::count_,
          Quantity::mcface_dd},
         &tight);
    if (est.modified_cface().status == fa::CStatus::ok) {
      value(Quantity::mcface_residual, est.state().face_residual,
            ex::cface_residual(xg, co, bits_));
    } else {
      uncertain(Quantity::mcface_residual);
    }
  }

  // The nominal and the modified C-edge with the case's C-space partner.
  void cspace_step(CaseState& cs, const fa::Config& co) {
    fa::ContactEstimator& est = cs.est();
    const fa::ContactFeatures& f = cs.f;
    // The nominal C-edge; exactly parallel lines have det = 0 exactly,
    // which the reference's enclosure at φ (with cos φ, sin φ enclosed)
    // cannot show.
    const ex::CEdge xc = ex::cedge(f, cs.f2, co.phi, bits_);
    const bool parallel = xc.kind == ex::CEdgeKind::parallel && xc.decided_at_phi;
    const std::optional<FineEnclosure> zero =
        parallel ? std::optional<FineEnclosure>(FineEnclosure{}) : std::nullopt;
    cedge(
        fa::cedge(est.nominal_geometry(), cs.est2->nominal_geometry(), co.phi,
                  est.nominal_geometry_error(), cs.est2->nominal_geometry_error()),
        xc,
        {Quantity::cedge_kind, Quantity::cedge_point, Quantity::cedge_dpoint, Quantity::cedge_det},
        std::nullopt, true, zero);
    // The modified C-edge: the determinant from the tightened normals,
    // and the kind from it. With β_e = 0 exactly the modified normal is
    // the nominal one, and so are the kind and the determinant.
    const ex::CEdge xm = ex::cedge(cs.xg, cs.xg2, co.phi, bits_);
    const FineEnclosure det =
        detail::cross(cs.modified_normal(co.phi), ex::cface(cs.f2, co.phi, bits_).normal);
    std::optional<ex::CEdgeKind> kind;
    bool kind_decided = true;
    std::optional<FineEnclosure> tight_det = det;
    if (cs.xbeta_zero) {
      kind = xc.kind;
      kind_decided = xc.decided_at_phi && xc.kind != ex::CEdgeKind::undetermined;
      if (parallel) tight_det = FineEnclosure{};
    } else if (xm.kind == ex::CEdgeKind::undetermined) {
      const ex::Enclosure d = detail::coarse(det);
      if (d.lo > 0.0 || d.hi < 0.0) kind = ex::CEdgeKind::point;
    }
    cedge(fa::CEdgeEstimator(est, *cs.est2).at(co.phi), xm,
          {Quantity::mcedge_kind, Quantity::mcedge_point, Quantity::mcedge_dpoint,
           Quantity::mcedge_det},
          kind, kind_decided, tight_det);
  }

  // Observation k on both paths; false when the two estimators now hold
  // different states (the rest of the case is skipped).
  bool observation(CaseState& cs, std::size_t k) {
    const std::size_t n = c_.observations.size();
    step_ = static_cast<int>(k);
    const fa::Config& co = c_.observations[k];
    ++out.steps_compared;
    fa::EstimatorStep fs;
    cs.est().observe(co, fs);
    const ex::ContactVertex xv = ex::contact_vertex(cs.f, co, bits_);

    if (fs.input != fa::InputStatus::ok || xv.input != ex::InputStatus::ok) {
      if (!refused(fs, xv)) {
        out.steps_skipped += static_cast<std::uint32_t>(n - k - 1);
        return false;
      }
      return true;
    }

    // This observation's contact vertex and pair bounds.
    vertex(fs.state.vertex, xv, co);
    pair_bounds(cs, co);
    const ExactStep x = step_status(cs, fs, xv, co);
    nominal_face(cs, co);

    const bool f_ok = fs.status == fa::EstimatorStatus::ok;
    const bool x_ok = x.status == ex::Status::ok;
    if (f_ok && x_ok) accepted_step(cs, co, xv, *x.range);
    if (c_.cspace) cspace_step(cs, co);

    if (c_.physical && (fa::is_zero(c_.sensing) || sensed_certified_) &&
        k < c_.physical->realized.size() && c_.physical->realized[k].ok) {
      physical(c_.physical->realized[k], fs, x.status, cs.f, co, f_ok && x_ok ? &*x.range : nullptr,
               cs.est());
    }

    if (f_ok != x_ok) {
      // The two estimators now hold different states.
      out.steps_skipped += static_cast<std::uint32_t>(n - k - 1);
      return false;
    }
    return true;
  }

  void body() {
    CaseState cs;
    if (!prepare(cs)) return;
    for (std::size_t k = 0; k < c_.observations.size(); ++k) {
      if (!observation(cs, k)) break;
    }
    step_ = -1;
    if (c_.cspace) citem(c_.task, cs.f, cs.f2, cs.f3, cs.est(), *cs.est2, *cs.est3);
    if (!fa::is_zero(c_.sensing) && cs.f.type == fa::ContactType::A) sensed_range_a(cs.f);
    if (c_.physical && !fa::is_zero(c_.sensing) && !sensed_certified_) sensed_physical(cs.f);
  }

  // The float estimator of the case under its sensing tolerance, or none
  // (a reference failure recorded) when it refuses the tolerance.
  std::optional<fa::ContactEstimator> sensed_estimator() {
    fa::EstimatorCreated made =
        fa::ContactEstimator::create(c_.task, c_.contact, fa::EstimatorOptions{c_.sensing});
    if (!made) {
      fail(Quantity::reference,
           "the float estimator refused the sensing tolerance: " + made.message);
    }
    return std::move(made.estimator);
  }

  // Type-A under the sensing tolerance (SPEC §6): the float estimator built
  // with δ against ex::beta_range(ex::sensed_edge(f, δ)), the exact R_β of §6
  // at the endpoint radii ε_a, ε_b one double above ε_e + ρ_a, ε_e + ρ_b
  // (the float bounds hold for every radius in [ε̃ − excess, ε̃], which holds
  // them), dilated by δ_φ. Per observation: the two pairs, and R_β after the
  // observation wherever the float computed it (its region not certainly
  // empty), along the observations the float accepted. The vertex region:
  // where the float's radii differ, §6's tapered stadium against
  // ex::sensed_contact_vertex (kind, case, estimate, radius) and its D, s
  // and normal width against the containing stadium, ex::contact_vertex with
  // ε_e = max(ε_a, ε_b) (within [ε̃ − excess, ε̃] of the float's radius);
  // with equal radii everything against that stadium. With the exact
  // estimate and β_e, the estimated edge (29)–(30). The modified C-face and the C-space objects
  // under δ are not compared (docs/certification.md §5).
  void sensed_range_a(const fa::ContactFeatures& f) {
    std::optional<fa::ContactEstimator> made = sensed_estimator();
    if (!made) return;
    fa::ContactEstimator& est = *made;
    const fa::SensedRadii& sr = est.sensed_radii();
    const ex::SensedEdge se = ex::sensed_edge(f, c_.sensing, feature_bits_);
    if (!sr.active || !se.active || se.eps_a > sr.eps_a || se.eps_b > sr.eps_b) {
      fail(Quantity::reference,
           strf("the exact grown radii (%.17g, %.17g) exceed the float's (%.17g, %.17g)", se.eps_a,
                se.eps_b, sr.eps_a, sr.eps_b));
      return;
    }
    // The float region's model: the stadium of the larger grown radius.
    fa::ContactFeatures sup = f;
    sup.edge.eps = std::max(se.eps_a, se.eps_b);
    if (sup.edge.eps > sr.eps_e) {
      fail(Quantity::reference,
           strf("the exact region radius %.17g exceeds the float's %.17g", sup.edge.eps, sr.eps_e));
      return;
    }
    std::vector<fa::Config> accepted;
    for (std::size_t k = 0; k < c_.observations.size(); ++k) {
      step_ = static_cast<int>(k);
      const fa::Config& co = c_.observations[k];
      fa::EstimatorStep fs;
      est.observe(co, fs);
      if (fs.input != fa::InputStatus::ok) continue;  // the δ = 0 pass certified the input
      const ex::ContactVertex xv = ex::contact_vertex(sup, co, bits_);
      if (xv.input != ex::InputStatus::ok) {
        fail(Quantity::reference, "the reference refused the grown region's features");
        return;
      }
      // SPEC §6's own region, V_v ∩ conv(D(V_a, ε_a) ∪ D(V_b, ε_b)), when
      // the radii differ; the stadium (ε_a = ε_b) is the δ = 0 path.
      ex::EnclosedPoint x_estimate = xv.estimate;
      ex::RegionKind x_kind = xv.kind;
      const fa::ContactVertex& fv = fs.state.vertex;
      if (fv.region.tapered && fv.region.eps_a != fv.region.eps_b) {
        const ex::SensedVertex xt = ex::sensed_contact_vertex(se, co, bits_);
        if (xt.input != ex::InputStatus::ok) {
          fail(Quantity::reference, "the reference refused the tapered region's features");
          return;
        }
        tapered_vertex(fv, xt, xv);
        x_estimate = xt.estimate;
        x_kind = xt.decided ? xt.kind : ex::RegionKind::empty;
      } else {
        vertex(fv, xv, co);
      }
      fa::ObservedContact fo = fa::observe_contact(fa::detail::prepared(est), co);
      if (fo.input == fa::InputStatus::ok) {
        // The observation as the estimator grows it (estimator.cpp).
        fo.eps_e = sr.eps_e;
        fo.edge_err = fa::mr::up(fo.edge_err + sr.excess);
        const fa::EdgeObservation fe = fa::edge_observation(fo, sr.eps_a, sr.eps_b, sr.excess);
        const ex::EdgeObservation xe = ex::edge_observation(se, co, bits_);
        pair(fe.a, xe.a, xe.decided_at_phi);
        pair(fe.b, xe.b, xe.decided_at_phi);
      }
      if (fs.region == fa::RegionKind::empty) continue;  // R_β not computed
      std::vector<fa::Config> trial = accepted;
      trial.push_back(co);
      const ex::BetaRange xr = ex::beta_range(se, trial, bits_);
      const bool ok = fs.status == fa::EstimatorStatus::ok;
      range(ok ? est.beta_range() : fs.state.beta_range, xr, false);
      if (ok && x_kind != ex::RegionKind::empty && xr.kind == ex::RangeKind::nonempty) {
        edge(est.edge(), ex::estimated_edge(f, co, xr.beta_e, x_estimate, bits_));
      }
      if (ok) accepted.push_back(co);
    }
    step_ = -1;
  }

  // Soundness under the sensing tolerance (SPEC §6): the float estimator
  // built with δ, fed the readings within δ of the realized contacts; per
  // observation the float halves of the soundness rows of physical() (the
  // exact rows under δ are sensed_range_a()'s and the type-B ones',
  // docs/certification.md §5).
  void sensed_physical(const fa::ContactFeatures& f) {
    std::optional<fa::ContactEstimator> made = sensed_estimator();
    if (!made) return;
    fa::ContactEstimator& est = *made;
    const std::size_t n = std::min(c_.observations.size(), c_.physical->realized.size());
    for (std::size_t k = 0; k < n; ++k) {
      step_ = static_cast<int>(k);
      const fa::RealizedContact& rc = c_.physical->realized[k];
      const fa::Config& co = c_.observations[k];
      fa::EstimatorStep fs;
      est.observe(co, fs);
      if (!rc.ok || fs.input != fa::InputStatus::ok) continue;
      const bool rejects = fs.status == fa::EstimatorStatus::inconsistent_vertex ||
                           fs.status == fa::EstimatorStatus::inconsistent_beta;
      soundness(Quantity::sound_status, !rejects, [&] {
        return strf(
                   "delta (%.17g, %.17g): a reading within delta of a realized contact was "
                   "rejected: float ",
                   c_.sensing.delta_p, c_.sensing.delta_phi) +
               fa::to_string(fs.status);
      });
      const fa::Vec2 vw = rc.vertex_W;
      const double place_err =
          f.type == fa::ContactType::B
              ? 0x1p-50 * (std::fabs(rc.c.x) + std::fabs(rc.c.y) + std::fabs(rc.vertex_own.x) +
                           std::fabs(rc.vertex_own.y))
              : 0.0;
      // The reading is the rounding of a point within δ of c_a: beyond δ by
      // at most u(|x_o| + |y_o|) in position and u|φ_o| in orientation,
      // which moves a feature point q by u|φ_o||q| more (q: the contact
      // vertex or, type-A, the farther edge endpoint).
      const double q_own = f.type == fa::ContactType::B
                               ? std::fabs(rc.vertex_own.x) + std::fabs(rc.vertex_own.y)
                               : std::max(std::fabs(rc.edge_a.x) + std::fabs(rc.edge_a.y),
                                          std::fabs(rc.edge_b.x) + std::fabs(rc.edge_b.y));
      const double reading_err =
          0x1p-50 * (std::fabs(co.x) + std::fabs(co.y) + (std::fabs(co.phi) + 1.0) * q_own);
      fa::VertexRegion widened = fs.state.vertex.region;
      const double allow_v = place_err + reading_err + std::fabs(rc.residual);
      widened.eps_v += allow_v;
      widened.eps_e += allow_v;
      if (widened.tapered) {
        widened.eps_a += allow_v;
        widened.eps_b += allow_v;
        widened.eps_e = std::max(widened.eps_a, widened.eps_b);
      }
      const fa::Membership fm = fa::contains(widened, vw);
      soundness(Quantity::sound_vertex, fm != fa::Membership::outside, [&] {
        return strf(
            "delta (%.17g, %.17g): the actual vertex (%.17g, %.17g) is outside the "
            "region: float %s",
            c_.sensing.delta_p, c_.sensing.delta_phi, vw.x, vw.y, fa::to_string(fm));
      });
      if (fs.status != fa::EstimatorStatus::ok) continue;
      const double beta = rc.beta;
      const double allow_b =
          0x1p-50 * (std::fabs(beta) + std::fabs(co.phi) + 1.0) + 0x1p-1000;  // and φ_o's rounding
      bool f_in = false;
      const fa::BetaSet& outer = est.beta_range().outer;
      for (std::uint8_t i = 0; i < outer.n; ++i) {
        f_in = f_in || (outer.iv[i].lo - allow_b <= beta && beta <= outer.iv[i].hi + allow_b);
      }
      soundness(Quantity::sound_beta, f_in, [&] {
        return strf("delta (%.17g, %.17g): the actual beta %.17g is outside R_beta ",
                    c_.sensing.delta_p, c_.sensing.delta_phi, beta) +
               set(outer);
      });
    }
    step_ = -1;
  }

  // Soundness of one realized observation: it is not rejected, the actual
  // vertex is in the region, the actual β in R_β (float and exact).
  void physical(const fa::RealizedContact& rc, const fa::EstimatorStep& fs, ex::Status xs,
                const fa::ContactFeatures& f, const fa::Config& co, const ex::BetaRange* xr,
                const fa::ContactEstimator& est) {
    const bool f_rejects = fs.status == fa::EstimatorStatus::inconsistent_vertex ||
                           fs.status == fa::EstimatorStatus::inconsistent_beta;
    const bool x_rejects =
        xs == ex::Status::inconsistent_vertex || xs == ex::Status::inconsistent_beta;
    soundness(Quantity::sound_status, !f_rejects && !x_rejects, [&] {
      return std::string("a realized contact was rejected: float ") + fa::to_string(fs.status) +
             ", exact " + status_name(xs);
    });
    // The actual vertex in {W} is the rounding of the real one (type-B: the
    // placement in long double, then to double) and the realized contact
    // holds up to the residual: both are allowed for.
    const fa::Vec2 vw = rc.vertex_W;
    const double place_err =
        c_.contact.type == fa::ContactType::B
            ? 0x1p-50 * (std::fabs(co.x) + std::fabs(co.y) + std::fabs(rc.vertex_own.x) +
                         std::fabs(rc.vertex_own.y))
            : 0.0;
    double allow_v = place_err + std::fabs(rc.residual);
    fa::VertexRegion region = fs.state.vertex.region;
    if (sensed_certified_) {
      // The reading within δ of c_a, rounded: see sensed_physical().
      allow_v += 0x1p-50 * (std::fabs(co.x) + std::fabs(co.y) +
                            (std::fabs(co.phi) + 1.0) *
                                (std::fabs(rc.vertex_own.x) + std::fabs(rc.vertex_own.y)));
      region.eps_v += allow_v;
      region.eps_e += allow_v;
    }
    const fa::Membership fm = fa::contains(region, vw);
    const ex::RegionMembership xm = ex::region_contains(f, co, vw, bits_);
    // The exact path passes when its enclosure of the margin reaches
    // −allow_v; a wider enclosure reaches it more often. The filter tier's
    // pass stands only when every point of its enclosure does (then so does
    // the true margin, which the exact path's enclosure holds).
    if (filter_ && fm != fa::Membership::outside && !(xm.margin.hi < -allow_v) &&
        !(xm.margin.lo >= -allow_v)) {
      indecisive = true;
    }
    soundness(Quantity::sound_vertex, fm != fa::Membership::outside && !(xm.margin.hi < -allow_v),
              [&] {
                return strf(
                           "the actual vertex (%.17g, %.17g) is outside the region: float %s, "
                           "exact margin ",
                           vw.x, vw.y, fa::to_string(fm)) +
                       enc(xm.margin) + strf(" (allowance %.3g)", allow_v);
              });
    if (xr == nullptr) return;
    const double beta = rc.beta;
    const double allow_b = sensed_certified_
                               ? 0x1p-50 * (std::fabs(beta) + std::fabs(co.phi) + 1.0) + 0x1p-1000
                               : 0x1p-50 * std::fabs(beta) + 0x1p-1000;
    bool f_in = false, x_in = false;
    const fa::BetaSet& outer = est.beta_range().outer;
    for (std::uint8_t i = 0; i < outer.n; ++i) {
      f_in = f_in || (outer.iv[i].lo - allow_b <= beta && beta <= outer.iv[i].hi + allow_b);
    }
    bool x_sure = false;
    for (const ex::BetaInterval& iv : xr->intervals) {
      x_in = x_in || (iv.lo.lo - allow_b <= beta && beta <= iv.hi.hi + allow_b);
      // Within the ends' other sides: within the exact path's possible
      // extent too, whatever the true ends are (both enclosures hold them;
      // the intervals are the same, R_β being decided at φ).
      x_sure = x_sure || (iv.lo.hi - allow_b <= beta && beta <= iv.hi.lo + allow_b);
    }
    if (filter_ && f_in && x_in && !x_sure) indecisive = true;
    soundness(Quantity::sound_beta, f_in && x_in, [&] {
      return strf("the actual beta %.17g is outside R_beta: float %s ", beta, f_in ? "in" : "out") +
             set(outer) + strf(", exact %s ", x_in ? "in" : "out") + set(*xr);
    });
  }

  // The nominal C-item (contact, second, third): α at n_i and n_g, the
  // C-arc's points and its tangent v_t.
  void citem(const fa::Task& task, const fa::ContactFeatures& f, const fa::ContactFeatures& f2,
             const fa::ContactFeatures& f3, const fa::ContactEstimator& e1,
             const fa::ContactEstimator& e2, const fa::ContactEstimator& e3) {
    const CSpaceExtras& cs = *c_.cspace;
    const fa::CItem item{e1.nominal_geometry(),       e2.nominal_geometry(),
                         e3.nominal_geometry(),       e1.nominal_geometry_error(),
                         e2.nominal_geometry_error(), e3.nominal_geometry_error()};
    const ex::CItem xitem{f, f2, f3};
    // Whether α was compared at each end (both float and reference decided
    // it): the arc is checked only then.
    bool alpha_compared[2] = {false, false};
    const fa::Config ends[2] = {cs.n_i, cs.n_g};
    for (int e = 0; e < 2; ++e) {
      const fa::CAlpha fa_ = fa::citem_alpha(item, ends[e], fa::kInfinity);
      const ex::CAlpha xa = ex::citem_alpha(xitem, ends[e], bits_);
      const bool f_unc =
          fa_.status == fa::CStatus::uncertain || fa_.status == fa::CStatus::invalid_input;
      const char* fname = fa_.status == fa::CStatus::ok ? "ok" : "degenerate";
      decision(Quantity::citem_kind, f_unc, true, fname, xa.degenerate ? "degenerate" : "ok");
      if (fa_.status == fa::CStatus::ok && !xa.degenerate) {
        value(Quantity::citem_alpha, fa_.alpha, xa.alpha);
        alpha_compared[e] = true;
      }
    }
    const fa::CArcResult arc = fa::carc(item, cs.n_i, cs.n_g, fa::kInfinity);
    if (arc.status != fa::CStatus::ok || arc.arc.translation || !alpha_compared[0] ||
        !alpha_compared[1]) {
      return;
    }
    const double length = std::max(fa::characteristic_length(task.moving), 1e-300);
    for (const double phi : cs.arc_phis) {
      const fa::CArcPoint fp = fa::carc_point_at_phi(arc.arc, phi);
      const ex::CArcPoint xp = ex::carc_point_at_phi(xitem, cs.n_i, cs.n_g, phi, bits_, length);
      if (fp.status != fa::CStatus::ok) {
        uncertain(Quantity::carc_point);
        continue;
      }
      if (xp.degenerate || xp.input != ex::InputStatus::ok) continue;
      components(Quantity::carc_point, {fp.c.x, fp.c.y}, fp.err_xy, xp.position);
      tangent(arc.arc, fp.c, length, xp);
    }
  }

  // v_t at orientation φ against the reference's (carc_point_at_phi with
  // the same length scale: MPFI at the reference's precision from its
  // C-edges, their derivatives and the α's, each component an enclosure
  // with tails).
  void tangent(const fa::CArc& arc, const fa::Config& at, double length, const ex::CArcPoint& xp) {
    const fa::Tangent ft = fa::carc_tangent(arc, at, length);
    if (ft.status != fa::CStatus::ok) {
      uncertain(Quantity::carc_tangent);
      return;
    }
    if (!xp.has_tangent) return;
    const Check ch = worse(worse(check_value(ft.x, ft.err_xy, xp.tangent_x),
                                 check_value(ft.y, ft.err_xy, xp.tangent_y)),
                           check_value(ft.phi, ft.err_phi, xp.tangent_phi));
    rec(Quantity::carc_tangent, ch, [&] {
      return strf("float (%.17g, %.17g, %.17g) ± (%.3g, %.3g), reference ", ft.x, ft.y, ft.phi,
                  ft.err_xy, ft.err_phi) +
             enc(xp.tangent_x) + " " + enc(xp.tangent_y) + " " + enc(xp.tangent_phi);
    });
  }
};

}  // namespace

#if defined(GUR_EXACT_TWIN)

std::optional<CaseResult> detail::twin_attempt(const Case& c, const CrossCheckOptions& opt) {
  const unsigned bits = std::max(opt.bits, ex::kMinBits);
  Run run(c, ex::kMinBits, false, bits, true);
  run.go();
  CaseResult& r = run.out;
  if (run.indecisive || !r.failures.empty()) return std::nullopt;
  for (const Tally& t : r.tally) {
    if (t.violations > 0 || t.unresolved > 0 || t.soundness_failures > 0) return std::nullopt;
  }
  for (Tally& t : r.tally) {
    t.filtered = t.checks;
    t.interval = t.checks;
  }
  r.filtered = true;
  r.interval = true;
  return std::move(r);
}

#else

std::string_view to_string(Quantity q) noexcept {
  const auto i = static_cast<std::size_t>(q);
  return i < kQuantityCount ? kNames[i].name : "unknown";
}

std::optional<Quantity> quantity_from_name(std::string_view name) noexcept {
  for (const NameOf& n : kNames) {
    if (name == n.name) return n.q;
  }
  return std::nullopt;
}

void Tally::add(const Check& c) {
  ++checks;
  switch (c.outcome) {
    case Outcome::certified:
      ++certified;
      break;
    case Outcome::uncertain:
      ++uncertain;
      break;
    case Outcome::violation:
      ++violations;
      break;
    case Outcome::undecided:
      ++unresolved;
      break;
  }
  if ((c.outcome == Outcome::certified || c.outcome == Outcome::violation) &&
      !std::isnan(c.ratio)) {
    worst_ratio = std::max(worst_ratio, c.ratio);
  }
}

void Tally::merge(const Tally& o) {
  // The worst case: the larger ratio, and on a tie the smaller index, so
  // that merged shards name the case a single run names.
  if (o.worst_ratio > worst_ratio ||
      (o.worst_ratio == worst_ratio && o.worst_ratio > 0.0 && o.worst_case < worst_case)) {
    worst_case = o.worst_case;
  }
  checks += o.checks;
  certified += o.certified;
  uncertain += o.uncertain;
  violations += o.violations;
  unresolved += o.unresolved;
  soundness_failures += o.soundness_failures;
  worst_ratio = std::max(worst_ratio, o.worst_ratio);
  filtered += o.filtered;
  interval += o.interval;
}

bool CaseResult::failed() const noexcept {
  for (const Tally& t : tally) {
    if (t.violations > 0 || t.soundness_failures > 0) return true;
  }
  return false;
}

bool CaseResult::unresolved() const noexcept {
  for (const Tally& t : tally) {
    if (t.unresolved > 0) return true;
  }
  return false;
}

bool CaseResult::uncertain() const noexcept {
  for (const Tally& t : tally) {
    if (t.uncertain > 0) return true;
  }
  return false;
}

CaseResult cross_check_at(const Case& c, unsigned bits, bool explain) {
  Run run(c, bits, explain);
  run.go();
  return std::move(run.out);
}

std::optional<CaseResult> filter_attempt(const Case& c, const CrossCheckOptions& opt) {
  const unsigned bits = std::max(opt.bits, ex::kMinBits);
  const unsigned fbits = std::max(opt.filter_bits, ex::kMinBits);
  Run run(c, fbits, false, bits, true);
  run.go();
  CaseResult& r = run.out;
  // Every comparison decided, and no failure of any kind: a violation, an
  // undecided comparison, a reference or soundness failure goes to the
  // exact path, so that what it reports (the failures' details included)
  // is the exact path's.
  if (run.indecisive || !r.failures.empty()) return std::nullopt;
  for (const Tally& t : r.tally) {
    if (t.violations > 0 || t.unresolved > 0 || t.soundness_failures > 0) return std::nullopt;
  }
  for (Tally& t : r.tally) t.filtered = t.checks;
  r.filtered = true;
  return std::move(r);
}

CaseResult cross_check(const Case& c, const CrossCheckOptions& opt) {
  unsigned bits = std::max(opt.bits, ex::kMinBits);
  if (!opt.exact_only && !opt.explain && std::max(opt.filter_bits, ex::kMinBits) < bits) {
    if (opt.interval_twin) {
      if (std::optional<CaseResult> r = detail::twin_attempt(c, opt)) return std::move(*r);
    }
    if (std::optional<CaseResult> r = filter_attempt(c, opt)) return std::move(*r);
  }
  for (;;) {
    CaseResult r = cross_check_at(c, bits, opt.explain);
    bool undecided = false;
    for (const Tally& t : r.tally) undecided = undecided || t.unresolved > 0;
    if (!undecided || bits >= opt.max_bits) return r;
    bits = std::min(opt.max_bits, 2 * bits);
  }
}

#endif

}  // namespace gur::compare
