// The on-line estimator of one basic contact, and the objects combining
// estimators into the modified C-edge, C-arc and v_t (estimator.hpp).
//
// The estimator composes the bounded building blocks of uncertainty.hpp,
// contact_vertex.hpp, contact_edge.hpp and cspace.hpp; it adds no formula of
// its own except the bound of the estimated geometry's normal (below).
#include "gur/fast/estimator.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <new>
#include <string>
#include <type_traits>
#include <vector>

#include "contact_edge_internal.hpp"
#include "cspace_internal.hpp"
#include "gur/fast/midrad.hpp"
#include "gur/fast/validate.hpp"
#include "sensing_internal.hpp"
#include "uncertainty_detail.hpp"
#include "uncertainty_internal.hpp"

namespace gur::fast {

static_assert(std::is_trivially_copyable_v<EstimatorState>);
static_assert(std::is_trivially_copyable_v<ContactEstimator>,
              "the estimator holds no heap memory and is copied by value");

const char* to_string(EstimatorStatus s) noexcept {
  switch (s) {
    case EstimatorStatus::ok:
      return "ok";
    case EstimatorStatus::inconsistent_vertex:
      return "inconsistent_vertex";
    case EstimatorStatus::inconsistent_beta:
      return "inconsistent_beta";
    case EstimatorStatus::invalid_input:
      return "invalid_input";
    case EstimatorStatus::uncertain:
      return "uncertain";
  }
  return "unknown";
}

const char* to_string(EstimatorError e) noexcept {
  switch (e) {
    case EstimatorError::none:
      return "none";
    case EstimatorError::invalid_task:
      return "invalid_task";
    case EstimatorError::contact_out_of_range:
      return "contact_out_of_range";
    case EstimatorError::invalid_label:
      return "invalid_label";
    case EstimatorError::invalid_features:
      return "invalid_features";
    case EstimatorError::invalid_sensing:
      return "invalid_sensing";
  }
  return "unknown";
}

EstimatorStatus detail::observation_status(InputStatus input, RegionKind region, RangeKind range,
                                           CStatus face) noexcept {
  if (input != InputStatus::ok || face == CStatus::invalid_input) {
    return EstimatorStatus::invalid_input;
  }
  if (region == RegionKind::empty) return EstimatorStatus::inconsistent_vertex;
  if (range == RangeKind::empty) return EstimatorStatus::inconsistent_beta;
  if (region == RegionKind::uncertain || range == RangeKind::uncertain || face != CStatus::ok) {
    return EstimatorStatus::uncertain;
  }
  return EstimatorStatus::ok;
}

namespace {

constexpr double kSqrt2Up = 1.4142135623730952;  // √2 rounded up

// The nominal normal and distance against the exact line through the
// task's vertices a, b. An axis-aligned edge whose computed normal is the
// exact axis vector (perp_cw of (0, ±1) or (±1, 0)) has an exact normal, and
// its d = a·n is then one exact product (the other product is ±0): both
// errors are 0, which keeps the certain parallelism of axis-aligned C-faces
// (cspace.hpp). Otherwise contact_geometry_error(): 9u per normal component,
// 11u·|a|₁ for d (derivation in float/src/cface.cpp).
GeometryError nominal_error(const ContactFeatures& f) noexcept {
  const Vec2 a = f.edge.a;
  const Vec2 b = f.edge.b;
  const Vec2 n = f.edge.normal;
  bool exact = false;
  double d_exact = 0.0;
  if (a.x == b.x && a.y != b.y) {
    // direction (0, ±1), outward normal perp_cw = (±1, 0).
    const double nx = b.y > a.y ? 1.0 : -1.0;
    exact = n.x == nx && n.y == 0.0;
    d_exact = nx * a.x;
  } else if (a.y == b.y && a.x != b.x) {
    // direction (±1, 0), outward normal perp_cw = (0, ∓1).
    const double ny = b.x > a.x ? -1.0 : 1.0;
    exact = n.y == ny && n.x == 0.0;
    d_exact = ny * a.y;
  }
  if (exact && f.edge.d == d_exact) return {0.0, 0.0, 0.0};
  return contact_geometry_error(f);
}

// Per-observation members before any observation: zero values, +∞ bounds.
ContactVertex unobserved_vertex() noexcept {
  ContactVertex v;
  v.kind = RegionKind::uncertain;
  v.estimate_case = EstimateCase::uncertain;
  v.region.vertex_err = v.region.edge_err = kInfinity;
  v.distance.err = v.offset.err = v.estimate.err = v.radius.err = v.normal_width.err = kInfinity;
  return v;
}

BoundedPoint unobserved_point_in_T() noexcept { return {Vec2{}, kInfinity}; }

EstimatedEdge unobserved_edge() noexcept {
  EstimatedEdge e;
  e.psi_W.err = e.d_W.err = e.psi_T.err = e.d_T.err = kInfinity;
  return e;
}

bool finite(const GeometryError& e) noexcept {
  return std::isfinite(e.vertex) && std::isfinite(e.normal) && std::isfinite(e.d);
}

bool finite(const ContactGeometry& g) noexcept {
  return std::isfinite(g.vertex.x) && std::isfinite(g.vertex.y) && std::isfinite(g.edge_normal.x) &&
         std::isfinite(g.edge_normal.y) && std::isfinite(g.edge_d);
}

std::string count_of(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Which index of c is out of range, in words.
std::string out_of_range_message(const Task& task, const Contact& c) {
  const std::string l = label(c);
  if (c.object >= task.statics.size()) {
    return "contact " + l + ": static object " + std::to_string(c.object) +
           " does not exist (the task has " +
           count_of(task.statics.size(), "static object", "static objects") + ")";
  }
  const std::size_t na = task.moving.size();
  const std::size_t nb = task.statics[c.object].size();
  if (c.type == ContactType::B) {
    if (c.vertex >= na) {
      return "contact " + l + ": vertex " + std::to_string(c.vertex) +
             " of the moving object does not exist (it has " + count_of(na, "vertex", "vertices") +
             ")";
    }
    return "contact " + l + ": edge " + std::to_string(c.edge) + " of static object " +
           std::to_string(c.object) + " does not exist (it has " + count_of(nb, "edge", "edges") +
           ")";
  }
  if (c.edge >= na) {
    return "contact " + l + ": edge " + std::to_string(c.edge) +
           " of the moving object does not exist (it has " + count_of(na, "edge", "edges") + ")";
  }
  return "contact " + l + ": vertex " + std::to_string(c.vertex) + " of static object " +
         std::to_string(c.object) + " does not exist (it has " +
         count_of(nb, "vertex", "vertices") + ")";
}

}  // namespace

namespace {

// The invalid_sensing error, or none.
bool refuse_sensing(const EstimatorOptions& options, EstimatorCreated& out) {
  const SensingStatus st = validate(options.sensing);
  if (st == SensingStatus::ok) return false;
  out.error = EstimatorError::invalid_sensing;
  out.message = std::string("sensing tolerance refused (") + to_string(st) +
                "): delta_p and delta_phi must be finite, at least 0, delta_phi below pi/2";
  return true;
}

}  // namespace

EstimatorCreated ContactEstimator::create(const Task& task, const Contact& c,
                                          const EstimatorOptions& options) {
  EstimatorCreated out;
  if (refuse_sensing(options, out)) return out;
  const std::vector<Diagnostic> ds = validate(task);
  for (const Diagnostic& d : ds) {
    if (d.severity == Severity::error) {
      out.error = EstimatorError::invalid_task;
      out.message = "invalid task: " + to_string(d);
      return out;
    }
  }
  if (c.type != ContactType::A && c.type != ContactType::B) {
    out.error = EstimatorError::contact_out_of_range;
    out.message = "contact: the type is neither A nor B";
    return out;
  }
  if (!in_range(task, c)) {
    out.error = EstimatorError::contact_out_of_range;
    out.message = out_of_range_message(task, c);
    return out;
  }
  return from_features(contact_features(task, c), c, options);
}

EstimatorCreated ContactEstimator::create(const Task& task, std::string_view text,
                                          const EstimatorOptions& options) {
  const std::optional<Contact> c = parse_label(text);
  if (!c) {
    EstimatorCreated out;
    out.error = EstimatorError::invalid_label;
    out.message = "contact label \"" + std::string(text) +
                  "\" does not parse (expected \"B:A.v<i>-B<k>.e<j>\" or \"A:A.e<i>-B<k>.v<j>\")";
    return out;
  }
  return create(task, *c, options);
}

EstimatorCreated ContactEstimator::from_features(const ContactFeatures& f, const Contact& c,
                                                 const EstimatorOptions& options) {
  EstimatorCreated out;
  if (refuse_sensing(options, out)) return out;
  const PreparedContact p = prepare_contact(f);
  if (p.input != InputStatus::ok) {
    out.error = EstimatorError::invalid_features;
    out.message = "contact " + label(c) + ": its features are refused (" + to_string(p.input) + ")";
    return out;
  }
  out.estimator = ContactEstimator(c, f, p, options);
  return out;
}

ContactEstimator::ContactEstimator(const Contact& c, const ContactFeatures& f,
                                   const PreparedContact& p,
                                   const EstimatorOptions& options) noexcept
    : contact_(c), features_(f), prepared_(p), options_(options) {
  sensed_ = detail::sensed_radii_of(p, options.sensing);
  beta_max_ = gur::fast::beta_max(p.l0.value, p.eps_e, p.eps_te, p.l0.err);
  initial_.observations = 0;
  initial_.beta_range = BetaRange::initial(beta_max_);
  initial_.beta_e = {0.0, 0.0};
  initial_.c_o = Config{};
  initial_.vertex = unobserved_vertex();
  initial_.vertex_T = unobserved_point_in_T();
  initial_.edge = unobserved_edge();
  initial_.geometry = contact_geometry(f);
  initial_.geometry_err = nominal_error(f);
  initial_.face = CFace{};
  initial_.face_residual = {0.0, kInfinity};
  state_ = initial_;
}

// The estimated geometry's bounds (GeometryError, per component):
//   vertex: the estimate's Euclidean bound (≥ each component's error);
//   normal: n_e = R(β_e)·n₀ computed with estimated_geometry(). Against the
//     real R(β)·n with n the exact unit normal and β the real β_e:
//       |fl(R(β_e)n₀) − R(β_e)n₀|  ≤ estimated_geometry_error(β_e) per component,
//       |R(β_e)(n₀ − n)|           ≤ |n₀ − n| ≤ √2·e₀ per component (e₀ the
//                                    nominal normal's per-component bound),
//       |R(β_e)n − R(β)n|          ≤ |β_e − β| ≤ β_e.err per component;
//     summed and rounded up with mr::up (three additions, covered);
//   d: the bound of d_e from estimated_edge() (it already carries β_e's and
//     the vertex estimate's errors).
// One observation, stage by stage, into n: every stage reached overwrites
// its fields of n, the others are left as they are (evaluate() passes the
// current state, so that they hold it; observe() passes a fresh state,
// which it commits only on ok, when every field has been written). The
// rotation of φ_o is computed once and shared by the placement, V_e in {T}
// and the modified C-face, and V_e in {T} once for (16) and (30): each
// building block gives bit for bit what its public function gives.
void ContactEstimator::run(const Config& c, EstimatorState& n, bool n_is_state, StepDecisions& s,
                           Memo& memo) const noexcept {
  s = StepDecisions{};
  const Rotation rot = std::isfinite(c.phi) ? Rotation::of(c.phi) : Rotation{};
  ObservedContact o = detail::observe_contact(prepared_, c, rot);
  s.input = o.input;
  if (o.input != InputStatus::ok) {
    s.status = EstimatorStatus::invalid_input;
    return;
  }
  // SPEC §6: the grown disk of A's features (docs/estimator.md, "Sensing
  // tolerance"). The rounding excess of a grown radius enters as a
  // placement error of its disk: it covers every distance-based quantity
  // (D, s, the pair bounds, the centre), and radius-based ones get it below.
  const bool sensed = sensed_.active;
  if (sensed) detail::grow(o, sensed_);

  // The contact vertex (12)–(16).
  n.c_o = c;
  if (sensed) {
    detail::sensed_vertex(o, sensed_, n.vertex);
  } else {
    detail::contact_vertex_observed(o, n.vertex);
  }
  s.region = n.vertex.kind;
  if (s.region == RegionKind::empty) {
    s.status = EstimatorStatus::inconsistent_vertex;
    return;
  }

  // The contact edge (17)–(28): the full update, unless both pairs of this
  // observation certainly leave the committed R_β as it is.
  // When kept, R_β is the committed one with one more observation: n holds
  // it only when it came as a copy of the state (n_is_state); otherwise
  // s.range_kept tells the caller to commit it so.
  const double eps_a = sensed ? sensed_.eps_a : o.eps_e;
  const double eps_b = sensed ? sensed_.eps_b : o.eps_e;
  if (pairs_keep_range(o, rot, eps_a, eps_b, memo)) {
    s.range_kept = true;
    if (n_is_state) n.beta_range.observations = state_.beta_range.observations + 1;
    s.range = state_.beta_range.kind();
    n.beta_e = detail::beta_e_observed(state_.beta_range);
  } else if (!sensed) {
    s.range = detail::update_into(state_.beta_range, edge_observation(o), n.beta_range);
    n.beta_e = detail::beta_e_observed(n.beta_range);
  } else {
    const EdgeObservation eo = edge_observation(o, eps_a, eps_b, sensed_.excess);
    s.range = sensed_.delta_phi > 0.0 ? detail::update_into_dilated(state_.beta_range, eo,
                                                                    sensed_.delta_phi, n.beta_range)
                                      : detail::update_into(state_.beta_range, eo, n.beta_range);
    n.beta_e = detail::beta_e_observed(n.beta_range);
  }
  if (s.range == RangeKind::empty) {
    s.status = EstimatorStatus::inconsistent_beta;
    return;
  }
  n.observations = state_.observations + 1;

  // (16) for type-B, and the estimated edge (29)–(30). V_e in {T} is the
  // point of vertex_estimate_in_T(n.vertex, c): to_frame_T(c, V_e).p when
  // the vertex stage accepted its input, else refused (zero, +∞ bound). Its
  // polar form (h, γ: a hypot, an atan2 and their bounds, ≈ 10 % of a
  // type-B observation) is only read through vertex_estimate_T(), which
  // computes it from the point: polar_form() gives the same bits.
  const bool type_b = prepared_.type == ContactType::B;
  BoundedPoint vt;
  if (type_b && n.vertex.input == InputStatus::ok) {
    n.vertex_T = detail::to_frame_T_point(c, rot, n.vertex.estimate);
    vt = n.vertex_T;
  } else {
    n.vertex_T = unobserved_point_in_T();
    vt = detail::to_frame_T_point(c, rot, n.vertex.estimate);
  }
  // The edge's own frame ({W} for type-B, {T} for type-A) has a constant ψ
  // (its cos/sin remembered while β_e is unchanged); the other frame's
  // distance comes from the rotation of φ_o.
  detail::AngleTrig trig{memo.w_valid, memo.w_psi, memo.w_c, memo.w_s};
  detail::estimated_edge(o, n.beta_e, n.vertex.estimate, vt, rot, trig, n.edge);
  memo.w_valid = trig.valid;
  memo.w_psi = trig.psi;
  memo.w_c = trig.c;
  memo.w_s = trig.s;

  // The estimated geometry and the modified C-face (31)–(33).
  const Vec2 gv = type_b ? n.vertex_T.p : n.vertex.estimate.p;
  const double gv_err = type_b ? n.vertex_T.err : n.vertex.estimate.err;
  const Bounded gd = type_b ? n.edge.d_W : n.edge.d_T;
  // estimated_geometry(initial_.geometry, gv, β_e, d), whose normal
  // depends on β_e alone (estimated_normal()).
  n.geometry = {initial_.geometry.type, gv, estimated_normal(n.beta_e.value, memo), gd.value};
  n.geometry_err = {
      gv_err,
      mr::up(kSqrt2Up * initial_.geometry_err.normal + memo.geometry_normal_err + n.beta_e.err),
      gd.err};
  // is_valid() implies finite(): a geometry it refuses is either not
  // finite (no bound holds: uncertain) or finite but beyond the magnitudes
  // the C-space accepts (2⁵⁰⁰: out of range).
  const bool inputs_finite = n.edge.input == InputStatus::ok && finite(n.geometry_err);
  if (!inputs_finite || !is_valid(n.geometry)) {
    n.face = CFace{};
    n.face_residual = {0.0, kInfinity};
    if (!inputs_finite || !finite(n.geometry)) {
      n.face.status = CStatus::uncertain;
    } else {
      s.input = InputStatus::out_of_range;
    }
  } else {
    detail::NormalAngle face{memo.face_valid, memo.face_normal, memo.face_psi};
    n.face = detail::cface_of_valid(n.geometry, c.phi, detail::face_rotation(rot, c.phi),
                                    n.geometry_err, face);
    memo.face_valid = face.valid;
    memo.face_normal = face.normal;
    memo.face_psi = face.psi;
    n.face_residual = cface_residual(n.face, c);
  }
  s.face = n.face.status;
  s.status = detail::observation_status(s.input, s.region, s.range, s.face);
}

// estimated_geometry(initial_.geometry, ·, β, ·).edge_normal = R(β)·n₀, the
// committed one when β is bit for bit the committed β (identical values).
Vec2 ContactEstimator::estimated_normal(double beta, Memo& memo) const noexcept {
  if (!memo.geometry_valid ||
      std::bit_cast<std::uint64_t>(memo.geometry_beta_e) != std::bit_cast<std::uint64_t>(beta)) {
    memo.geometry_valid = true;
    memo.geometry_beta_e = beta;
    memo.geometry_normal = estimated_geometry(initial_.geometry, Vec2{}, beta, 0.0).edge_normal;
    memo.geometry_normal_err = estimated_geometry_error(beta).normal;
  }
  return memo.geometry_normal;
}

// Whether both pairs (V_a, V) and (V_b, V) of observation o certainly admit
// every β of the committed outer hull [lo, hi] ⊇ R_β. Then intersecting
// with them changes nothing: update() would return the outer set bit for
// bit (its outer copies contain the real constraint, hence [lo, hi], and
// the copies covering the connected [lo, hi] merge into one that holds every
// interval of the set), and the inner set, a subset of [lo, hi], stays a
// subset of the real R_β, so it is kept whole (update() would round it
// inward: keeping it is the tighter, still sound, inner enclosure).
//
// The test (docs/estimator.md, "Skipping pairs that cannot cut R_β"). A line
// of direction d(β) = R(β)·ê (ê the real unit edge direction in {W}) meets
// D(end, ε_e) and D(V, ε_v) iff |g(β)| ≤ S, g(β) = d(β) × r, r = V − end,
// S = ε_e + ε_v; g is |r|-Lipschitz in β (|g'(β)| = |R(β)Jê × r| ≤ |r|). With
// β_m the midpoint of [lo, hi] and ρ_β ≥ max(hi − β_m, β_m − lo), every β
// of [lo, hi] is admitted when |g(β_m)| + |r|·ρ_β ≤ S. Computed:
//   d̃ = perp_ccw(ñ) (type-B) or fl(R(φ_o)·perp_ccw(ñ)) (type-A), ñ the
//       estimated normal R(β_m)·n₀ in the edge's own frame, whose error
//       against R(β_m)·n (n the exact unit normal) is at most E_n =
//       √2·(e_rot + e₀) in norm (e_rot = estimated_geometry_error(β_m), e₀
//       the nominal normal's per-component bound); the placement rotation
//       adds √2·7u·(1 + 2⁻⁴⁰) (the type-A C-face normal's kNormalA
//       derivation), so |d̃ − d(β_m)| ≤ E_d;
//   r̃ = fl(V − end), |r̃ − r| ≤ ρ = vertex_err + edge_err + u·|r̃|;
//   g̃ = fl(d̃ × r̃), |g̃ − d̃ × r̃| ≤ γ₂|d̃||r̃|, |d̃| ≤ 1 + E_d;
//   |g̃ − g(β_m)| ≤ E_d·|r̃| + γ₂(1 + E_d)|r̃| + ρ    (|d(β_m)| = 1),
//   |r| ≤ |r̃| + ρ, and S ≥ S̃(1 − u) for S̃ = fl(ε_e + ε_v).
// The left side is at most nine roundings of non-negative terms, covered by
// mr::up (kUpCoversRoundings), plus kEta for any underflow; |r̃| is taken as
// the computed norm times (1 + 4u).
// A NaN anywhere fails the comparison: no skip.
bool ContactEstimator::pairs_keep_range(const ObservedContact& o, const Rotation& rot, double eps_a,
                                        double eps_b, Memo& memo) const noexcept {
  const BetaSet& outer = state_.beta_range.outer;
  if (outer.empty()) return false;
  const double lo = outer.lo();
  const double hi = outer.hi();
  const double beta_m = 0.5 * (lo + hi);
  const double rad = unc::next_up(std::max(hi - beta_m, beta_m - lo));
  const Vec2 nm = estimated_normal(beta_m, memo);
  constexpr double u = kUnitRoundoff;
  constexpr double kSqrt2 = 1.4142135623730952;
  double e_d = mr::up(kSqrt2 * (memo.geometry_normal_err + initial_.geometry_err.normal));
  Vec2 d = perp_ccw(nm);
  if (o.type == ContactType::A) {
    d = rot.apply(d);
    e_d = mr::up(e_d + kSqrt2 * cspace_bounds::kNormalA * cspace_bounds::kNormMax);
  }
  constexpr double kG2 = 2.0 * u / (1.0 - 2.0 * u);
  auto admits = [&](Vec2 end, double eps_end) noexcept {
    const double s_low = (eps_end + o.eps_v) * (1.0 - 2.0 * u);
    const Vec2 r = o.v - end;
    const double nr = unc::hyp(r.x, r.y) * (1.0 + kLibmRelative);
    const double rho = o.vertex_err + o.edge_err + u * nr;
    const double g = std::fabs(cross(d, r));
    const double lhs =
        mr::up(g + (e_d + kG2 * (1.0 + e_d)) * nr + rho + (nr + rho) * rad) + mr::kEta;
    return lhs <= s_low;
  };
  return admits(o.a, eps_a) && admits(o.b, eps_b);
}

EstimatorStep ContactEstimator::evaluate(const Config& c) const noexcept {
  EstimatorStep s;
  s.state = state_;
  StepDecisions d;
  Memo memo = memo_;
  run(c, s.state, true, d, memo);
  s.status = d.status;
  s.input = d.input;
  s.region = d.region;
  s.range = d.range;
  s.face = d.face;
  return s;
}

ContactEstimator::Status ContactEstimator::observe(const Config& c_o) noexcept {
  // The candidate state lives on the stack: a rejected observation must
  // leave every byte of the estimator unchanged. It is left uninitialized
  // (zeroing its ~900 bytes would cost about a tenth of the call):
  // EstimatorState is an implicit-lifetime aggregate, so the byte array
  // implicitly creates one (C++20 [intro.object]), and run() writes every
  // field it or the commit below reads before reading it (on ok every field
  // but a kept R_β, which the commit takes from state_).
  alignas(EstimatorState) unsigned char storage[sizeof(EstimatorState)];
  EstimatorState& n = *std::launder(reinterpret_cast<EstimatorState*>(storage));
  StepDecisions d;
  Memo memo = memo_;
  run(c_o, n, false, d, memo);
  if (d.status == EstimatorStatus::ok) {
    // Every field of EstimatorState (keep in step with estimator.hpp; the
    // tests compare observe() with evaluate() bit for bit).
    state_.observations = n.observations;
    if (d.range_kept) {
      ++state_.beta_range.observations;
    } else {
      state_.beta_range = n.beta_range;
    }
    state_.beta_e = n.beta_e;
    state_.c_o = n.c_o;
    state_.vertex = n.vertex;
    state_.vertex_T = n.vertex_T;
    state_.edge = n.edge;
    state_.geometry = n.geometry;
    state_.geometry_err = n.geometry_err;
    state_.face = n.face;
    state_.face_residual = n.face_residual;
    memo_ = memo;
  }
  return d.status;
}

ContactEstimator::Status ContactEstimator::observe(const Config& c_o,
                                                   EstimatorStep& step) noexcept {
  StepDecisions d;
  Memo memo = memo_;
  step.state = state_;
  run(c_o, step.state, true, d, memo);
  step.status = d.status;
  step.input = d.input;
  step.region = d.region;
  step.range = d.range;
  step.face = d.face;
  if (d.status == EstimatorStatus::ok) {
    state_ = step.state;
    memo_ = memo;
  }
  return d.status;
}

void ContactEstimator::reset() noexcept {
  state_ = initial_;
  memo_ = Memo{};
}

PointInT ContactEstimator::vertex_estimate_T() const noexcept {
  return detail::polar_form(state_.vertex_T);
}

Bounded ContactEstimator::edge_psi() const noexcept {
  return type() == ContactType::B ? state_.edge.psi_W : state_.edge.psi_T;
}

Bounded ContactEstimator::edge_d() const noexcept {
  return type() == ContactType::B ? state_.edge.d_W : state_.edge.d_T;
}

CFace ContactEstimator::cface_at(double phi) const noexcept {
  return cface(state_.geometry, phi, state_.geometry_err);
}

// ---------------------------------------------------------------------------
// Bitwise comparison of states.
// ---------------------------------------------------------------------------
namespace {

bool eq(double a, double b) noexcept {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool eq(const Vec2& a, const Vec2& b) noexcept { return eq(a.x, b.x) && eq(a.y, b.y); }
bool eq(const Bounded& a, const Bounded& b) noexcept {
  return eq(a.value, b.value) && eq(a.err, b.err);
}
bool eq(const BoundedPoint& a, const BoundedPoint& b) noexcept {
  return eq(a.p, b.p) && eq(a.err, b.err);
}
bool eq(const Config& a, const Config& b) noexcept {
  return eq(a.x, b.x) && eq(a.y, b.y) && eq(a.phi, b.phi);
}
bool eq(const BetaSet& a, const BetaSet& b) noexcept {
  if (a.n != b.n) return false;
  for (std::size_t k = 0; k < kBetaCapacity; ++k) {
    if (!eq(a.iv[k].lo, b.iv[k].lo) || !eq(a.iv[k].hi, b.iv[k].hi)) return false;
  }
  return true;
}
bool eq(const BetaRange& a, const BetaRange& b) noexcept {
  return eq(a.outer, b.outer) && eq(a.inner, b.inner) && a.observations == b.observations;
}
bool eq(const VertexRegion& a, const VertexRegion& b) noexcept {
  return eq(a.vertex, b.vertex) && eq(a.vertex_err, b.vertex_err) && eq(a.eps_v, b.eps_v) &&
         eq(a.a, b.a) && eq(a.b, b.b) && eq(a.edge_err, b.edge_err) && eq(a.eps_e, b.eps_e);
}
// Every field of ContactVertex, PointInT, EstimatedEdge, ContactGeometry,
// GeometryError and CFace (keep in step with their headers).
bool eq(const ContactVertex& a, const ContactVertex& b) noexcept {
  return a.input == b.input && a.kind == b.kind && eq(a.region, b.region) &&
         eq(a.distance, b.distance) && eq(a.offset, b.offset) &&
         a.estimate_case == b.estimate_case && eq(a.estimate, b.estimate) &&
         eq(a.radius, b.radius) && eq(a.normal_width, b.normal_width);
}
bool eq(const EstimatedEdge& a, const EstimatedEdge& b) noexcept {
  return a.input == b.input && eq(a.psi_W, b.psi_W) && eq(a.d_W, b.d_W) && eq(a.psi_T, b.psi_T) &&
         eq(a.d_T, b.d_T);
}
bool eq(const ContactGeometry& a, const ContactGeometry& b) noexcept {
  return a.type == b.type && eq(a.vertex, b.vertex) && eq(a.edge_normal, b.edge_normal) &&
         eq(a.edge_d, b.edge_d);
}
bool eq(const GeometryError& a, const GeometryError& b) noexcept {
  return eq(a.vertex, b.vertex) && eq(a.normal, b.normal) && eq(a.d, b.d);
}
bool eq(const CFace& a, const CFace& b) noexcept {
  return a.status == b.status && a.type == b.type && eq(a.phi, b.phi) && eq(a.normal, b.normal) &&
         eq(a.normal_err, b.normal_err) && eq(a.psi, b.psi) && eq(a.d, b.d) &&
         eq(a.dpsi_dphi, b.dpsi_dphi) && eq(a.dd_dphi, b.dd_dphi);
}

}  // namespace

bool same_bits(const EstimatorState& a, const EstimatorState& b) noexcept {
  return a.observations == b.observations && eq(a.beta_range, b.beta_range) &&
         eq(a.beta_e, b.beta_e) && eq(a.c_o, b.c_o) && eq(a.vertex, b.vertex) &&
         eq(a.vertex_T, b.vertex_T) && eq(a.edge, b.edge) && eq(a.geometry, b.geometry) &&
         eq(a.geometry_err, b.geometry_err) && eq(a.face, b.face) &&
         eq(a.face_residual, b.face_residual);
}

// ---------------------------------------------------------------------------
// The modified C-edge, C-arc and v_t.
// ---------------------------------------------------------------------------

CEdge CEdgeEstimator::at(double phi) const noexcept {
  return cedge(i_->geometry(), j_->geometry(), phi, i_->geometry_error(), j_->geometry_error());
}

CArcEstimator::CArcEstimator(const ContactEstimator& face, const ContactEstimator& first,
                             const ContactEstimator& second, const Config& n_i, const Config& n_g,
                             double length) noexcept
    : face_(&face), first_(&first), second_(&second), n_i_(n_i), n_g_(n_g), length_(length) {}

CItem CArcEstimator::item() const noexcept {
  return {face_->geometry(),       first_->geometry(),       second_->geometry(),
          face_->geometry_error(), first_->geometry_error(), second_->geometry_error()};
}

CStatus CArcEstimator::update() noexcept {
  arc_ = carc(item(), n_i_, n_g_, kInfinity);
  return arc_.status;
}

Tangent CArcEstimator::tangent(const Config& current) const noexcept {
  if (arc_.status != CStatus::ok) {
    Tangent t;
    t.status = arc_.status;
    t.err_xy = t.err_phi = kInfinity;
    t.length = length_;
    return t;
  }
  return carc_tangent(arc_.arc, current, length_);
}

CEdge CArcEstimator::goal_cedge(double phi) const noexcept {
  return cedge(face_->geometry(), second_->geometry(), phi, face_->geometry_error(),
               second_->geometry_error());
}

}  // namespace gur::fast
