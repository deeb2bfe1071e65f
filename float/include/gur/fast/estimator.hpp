// The on-line estimator of one basic contact, and the objects that combine
// the estimators of several basic contacts into the modified C-edge (34), the
// modified C-arc (8)–(9) and its tangent v_t. Definitions: SPEC §3–§4; the
// building blocks are uncertainty.hpp, beta_max.hpp, contact_vertex.hpp,
// contact_edge.hpp and cspace.hpp, whose bounds every estimate carries.
// docs/estimator.md is the user's guide; gur/fast.hpp includes this header
// with the rest of what a controller needs.
//
// One ContactEstimator per basic contact. observe(c_o) takes one observed
// contact configuration c_o = (x_o, y_o, φ_o) and returns a status:
//
//   ok                   the observation is consistent and has been committed;
//   inconsistent_vertex  V_v ∩ E(0) is certainly empty (12): the contact is
//                        not the assumed one, or the model is violated;
//   inconsistent_beta    R_β would certainly be empty after this observation;
//   invalid_input        a non-finite or out-of-range configuration (or an
//                        estimate outside the range the C-space accepts);
//   uncertain            a float decision (the emptiness of V_v ∩ E(0) or of
//                        R_β) is within its error bound of its threshold, or a
//                        bound of the estimates is not finite: consult the
//                        exact reference (gur::exact).
//
// Transactional: anything but ok — `uncertain` included — leaves the state
// bit for bit unchanged (the object is trivially copyable and observe()
// writes it only on ok). What is accumulated and what is per observation:
//   accumulated over the accepted observations: R_β (20)–(23) and β_e (28);
//   of the latest accepted observation: c_o, V_v ∩ E(0) and the vertex
//   estimate (12)–(16), the estimated edge (29)–(30) (through that vertex
//   estimate, with the accumulated β_e), the estimated contact geometry and
//   the modified C-face at φ_o (31)–(33).
// Before the first accepted observation R_β = [−β_max, β_max] (10), β_e = 0,
// and the estimated geometry is the nominal one.
//
// Precedence of the status: invalid_input, then inconsistent_vertex, then
// inconsistent_beta (certain findings), then uncertain. Note (proof in
// docs/estimator.md): an observation whose V_v ∩ E(0) is not empty admits
// β = 0, so R_β, which always contains 0 after accepted observations, can
// only become empty through an observation whose region is itself empty or
// undecided; inconsistent_beta is therefore rare and only ever follows an
// undecided region.
// (Under a sensing tolerance this holds for type-B and for type-A with equal
// endpoint growths ρ_a = ρ_b; docs/estimator.md "R_β always contains 0".)
//
// Sensing tolerance (SPEC §6, docs/estimator.md "Sensing tolerance"): an
// estimator built with EstimatorOptions{δ} takes each c_o to be within
// δ = (δ_p, δ_φ) of the actual contact configuration. Its per-contact
// constant ρ = δ_p + (|q₀| + ε)·δ_φ is computed once (sensed_radius()):
//   type-B: the contact vertex's disk grows to ε_v + ρ_v, in V_v ∩ E(0) and
//           in R_β alike;
//   type-A: the endpoint disks grow to ε_e + ρ_a and ε_e + ρ_b in R_β, whose
//           per-observation set is dilated by δ_φ before the intersection
//           with [−β_max, β_max] (β_max itself is the manufacturing
//           tolerance's, unchanged); E(0) in V_v ∩ E(0) is the stadium of
//           radius ε_e + max(ρ_a, ρ_b), which contains SPEC §6's hull of the
//           two grown disks (equal to it when ρ_a = ρ_b).
// Every bound then also carries the rounding excess of the grown radii
// (SensedRadii::excess). At δ = 0 no arithmetic on ρ is done at all: every
// result is bit for bit that of an estimator built without options.
//
// Hot path: observe(), evaluate(), the accessors, CEdgeEstimator and
// CArcEstimator are noexcept, allocate nothing (tests/float/test_alloc.cpp
// counts) and are deterministic: the same inputs give a bit-identical state.
// Construction validates the task and may allocate; it reports failures as
// typed errors, never by throwing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "gur/fast/beta_max.hpp"
#include "gur/fast/bounds.hpp"
#include "gur/fast/contact_edge.hpp"
#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/sensing.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/uncertainty.hpp"

