// Contact identification (identify.hpp): the three tests on every basic
// contact of a task at one observed configuration.
#include "gur/fast/identify.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "contact_edge_internal.hpp"
#include "gur/fast/angle.hpp"
#include "gur/fast/validate.hpp"
#include "sensing_internal.hpp"
#include "uncertainty_detail.hpp"

namespace gur::fast {

const char* to_string(Compatibility c) noexcept {
  switch (c) {
    case Compatibility::compatible:
      return "compatible";
    case Compatibility::excluded:
      return "excluded";
    case Compatibility::uncertain:
      return "uncertain";
  }
  return "unknown";
}

const char* to_string(ContactTest t) noexcept {
  switch (t) {
    case ContactTest::none:
      return "none";
    case ContactTest::vertex_region:
      return "vertex_region";
    case ContactTest::orientation_range:
      return "orientation_range";
    case ContactTest::free_side:
      return "free_side";
  }
  return "unknown";
}

const char* to_string(FreeSide f) noexcept {
  switch (f) {
    case FreeSide::not_computed:
      return "not_computed";
    case FreeSide::not_applicable:
      return "not_applicable";
    case FreeSide::fits:
      return "fits";
    case FreeSide::excluded:
      return "excluded";
    case FreeSide::uncertain:
      return "uncertain";
  }
  return "unknown";
}

const char* to_string(IdentifyStatus s) noexcept {
  switch (s) {
    case IdentifyStatus::ok:
      return "ok";
    case IdentifyStatus::invalid_input:
      return "invalid_input";
    case IdentifyStatus::buffer_too_small:
      return "buffer_too_small";
  }
  return "unknown";
}

namespace {

constexpr double kPi = 3.141592653589793;     // π_d < π
constexpr double kTwoPi = 6.283185307179586;  // 2π_d < 2π, 2π − 2π_d < 2.45·10⁻¹⁶
constexpr double kHalfPi = 1.5707963267948966;
constexpr double kPiUp = 3.1415926535897936;  // > π

// The angle bound of the free-side test. Every angle below is computed
// from features made by edge_feature(): a direction d = fl(fl(1/ℓ)·v) of the
// exact edge vector v, each component within relative 8u of v/|v| (the
// derivation of kNominalNormal, float/src/cface.cpp), which turns it by at
// most 16u; atan2 adds λ|θ| ≤ 4uπ < 13u: each of θ_out, θ_in and ψ is within
// 30u of the exact angle. α = θ_in − θ_out (+ 2π_d): 60u, one rounding of a
// value ≤ 2π (≤ 7u) and the 2π_d error (< 2.2u). y = θ_out − ψ + π/2
// (reduced): 60u, three roundings of values ≤ 2π (≤ 21u), π/2 and 2π_d
// (< 3u). In classify(): x = y + sφ (reduced): one rounding (≤ 7u) and the
// reduction (< 2.2u), plus the reduction error e_φ of φ; lo = x + α − b − π
// and hi = x + b: three roundings of values ≤ 4π (≤ 38u). Altogether below
// 230u + e_φ < 2.6·10⁻¹⁴ + e_φ for each end of the required interval;
// kAngleSlack = 10⁻¹³ covers it four times over.
constexpr double kAngleSlack = 1e-13;

double reduce_pm_pi(double a) noexcept {
  if (a > kPi) return a - kTwoPi;
  if (a <= -kPi) return a + kTwoPi;
  return a;
}

double upper(const BetaMax& b) noexcept {
  if (b.input != InputStatus::ok || !std::isfinite(b.value.err)) return kPiUp;
  return std::min(kPiUp, std::nextafter(b.value.value + b.value.err, 4.0));
}

double lower(const BetaMax& b) noexcept {
  if (b.input != InputStatus::ok || !std::isfinite(b.value.err)) return 0.0;
  return std::max(0.0, std::nextafter(b.value.value - b.value.err, -1.0));
}

// Distance between two closed intervals (0 when they meet).
double gap(double lo1, double hi1, double lo2, double hi2) noexcept {
  if (hi1 < lo2) return lo2 - hi1;
  if (hi2 < lo1) return lo1 - hi2;
  return 0.0;
}

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

std::string degrees(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f°", rad * 180.0 / kPi);
  return buf;
}

}  // namespace

// (Built with append: GCC 12's -Wrestrict misfires on "literal" + std::string at -O3.)
std::string vertex_name(const Contact& c) {
  std::string s;
  if (c.type == ContactType::B) {
    s.append("A.v").append(std::to_string(c.vertex));
  } else {
    s.append("B").append(std::to_string(c.object)).append(".v").append(std::to_string(c.vertex));
  }
  return s;
}

std::string edge_name(const Contact& c) {
  std::string s;
  if (c.type == ContactType::B) {
    s.append("B").append(std::to_string(c.object)).append(".e").append(std::to_string(c.edge));
  } else {
    s.append("A.e").append(std::to_string(c.edge));
  }
  return s;
}

IdentifierCreated ContactIdentifier::create(const Task& task, const EstimatorOptions& options) {
  IdentifierCreated out;
  const SensingStatus sst = validate(options.sensing);
  if (sst != SensingStatus::ok) {
    out.error = EstimatorError::invalid_sensing;
    out.message = std::string("sensing tolerance refused (") + to_string(sst) +
                  "): delta_p and delta_phi must be finite, at least 0, delta_phi below pi/2";
    return out;
  }
  for (const Diagnostic& d : validate(task)) {
    if (d.severity == Severity::error) {
      out.error = EstimatorError::invalid_task;
      out.message = "invalid task: " + to_string(d);
      return out;
    }
  }
  ContactIdentifier id;
  id.sensing_ = options.sensing;
  id.contacts_ = enumerate_contacts(task);
  id.entries_.reserve(id.contacts_.size());
  for (const Contact& c : id.contacts_) {
    const ContactFeatures f = contact_features(task, c);
    Entry e;
    e.contact = c;
    e.prepared = prepare_contact(f);
    if (e.prepared.input != InputStatus::ok) {
      out.error = EstimatorError::invalid_features;
      out.message = "contact " + label(c) + ": its features are refused (" +
                    to_string(e.prepared.input) + ")";
      return out;
    }
    e.beta_max =
        beta_max(e.prepared.l0.value, e.prepared.eps_e, e.prepared.eps_te, e.prepared.l0.err);
    e.initial = BetaRange::initial(e.beta_max);
    // The wedge of the vertex's polygon at the contact vertex: the ray along
    // the edge leaving it (angle θ_out) and the ray back along the edge
    // entering it (θ_in); the interior is counter-clockwise from the first
    // to the second (the polygon is counter-clockwise).
    const Polygon& vp = c.type == ContactType::B ? task.moving : task.statics[c.object];
    const std::size_t n = vp.size();
    const EdgeFeature out_edge = edge_feature(vp, c.vertex);
    const EdgeFeature in_edge = edge_feature(vp, (c.vertex + n - 1) % n);
    const double theta_out = std::atan2(out_edge.direction.y, out_edge.direction.x);
    const double theta_in = std::atan2(-in_edge.direction.y, -in_edge.direction.x);
    double alpha = theta_in - theta_out;
    if (alpha <= 0.0) alpha += kTwoPi;
    e.alpha = alpha;
    const BetaMax bm_out = beta_max(out_edge);
    const BetaMax bm_in = beta_max(in_edge);
    e.b_out = upper(bm_out);
    e.b_in = upper(bm_in);
    e.b_out_lo = lower(bm_out);
    e.b_in_lo = lower(bm_in);
    e.y = reduce_pm_pi(reduce_pm_pi(theta_out - f.edge.psi) + kHalfPi);
    e.phi_sign = c.type == ContactType::B ? 1.0 : -1.0;
    e.sensed = detail::sensed_radii_of(e.prepared, options.sensing);
    id.entries_.push_back(e);
  }
  out.identifier.emplace(std::move(id));
  return out;
}

namespace {

// Stage 1 of classify() and region_verdict(): V_v ∩ E(0) of the (grown)
// observation.
ContactVertex vertex_test(const ObservedContact& o, const SensedRadii& sr) noexcept {
  ContactVertex cv;
  if (sr.active) {
    detail::sensed_vertex(o, sr, cv);
  } else {
    detail::contact_vertex_observed(o, cv);
  }
  return cv;
}

// update(), or under δ_φ (type-A) the dilated update.
RangeUpdate update_of(const SensedRadii& sr, const BetaRange& old,
                      const EdgeObservation& obs) noexcept {
  if (sr.delta_phi > 0.0) {
    RangeUpdate r;
    r.input = obs.input;
    r.kind = detail::update_into_dilated(old, obs, sr.delta_phi, r.range);
    return r;
  }
  return update(old, obs);
}

// Stage 2's exclusion: by how much, the lines meeting the three disks
// without the β_max cap.
void report_range_excluded(const SensedRadii& sr, const EdgeObservation& eo,
                           ContactVerdict& v) noexcept {
  BetaMax unbounded;
  unbounded.kind = BetaMaxCase::unbounded;
  unbounded.value = {kPi, 1.3e-16};
  const RangeUpdate wide = update_of(sr, BetaRange::initial(unbounded), eo);
  double nearest = kInfinity;
  for (std::uint8_t k = 0; k < wide.range.outer.n; ++k) {
    nearest =
        std::min(nearest, gap(0.0, 0.0, wide.range.outer.iv[k].lo, wide.range.outer.iv[k].hi));
  }
  v.verdict = Compatibility::excluded;
  v.test = ContactTest::orientation_range;
  v.amount = std::isfinite(nearest) ? std::max(0.0, nearest - v.beta_max) : kInfinity;
  v.threshold = v.beta_max;
}

// The free-side condition (docs/estimator.md). At the contact the vertex
// polygon's wedge, rays at θ_out + β_o and θ_out + α + β_i (in {W}), must lie
// in the half-plane on the outer side of the contact edge, whose outward
// normal is at ν + β (in {W}): with x = θ_out − ν + π/2 (mod 2π),
//   x + β_o − β ≥ 0   and   x + α + β_i − β ≤ π.
// Some |β_o| ≤ b_out, |β_i| ≤ b_in satisfy both iff
//   β ∈ [x + α − b_in − π, x + b_out]   (modulo 2π),
// which is empty for a wedge wider than π + b_in + b_out. In {W}: type-B
// θ_out = θ_out,T + φ and ν = ψ (B's edge); type-A θ_out is B's and
// ν = ψ_T + φ: x = y + φ, resp. y − φ, with y precomputed.
// Sets v.free_side (excluded, fits or uncertain), v.required and, when
// excluded, v.amount and v.threshold; range is stage 2's R_β.
void free_side_test(const ContactIdentifier::Entry& e, const BetaRange& range, double phi,
                    const SensingTolerance& sensing, ContactVerdict& v) noexcept {
  // φ reduced modulo 2π exactly (docs/float-cspace.md, "Reduction of an
  // input angle"): r is within e_φ = ½ulp(r)·(1 + 2⁻⁵¹) + 2⁻¹³⁵ < 2.3·10⁻¹⁶
  // of φ − 2πk, whatever the size of φ, and e_φ = 0 for |φ| ≤ π_d.
  const Bounded red = reduce_two_pi(phi);
  const double r = red.value;
  const double e_phi = red.err;
  const double x = reduce_pm_pi(e.y + e.phi_sign * r);
  // With the upper bounds of the two β_max (an enclosure for exclusion)
  // and with their lower bounds (a subset, for "fits").
  const double lo = x + e.alpha - e.b_in - kPi;
  const double hi = x + e.b_out;
  const double lo_in = x + e.alpha - e.b_in_lo - kPi;
  const double hi_in = x + e.b_out_lo;
  // Under δ the actual φ is within δ_φ of φ_o: x within δ_φ more.
  const double slack = sensing.delta_phi > 0.0
                           ? std::nextafter(kAngleSlack + e_phi + sensing.delta_phi, kInfinity)
                           : kAngleSlack + e_phi;
  // The copy nearest to 0, for the report.
  const double mid = 0.5 * (lo + hi);
  const double shift = -kTwoPi * std::nearbyint(mid / kTwoPi);
  v.required = {lo + shift, hi + shift};
  if (lo - hi > 2.0 * slack) {
    v.free_side = FreeSide::excluded;
    v.amount = e.alpha - e.b_in - e.b_out - kPi;
    v.threshold = kPi;
    return;
  }
  double nearest = kInfinity;
  bool fits = false;
  for (int k = -2; k <= 2; ++k) {
    const double lk = lo + k * kTwoPi;
    const double hk = hi + k * kTwoPi;
    for (std::uint8_t j = 0; j < range.outer.n; ++j) {
      nearest = std::min(nearest, gap(lk, hk, range.outer.iv[j].lo, range.outer.iv[j].hi));
    }
    const double lk_in = lo_in + k * kTwoPi;
    const double hk_in = hi_in + k * kTwoPi;
    for (std::uint8_t j = 0; j < range.inner.n; ++j) {
      const double a = std::max(lk_in + slack, range.inner.iv[j].lo);
      const double b = std::min(hk_in - slack, range.inner.iv[j].hi);
      if (a <= b) fits = true;
    }
  }
  if (nearest > 2.0 * slack) {
    v.free_side = FreeSide::excluded;
    v.amount = nearest;
    v.threshold = 0.0;
  } else {
    v.free_side = fits ? FreeSide::fits : FreeSide::uncertain;
  }
}

}  // namespace

// The three tests (docs/estimator.md): the vertex region, the orientation
// range, and the free side (derived above free_side_test()).
ContactVerdict ContactIdentifier::classify(std::size_t index, const Config& c) const noexcept {
  return classify(index, c, std::isfinite(c.phi) ? Rotation::of(c.phi) : Rotation{});
}

Compatibility ContactIdentifier::region_verdict(std::size_t index, const Config& c) const noexcept {
  if (index >= entries_.size() || !std::isfinite(c.phi)) return Compatibility::uncertain;
  const Entry& e = entries_[index];
  ObservedContact o = detail::observe_contact(e.prepared, c, Rotation::of(c.phi));
  if (o.input != InputStatus::ok) return Compatibility::uncertain;
  const SensedRadii& sr = e.sensed;
  if (sr.active) detail::grow(o, sr);
  // The same stage as classify()'s test 1.
  const ContactVertex cv = vertex_test(o, sr);
  switch (cv.kind) {
    case RegionKind::empty:
      return Compatibility::excluded;
    case RegionKind::uncertain:
      return Compatibility::uncertain;
    default:
      return Compatibility::compatible;
  }
}

// classify() with the rotation of φ_o given (rot = Rotation::of(c.phi)):
// identify() rotates once for every contact. Identical results.
ContactVerdict ContactIdentifier::classify(std::size_t index, const Config& c,
                                           const Rotation& rot) const noexcept {
  ContactVerdict v;
  if (index >= entries_.size()) return v;
  const Entry& e = entries_[index];
  v.contact = e.contact;
  v.beta_max = upper(e.beta_max);
  ObservedContact o = detail::observe_contact(e.prepared, c, rot);
  if (o.input != InputStatus::ok) return v;
  const SensedRadii& sr = e.sensed;
  if (sr.active) detail::grow(o, sr);  // SPEC §6 (docs/estimator.md)

  // 1. V_v ∩ E(0).
  const ContactVertex cv = vertex_test(o, sr);
  v.region = cv.kind;
  v.distance = cv.distance;
  v.radius_sum = o.eps_v + o.eps_e;
  if (cv.kind == RegionKind::empty) {
    v.verdict = Compatibility::excluded;
    v.test = ContactTest::vertex_region;
    v.amount = std::max(0.0, cv.distance.value - v.radius_sum);
    v.threshold = v.radius_sum;
    return v;
  }
  ContactTest first_uncertain =
      cv.kind == RegionKind::uncertain ? ContactTest::vertex_region : ContactTest::none;

  // 2. R_β of this observation alone.
  const EdgeObservation eo =
      sr.active ? edge_observation(o, sr.eps_a, sr.eps_b, sr.excess) : edge_observation(o);
  const RangeUpdate ru = update_of(sr, e.initial, eo);
  v.range = ru.kind;
  if (ru.kind == RangeKind::empty) {
    report_range_excluded(sr, eo, v);
    return v;
  }
  v.range_hull = {ru.range.outer.lo(), ru.range.outer.hi()};
  if (ru.kind == RangeKind::uncertain && first_uncertain == ContactTest::none) {
    first_uncertain = ContactTest::orientation_range;
  }

  // 3. The free side.
  v.interior_angle = e.alpha;
  if (eo.a.kind != PairKind::bounds || eo.b.kind != PairKind::bounds) {
    v.free_side = FreeSide::not_applicable;
  } else {
    free_side_test(e, ru.range, c.phi, sensing_, v);
    if (v.free_side == FreeSide::excluded) {
      v.verdict = Compatibility::excluded;
      v.test = ContactTest::free_side;
      return v;
    }
    if (v.free_side == FreeSide::uncertain && first_uncertain == ContactTest::none) {
      first_uncertain = ContactTest::free_side;
    }
  }
  v.test = first_uncertain;
  v.verdict =
      first_uncertain == ContactTest::none ? Compatibility::compatible : Compatibility::uncertain;
  return v;
}

IdentifySummary ContactIdentifier::identify(const Config& c_o,
                                            std::span<ContactVerdict> out) const noexcept {
  IdentifySummary s;
  if (out.size() < entries_.size()) {
    s.status = IdentifyStatus::buffer_too_small;
    return s;
  }
  const Rotation rot = std::isfinite(c_o.phi) ? Rotation::of(c_o.phi) : Rotation{};
  if (!entries_.empty()) {
    s.input = detail::observe_contact(entries_[0].prepared, c_o, rot).input;
    if (s.input != InputStatus::ok) {
      s.status = IdentifyStatus::invalid_input;
      return s;
    }
  }
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    out[i] = classify(i, c_o, rot);
    switch (out[i].verdict) {
      case Compatibility::compatible:
        ++s.compatible;
        break;
      case Compatibility::excluded:
        ++s.excluded;
        break;
      case Compatibility::uncertain:
        ++s.uncertain;
        break;
    }
  }
  s.written = entries_.size();
  return s;
}

