// The exact estimator (estimator.hpp), with the exact check (at φ_t, in
// Q(√k)) that the modified C-face of an observed contact passes through the
// observed position.
#include "gur/exact/estimator.hpp"

#include <optional>
#include <stdexcept>
#include <string>

#include "contact_edge_internal.hpp"
#include "contact_vertex_internal.hpp"
#include "numeric.hpp"
#include "uncertainty_internal.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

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
  }
  return "unknown";
}

namespace detail {
namespace {

// ---------------------------------------------------------------------------
// The exact check
// ---------------------------------------------------------------------------

// The modified C-face at φ_t through the estimates, evaluated at (x_o, y_o).
// Its residual is linear in the estimated edge normal n_e:
//   type-B: n_e·c − (n_e·V_e − n_e·R(φ_t)p_T),  p_T = R(φ_t)ᵀ(V_e − c)
//           = n_e·W,  W = c − V_e + R(φ_t)p_T;
//   type-A: n_W·c − (n_W·V_W + d_T),  n_W = −R(φ_t)n_e, d_T = n_e·V_T,
//           V_W = c + R(φ_t)V_T
//           = n_e·W,  W = R(φ_t)ᵀ(V_W − c) − V_T,
// where p_T (resp. V_W) is the estimate expressed in the other frame by the
// same code that produces the step's enclosures. W = 0 exactly (in Q(√k)²)
// proves the residual zero for every normal, the estimated one included.
bool passes_through(const Obs& o, const QS2& centre_own) {
  const QS cx = qs(o.c.x), cy = qs(o.c.y);
  const Rot& r = o.rot;
  if (o.type == fast::ContactType::B) {
    const QS2 pt = own_to_T(o, centre_own);
    const QS wx = cx - centre_own.x + (r.c * pt.x - r.s * pt.y);
    const QS wy = cy - centre_own.y + (r.s * pt.x + r.c * pt.y);
    return sign(wx) == 0 && sign(wy) == 0;
  }
  const QS2 vw = own_to_W(o, centre_own);
  const QS dx = vw.x - cx, dy = vw.y - cy;
  const QS wx = (r.c * dx + r.s * dy) - centre_own.x;
  const QS wy = (-(r.s * dx) + r.c * dy) - centre_own.y;
  return sign(wx) == 0 && sign(wy) == 0;
}

}  // namespace
}  // namespace detail

using namespace detail;

// ---------------------------------------------------------------------------
// ContactEstimator
// ---------------------------------------------------------------------------

struct ContactEstimator::Impl {
  fast::ContactFeatures f;
  unsigned bits;
  mpfr_prec_t prec;
  BetaMax bm;
  EnclosedGeometry nominal;
  RangeState initial_range;
  RangeState range;
  EstimatorState initial;
  EstimatorState state;

  Impl(const fast::ContactFeatures& features, unsigned b, const Obs& first)
      : f(features),
        bits(b),
        prec(working_prec(b)),
        bm(exact::beta_max(features.edge, b)),
        nominal(enclosed_geometry(features, b)),
        initial_range(first.a, first.b, first.eps_e, first.eps_te, working_prec(b)),
        range(initial_range) {
    initial.beta_range = initial_range.result(true);
    initial.beta_e = {0.0, 0.0};
    initial.geometry = nominal;
    initial.face.input = InputStatus::not_finite;  // no modified C-face before an observation
    initial.face_residual = {0.0, 0.0};
    state = initial;
  }
};