namespace gur::fast {

/// The outcome of one observation (see the file comment). The names are a
/// contract (CLI, JSON, the exact twin gur::exact::Status).
enum class EstimatorStatus : std::uint8_t {
  ok,
  inconsistent_vertex,
  inconsistent_beta,
  invalid_input,
  uncertain,
};

/// "ok", "inconsistent_vertex", "inconsistent_beta", "invalid_input", "uncertain".
const char* to_string(EstimatorStatus s) noexcept;

/// Why an estimator could not be built.
enum class EstimatorError : std::uint8_t {
  none,
  invalid_task,          ///< validate(task) reports an error
  contact_out_of_range,  ///< an index of the contact does not exist in the task
  invalid_label,         ///< the label does not parse (parse_label)
  invalid_features,      ///< the contact's features are refused (prepare_contact)
  invalid_sensing,       ///< validate(options.sensing) is not ok
};

/// "none", "invalid_task", "contact_out_of_range", "invalid_label",
/// "invalid_features", "invalid_sensing".
const char* to_string(EstimatorError e) noexcept;

/// How an estimator is built. δ = 0 (the default) is the paper's model.
struct EstimatorOptions {
  SensingTolerance sensing;
};

/// The disks of one contact under the sensing tolerance, fixed at
/// construction (sensed_radius()): each radius ≥ the real ε + ρ of SPEC §6,
/// by at most `excess`. At δ = 0: the task's radii, excess 0, active false.
struct SensedRadii {
  bool active = false;     ///< δ ≠ 0
  double eps_v = 0.0;      ///< the contact vertex's disk (ε_v + ρ_v type-B, ε_v type-A)
  double eps_a = 0.0;      ///< V_a's disk (ε_e type-B, ε_e + ρ_a type-A)
  double eps_b = 0.0;      ///< V_b's disk (ε_e type-B, ε_e + ρ_b type-A)
  double eps_e = 0.0;      ///< the E(0) radius of V_v ∩ E(0): max(eps_a, eps_b)
  double excess = 0.0;     ///< the largest radius − (ε + ρ) of the grown disks
  double delta_phi = 0.0;  ///< the dilation of the type-A R_β (0 for type-B)
};

/// Everything an estimator knows; trivially copyable. same_bits() compares
/// two states bit for bit.
struct EstimatorState {
  /// Accepted observations since construction or reset().
  std::uint32_t observations = 0;
  /// R_β accumulated over the accepted observations (outer ⊇ real ⊇ inner);
  /// [−β_max, β_max] before any. Its hull is the paper's [β_m, β_M].
  BetaRange beta_range;
  /// β_e (28): the midpoint of R_β's outer hull; exactly 0 ± 0 before any
  /// observation.
  Bounded beta_e;

  // --- The latest accepted observation (meaningful when observations > 0).
  /// Its configuration c_o.
  Config c_o;
  /// V_v ∩ E(0) (12) at c_o: the region, its kind, the vertex estimate V_e in
  /// {W} (15) with its bound, the inscribed radius, D, the normal width.
  ContactVertex vertex;
  /// (16), type-B only: V_e expressed in {T} at c_o, with its Euclidean
  /// bound (zero with a +∞ bound for type-A). Its polar form (h, γ) is
  /// computed when asked for (ContactEstimator::vertex_estimate_T()), not on
  /// every observation.
  BoundedPoint vertex_T;
  /// (29)–(30): the line through V_e with normal ψ + β_e, in {W} and {T}.
  EstimatedEdge edge;