std::vector<ContactVerdict> ContactIdentifier::identify(const Config& c_o) const {
  std::vector<ContactVerdict> v(entries_.size());
  if (identify(c_o, v).status != IdentifyStatus::ok) v.clear();
  return v;
}

std::string explain(const ContactVerdict& v) {
  const std::string head = label(v.contact) + " " + to_string(v.verdict);
  const std::string vn = vertex_name(v.contact);
  const std::string en = edge_name(v.contact);
  if (v.verdict == Compatibility::compatible) {
    return head + ": vertex " + vn + " is " + num(v.distance.value) + " from edge " + en +
           " (within ε_v + ε_e = " + num(v.radius_sum) + "), R_β = [" + num(v.range_hull.lo) +
           ", " + num(v.range_hull.hi) + "]" +
           (v.free_side == FreeSide::fits ? ", realizable from the free side" : "");
  }
  const bool ex = v.verdict == Compatibility::excluded;
  switch (v.test) {
    case ContactTest::vertex_region:
      if (ex) {
        return head + ": vertex " + vn + " is " + num(v.distance.value) + " from edge " + en +
               ", farther than ε_v + ε_e = " + num(v.threshold) + " by " + num(v.amount) +
               " (V_v ∩ E(0) is empty)";
      }
      return head + ": vertex " + vn + " is " + num(v.distance.value) + " ± " +
             num(v.distance.err) + " from edge " + en +
             ", too close to ε_v + ε_e = " + num(v.radius_sum) +
             " to decide whether V_v ∩ E(0) is empty";
    case ContactTest::orientation_range:
      if (ex) {
        if (!std::isfinite(v.amount)) {
          return head + ": no line meets the three disks around " + en + "'s ends and " + vn +
                 " (R_β is empty)";
        }
        return head + ": no line within β_max = " + num(v.threshold) +
               " of the nominal orientation meets the three disks around " + en + "'s ends and " +
               vn + " (the nearest such line deviates by " + num(v.threshold + v.amount) +
               "; R_β is empty)";
      }
      return head + ": R_β of edge " + en + " and vertex " + vn +
             " is too close to empty to decide";
    case ContactTest::free_side:
      if (ex && v.required.lo > v.required.hi) {
        return head + ": " + vn + " is a reflex vertex (interior angle " +
               degrees(v.interior_angle) + ", more than 180° plus its edges' β_max by " +
               num(v.amount) + " rad): it cannot touch the interior of edge " + en +
               " from the free side";
      }
      if (ex) {
        return head + ": the corner at " + vn + " (interior angle " + degrees(v.interior_angle) +
               ") cannot lie on the free side of edge " + en +
               ": that needs the edge turned by β ∈ [" + num(v.required.lo) + ", " +
               num(v.required.hi) + "], " + num(v.amount) + " rad beyond R_β = [" +
               num(v.range_hull.lo) + ", " + num(v.range_hull.hi) + "]";
      }
      return head + ": whether the corner at " + vn + " can lie on the free side of edge " + en +
             " is within the angle bound of its threshold";
    case ContactTest::none:
      break;
  }
  return head + ": the configuration is invalid";
}

}  // namespace gur::fast