namespace {

Obs checked(const fast::ContactFeatures& f, unsigned bits) {
  Obs o = place(f, fast::Config{}, bits);
  if (o.input != InputStatus::ok) {
    throw std::invalid_argument(
        std::string("gur::exact::ContactEstimator: the contact's features are refused: ") +
        to_string(o.input));
  }
  return o;
}

fast::ContactFeatures features_of(const fast::Task& task, const fast::Contact& c) {
  if (!fast::in_range(task, c)) {
    throw std::invalid_argument("gur::exact::ContactEstimator: contact " + fast::label(c) +
                                " does not exist in the task");
  }
  return fast::contact_features(task, c);
}

// One observation evaluated against the current state, and the R_β to
// commit when it is accepted.
struct Evaluation {
  EstimatorStep step;
  std::optional<RangeState> next;
};

Evaluation evaluate_with(const fast::ContactFeatures& f, unsigned bits, mpfr_prec_t p,
                         const RangeState& range, const EstimatorState& current,
                         const fast::Config& c_o) {
  Evaluation ev;
  EstimatorStep& step = ev.step;
  step.state = current;
  step.range = current.beta_range.kind;
  const Obs o = place(f, c_o, bits);
  step.input = o.input;
  if (o.input != InputStatus::ok) {
    step.status = EstimatorStatus::invalid_input;
    return ev;
  }
  const VertexExact ve = vertex_exact(o, bits);
  step.region = ve.out.kind;
  step.state.c_o = c_o;
  step.state.vertex = ve.out;
  if (ve.out.kind == RegionKind::empty) {
    step.status = EstimatorStatus::inconsistent_vertex;
    return ev;
  }
  RangeState next = range.with(o);
  step.state.beta_range = next.result(true);
  step.range = step.state.beta_range.kind;
  if (next.empty()) {
    step.status = EstimatorStatus::inconsistent_beta;
    return ev;
  }
  EstimatorState& st = step.state;
  st.observations = current.observations + 1;
  st.beta_e = st.beta_range.beta_e;
  const EstimatedEdgeIv e =
      estimated_edge_iv(o, of_enclosure(st.beta_e, p), of_enclosure(ve.out.estimate.x, p),
                        of_enclosure(ve.out.estimate.y, p));
  st.edge.input = InputStatus::ok;
  st.edge.psi_W = to_enclosure(e.psi_W);
  st.edge.d_W = to_enclosure(e.d_W);
  st.edge.psi_T = to_enclosure(e.psi_T);
  st.edge.d_T = to_enclosure(e.d_T);
  EnclosedGeometry g;
  g.type = f.type;
  if (f.type == fast::ContactType::B) {
    g.vertex = ve.out.estimate_T;  // A's vertex, in {T}
    g.edge_psi = st.edge.psi_W;    // B's edge, in {W}
    g.edge_d = st.edge.d_W;
  } else {
    g.vertex = ve.out.estimate;  // B's vertex, in {W}
    g.edge_psi = st.edge.psi_T;  // A's edge, in {T}
    g.edge_d = st.edge.d_T;
  }
  st.geometry = g;
  st.face = cface(g, c_o.phi, bits);
  st.face_residual = cface_residual(g, c_o, bits);
  st.face_through_c_o = passes_through(o, ve.centre_own);
  step.status = EstimatorStatus::ok;
  ev.next.emplace(std::move(next));
  return ev;
}

}  // namespace

ContactEstimator::ContactEstimator(const fast::ContactFeatures& f, unsigned bits)
    : impl_(std::make_unique<Impl>(f, bits, checked(f, bits))) {}

ContactEstimator::ContactEstimator(const fast::Task& task, const fast::Contact& c, unsigned bits)
    : ContactEstimator(features_of(task, c), bits) {}

ContactEstimator::~ContactEstimator() = default;
ContactEstimator::ContactEstimator(ContactEstimator&&) noexcept = default;
ContactEstimator& ContactEstimator::operator=(ContactEstimator&&) noexcept = default;
ContactEstimator::ContactEstimator(const ContactEstimator& o)
    : impl_(std::make_unique<Impl>(*o.impl_)) {}
ContactEstimator& ContactEstimator::operator=(const ContactEstimator& o) {
  if (this != &o) impl_ = std::make_unique<Impl>(*o.impl_);
  return *this;
}

EstimatorStep ContactEstimator::evaluate(const fast::Config& c_o) const {
  const Impl& s = *impl_;
  return evaluate_with(s.f, s.bits, s.prec, s.range, s.state, c_o).step;
}

EstimatorStatus ContactEstimator::observe(const fast::Config& c_o, EstimatorStep& step) {
  Impl& s = *impl_;
  Evaluation ev = evaluate_with(s.f, s.bits, s.prec, s.range, s.state, c_o);
  if (ev.step.status == EstimatorStatus::ok) {
    s.range = std::move(*ev.next);
    s.state = ev.step.state;
  }
  step = std::move(ev.step);
  return step.status;
}

EstimatorStatus ContactEstimator::observe(const fast::Config& c_o) {
  EstimatorStep step;
  return observe(c_o, step);
}

void ContactEstimator::reset() {
  impl_->range = impl_->initial_range;
  impl_->state = impl_->initial;
}

fast::ContactType ContactEstimator::type() const { return impl_->f.type; }
const fast::ContactFeatures& ContactEstimator::features() const { return impl_->f; }
const BetaMax& ContactEstimator::beta_max() const { return impl_->bm; }
const EnclosedGeometry& ContactEstimator::nominal_geometry() const { return impl_->nominal; }
const EstimatorState& ContactEstimator::state() const { return impl_->state; }
std::uint32_t ContactEstimator::observations() const { return impl_->state.observations; }
bool ContactEstimator::has_estimate() const { return impl_->state.observations > 0; }
const BetaRange& ContactEstimator::beta_range() const { return impl_->state.beta_range; }
const Enclosure& ContactEstimator::beta_m() const { return impl_->state.beta_range.beta_m; }
const Enclosure& ContactEstimator::beta_M() const { return impl_->state.beta_range.beta_M; }
const Enclosure& ContactEstimator::beta_e() const { return impl_->state.beta_e; }
const EnclosedGeometry& ContactEstimator::geometry() const { return impl_->state.geometry; }

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