  // --- The estimated contact geometry (the nominal one before any observation).
  /// For (31)–(34): type-B: V_e in {T}, B's edge line turned by β_e through
  /// V_e in {W}; type-A: V_e (B's vertex) in {W}, A's edge line turned by β_e
  /// through V_e in {T}. Built with estimated_geometry().
  ContactGeometry geometry;
  /// Its per-component bounds against the same estimates in real arithmetic
  /// from the task's exact coordinates: vertex = the vertex estimate's
  /// bound; normal = the nominal normal's (0 for an axis-aligned edge), the
  /// rotation's (estimated_geometry_error) and β_e's; d = d_e's bound.
  GeometryError geometry_err;
  /// The modified C-face (31)–(33) at φ_o (status invalid_input before any
  /// observation); its d is the paper's d_fe(φ_o).
  CFace face;
  /// cface_residual(face, c_o): the modified C-face passes through c_o, so
  /// |residual.value| ≤ residual.err (SPEC §4; a test checks it).
  Bounded face_residual;
};

/// Whether two states are identical bit for bit: every double compared by
/// its bits (so −0 ≠ +0 and a NaN equals itself), every other field by
/// value; padding is ignored.
bool same_bits(const EstimatorState& a, const EstimatorState& b) noexcept;

/// One observation evaluated without committing it.
struct EstimatorStep {
  EstimatorStatus status = EstimatorStatus::invalid_input;
  /// Why the configuration was refused (ok when it was not).
  InputStatus input = InputStatus::ok;
  /// Whether V_v ∩ E(0) is empty (uncertain when not computed).
  RegionKind region = RegionKind::uncertain;
  /// Whether R_β after this observation is empty (uncertain when not computed).
  RangeKind range = RangeKind::uncertain;
  /// The modified C-face's status (invalid_input when not computed).
  CStatus face = CStatus::invalid_input;
  /// The state this observation leads to: every stage computed up to the
  /// first certain rejection holds this observation's values (the vertex
  /// stage after a valid input; R_β after a non-empty region; the edge,
  /// geometry and C-face after a non-empty R_β), the others hold the current
  /// state's. It is exactly what observe() commits when status == ok.
  EstimatorState state;
};

struct EstimatorCreated;
class ContactEstimator;

namespace detail {

/// The status of an observation from its decisions, in the order of
/// precedence of the file comment: `input` ≠ ok or `face` == invalid_input
/// → invalid_input; `region` empty → inconsistent_vertex; `range` empty →
/// inconsistent_beta; `region` or `range` uncertain, or `face` not ok →
/// uncertain; otherwise ok. (`face` is the status of the modified C-face.)
EstimatorStatus observation_status(InputStatus input, RegionKind region, RangeKind range,
                                   CStatus face) noexcept;

/// The prepared contact (prepare_contact of its features) the estimator
/// observes with: for the cross-check and the tests, which compare
/// observe_contact() at it with the estimator's results.
const PreparedContact& prepared(const ContactEstimator& e) noexcept;

}  // namespace detail

/// The on-line estimator of one basic contact: build it with create() (or
/// from_features()), feed it observe(), read its estimates.
class ContactEstimator {
 public:
  using Status = EstimatorStatus;

  /// The estimator of contact `c` of `task`. The task is validated
  /// (validate(); warnings are accepted); errors: invalid_task,
  /// contact_out_of_range, invalid_features, invalid_sensing (the options
  /// are checked first).
  static EstimatorCreated create(const Task& task, const Contact& c,
                                 const EstimatorOptions& options = {});
  /// The same from a label ("B:A.v0-B0.e5"); invalid_label when it does not parse.
  static EstimatorCreated create(const Task& task, std::string_view label,
                                 const EstimatorOptions& options = {});
  /// From features directly (no task to validate; `c` is only recorded as the
  /// label). Errors: invalid_sensing, invalid_features.
  static EstimatorCreated from_features(const ContactFeatures& f, const Contact& c = {},
                                        const EstimatorOptions& options = {});

  /// Evaluates one observation and commits it when the status is ok; any
  /// other status leaves the state unchanged.
  Status observe(const Config& c_o) noexcept;
  /// The same, also reporting the step (what observe() committed, or would have).
  Status observe(const Config& c_o, EstimatorStep& step) noexcept;
  /// The step observe(c_o) would take, without committing anything.
  EstimatorStep evaluate(const Config& c_o) const noexcept;
  /// Back to the state after construction (no observation).
  void reset() noexcept;

  // --- What the estimator was built from.
  const Contact& contact() const noexcept { return contact_; }
  ContactType type() const noexcept { return features_.type; }
  const ContactFeatures& features() const noexcept { return features_; }
  /// The options it was built with, and the disks they give.
  const EstimatorOptions& options() const noexcept { return options_; }
  const SensedRadii& sensed_radii() const noexcept { return sensed_; }
  /// β_max (10)–(11) of the contact edge (the manufacturing tolerance's:
  /// the sensing tolerance does not change it).
  const BetaMax& beta_max() const noexcept { return beta_max_; }
  /// The nominal geometry and its bounds against the task's exact
  /// coordinates (0 for an axis-aligned edge).
  const ContactGeometry& nominal_geometry() const noexcept { return initial_.geometry; }
  const GeometryError& nominal_geometry_error() const noexcept { return initial_.geometry_err; }

  // --- The state and every estimate with its bound.
  const EstimatorState& state() const noexcept { return state_; }
  std::uint32_t observations() const noexcept { return state_.observations; }
  bool has_estimate() const noexcept { return state_.observations > 0; }
  /// R_β (accumulated) and its hull [β_m, β_M], each end with its bound.
  const BetaRange& beta_range() const noexcept { return state_.beta_range; }
  Bounded beta_m() const noexcept { return state_.beta_range.beta_m(); }
  Bounded beta_M() const noexcept { return state_.beta_range.beta_M(); }
  /// β_e (28).
  Bounded beta_e() const noexcept { return state_.beta_e; }
  /// The latest accepted configuration.
  const Config& last_observation() const noexcept { return state_.c_o; }
  /// V_v ∩ E(0) of the latest observation and its estimate.
  const ContactVertex& vertex() const noexcept { return state_.vertex; }
  const VertexRegion& region() const noexcept { return state_.vertex.region; }
  /// V_e in {W} (15), with its Euclidean bound.
  const BoundedPoint& vertex_estimate() const noexcept { return state_.vertex.estimate; }
  /// V_e in {T} (16), type-B only (+∞ bounds for type-A): the point, and
  /// (h, γ) computed from it on each call (to_frame_T(c_o, V_e) bit for bit).
  PointInT vertex_estimate_T() const noexcept;
  /// The inscribed radius r* of V_v ∩ E(0).
  Bounded vertex_radius() const noexcept { return state_.vertex.radius; }
  /// (29)–(30), in both frames.
  const EstimatedEdge& edge() const noexcept { return state_.edge; }
  /// The estimated edge in the frame the edge lives in ({W} for type-B, {T}
  /// for type-A): its normal ψ + β_e and its distance d_e.
  Bounded edge_psi() const noexcept;
  Bounded edge_d() const noexcept;
  /// The estimated geometry for (31)–(34) and its bounds.
  const ContactGeometry& geometry() const noexcept { return state_.geometry; }
  const GeometryError& geometry_error() const noexcept { return state_.geometry_err; }
  /// The modified C-face at φ_o of the latest observation, and its d_fe(φ_o).
  const CFace& modified_cface() const noexcept { return state_.face; }
  Bounded d_f() const noexcept { return state_.face.d; }
  /// The modified C-face at any φ (the nominal C-face before any observation).
  CFace cface_at(double phi) const noexcept;

 private:
  friend const PreparedContact& detail::prepared(const ContactEstimator& e) noexcept;

  /// The decisions of one observation (EstimatorStep without its state).
  struct StepDecisions {
    EstimatorStatus status = EstimatorStatus::invalid_input;
    InputStatus input = InputStatus::ok;
    RegionKind region = RegionKind::uncertain;
    RangeKind range = RangeKind::uncertain;
    CStatus face = CStatus::invalid_input;
    /// R_β is the committed one (plus one observation): see run().
    bool range_kept = false;
  };
  /// libm results of the last committed observation that the next one can
  /// reuse when its inputs are bit for bit the same (β_e unchanged): the
  /// estimated normal R(β_e)·n₀ (and its rotation error), cos/sin of the
  /// estimated edge's normal angle in the edge's own frame (w_*), and the
  /// modified C-face's ψ_W. Identical results either way; updated only when
  /// an observation is committed.
  struct Memo {
    bool geometry_valid = false;
    double geometry_beta_e = 0.0;
    Vec2 geometry_normal;
    double geometry_normal_err = 0.0;  ///< estimated_geometry_error(geometry_beta_e).normal
    bool w_valid = false;
    double w_psi = 0.0, w_c = 1.0, w_s = 0.0;
    bool face_valid = false;
    Vec2 face_normal;
    double face_psi = 0.0;
  };

  /// Used by the factories (from_features()).
  ContactEstimator(const Contact& c, const ContactFeatures& f, const PreparedContact& p,
                   const EstimatorOptions& options) noexcept;
  /// The stages of one observation, into n (see estimator.cpp); memo: on
  /// entry the committed memo, on return the one this observation leaves.
  void run(const Config& c, EstimatorState& n, bool n_is_state, StepDecisions& s,
           Memo& memo) const noexcept;
  /// R(β)·n₀ as estimated_geometry() computes it (memo: the committed one);
  /// memo.geometry_normal_err then holds estimated_geometry_error(β).normal.
  Vec2 estimated_normal(double beta, Memo& memo) const noexcept;
  /// Whether both pairs of o certainly admit all of the committed R_β.
  /// eps_a, eps_b: the radii of V_a's and V_b's disks.
  bool pairs_keep_range(const ObservedContact& o, const Rotation& rot, double eps_a, double eps_b,
                        Memo& memo) const noexcept;

  Contact contact_;
  ContactFeatures features_;
  PreparedContact prepared_;
  BetaMax beta_max_;
  EstimatorOptions options_;
  SensedRadii sensed_;
  EstimatorState initial_;
  EstimatorState state_;
  Memo memo_;
};

inline const PreparedContact& detail::prepared(const ContactEstimator& e) noexcept {
  return e.prepared_;
}

/// The result of a factory: an estimator, or a typed error with a message
/// that names what is wrong.
struct EstimatorCreated {
  std::optional<ContactEstimator> estimator;
  EstimatorError error = EstimatorError::none;
  std::string message;
  explicit operator bool() const noexcept { return estimator.has_value(); }
};

// ---------------------------------------------------------------------------
// Combining estimators: the modified C-edge, C-arc and v_t
// ---------------------------------------------------------------------------

/// The modified C-edge (34) of two basic contacts from their estimators'
/// current estimated geometries (nominal for an estimator without
/// observations). Holds references: the estimators must outlive it, and
/// every call reads their current state.
class CEdgeEstimator {
 public:
  CEdgeEstimator(const ContactEstimator& i, const ContactEstimator& j) noexcept : i_(&i), j_(&j) {}
  /// cedge(g_i, g_j, φ, e_i, e_j): the modified C-edge at φ with its bounds.
  CEdge at(double phi) const noexcept;
  const ContactEstimator& first() const noexcept { return *i_; }
  const ContactEstimator& second() const noexcept { return *j_; }

 private:
  const ContactEstimator* i_;
  const ContactEstimator* j_;
};

/// The modified C-arc (8)–(9) over the C-item of `face` between its C-edges
/// with `first` (e₁) and `second` (e₂), from n_i to n_g, and its tangent v_t:
/// the C-item is built from the three estimators' current estimated
/// geometries, n_i and n_g (nominal configurations) are projected onto it
/// (carc with face tolerance +∞, docs/float-cspace.md). The arc is computed
/// by update() — call it after the estimators observe — and tangent() uses
/// the arc of the last update(). Holds references.
class CArcEstimator {
 public:
  /// length: the L of v_t's normalization (characteristic_length(task.moving)).
  CArcEstimator(const ContactEstimator& face, const ContactEstimator& first,
                const ContactEstimator& second, const Config& n_i, const Config& n_g,
                double length) noexcept;
  /// The modified C-item from the estimators' current geometries.
  CItem item() const noexcept;
  /// Recomputes the arc from the current estimates; returns its status.
  CStatus update() noexcept;
  /// The arc of the last update() (status invalid_input before any).
  const CArcResult& arc() const noexcept { return arc_; }
  /// v_t at `current` on the arc of the last update() (carc_tangent); its
  /// status is the arc's when the arc is not ok.
  Tangent tangent(const Config& current) const noexcept;
  /// The modified C-edge of `face` and `second` at φ (the arc's goal C-edge).
  CEdge goal_cedge(double phi) const noexcept;
  double length() const noexcept { return length_; }

 private:
  const ContactEstimator* face_;
  const ContactEstimator* first_;
  const ContactEstimator* second_;
  Config n_i_;
  Config n_g_;
  double length_;
  CArcResult arc_;
};

}  // namespace gur::fast
