// The on-line estimator of one basic contact in the exact reference: the
// exact twin of gur/fast/estimator.hpp's ContactEstimator (same names, same
// shapes, enclosures for the float path's bounded values, no `uncertain`).
//
// observe(c_o) takes one observed configuration and decides exactly, at the
// rational φ_t of φ_o (numbers.hpp), whether it is consistent:
//   invalid_input        a non-finite configuration;
//   inconsistent_vertex  V_v ∩ E(0) is empty (12);
//   inconsistent_beta    R_β would become empty;
//   ok                   committed.
// Anything but ok leaves the state unchanged. Accumulated over the accepted
// observations: R_β and β_e; of the latest accepted one: c_o, the contact
// vertex (12)–(16), the estimated edge (29)–(30), the estimated contact
// geometry and its modified C-face at φ_o (31)–(33). Before the first
// accepted observation R_β = [−β_max, β_max], β_e = 0 and the estimated
// geometry is the nominal one.
//
// Under SPEC's model a vertex-consistent observation always admits β = 0
// (docs/exact-reference.md, "R_β"), so inconsistent_beta never follows an
// ok vertex region here: it is reachable only in principle.
//
// The modified C-face through c_o. Each accepted step decides exactly, at
// φ_t, that the modified C-face built from the estimates passes through
// (x_o, y_o) (SPEC §4): the residual is linear in the estimated edge normal,
// n_e·W, with W ∈ Q(√k)² computed from the exact vertex estimate and its
// expression in the other frame; W = 0 exactly proves it zero for every
// normal, the estimate's (the midpoint direction of R_β) included.
#pragma once

#include <cstdint>
#include <memory>

#include "gur/exact/beta_max.hpp"
#include "gur/exact/contact_edge.hpp"
#include "gur/exact/contact_vertex.hpp"
#include "gur/exact/cspace.hpp"
#include "gur/exact/numbers.hpp"
#include "gur/fast/task.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

/// The outcome of one observation: gur::fast::EstimatorStatus without
/// `uncertain`.
enum class EstimatorStatus : std::uint8_t {
  ok,
  inconsistent_vertex,
  inconsistent_beta,
  invalid_input,
};
using Status = EstimatorStatus;
const char* to_string(EstimatorStatus s) noexcept;

/// Everything the estimator knows (the twin of gur::fast::EstimatorState).
struct EstimatorState {
  /// Accepted observations since construction or reset().
  std::uint32_t observations = 0;
  /// R_β accumulated over the accepted observations (verified against the
  /// definition); [−β_max, β_max] before any.
  BetaRange beta_range;
  /// β_e (28): the midpoint of R_β's hull; exactly 0 before any observation.
  Enclosure beta_e;

  // --- The latest accepted observation (meaningful when observations > 0).
  fast::Config c_o;
  /// (12)–(16) at c_o, the estimate in {W} and in {T} (estimate_T, h, γ).
  ContactVertex vertex;
  /// (29)–(30).
  EstimatedEdge edge;

  // --- The estimated contact geometry (the nominal one before any observation).
  /// Type-B: V_e in {T}, B's edge line turned by β_e through V_e in {W};
  /// type-A: V_e (B's vertex) in {W}, A's edge line turned by β_e through V_e
  /// in {T}.
  EnclosedGeometry geometry;
  /// The modified C-face (31)–(33) at φ_o (input not_finite before any
  /// observation), its residual at c_o (an enclosure of 0), and the exact
  /// decision that it passes through (x_o, y_o) at φ_t.
  CFace face;
  Enclosure face_residual;
  bool face_through_c_o = false;
};

/// One observation evaluated without committing it.
struct EstimatorStep {
  EstimatorStatus status = EstimatorStatus::invalid_input;
  InputStatus input = InputStatus::ok;
  /// Whether V_v ∩ E(0) is empty (empty also when not computed: invalid input).
  RegionKind region = RegionKind::empty;
  /// Whether R_β after this observation is empty (as the current one when
  /// not computed).
  RangeKind range = RangeKind::nonempty;
  /// The state this observation leads to: the stages computed up to the
  /// first rejection hold this observation's values, the others the current
  /// state's. It is what observe() commits when status == ok.
  EstimatorState state;
};

class ContactEstimator {
 public:
  /// The estimator of contact c of the task. Throws std::invalid_argument
  /// when c does not exist in the task or its features are refused.
  ContactEstimator(const fast::Task& task, const fast::Contact& c, unsigned bits = kDefaultBits);
  /// From features directly (their task coordinates and radii only).
  explicit ContactEstimator(const fast::ContactFeatures& f, unsigned bits = kDefaultBits);
  ~ContactEstimator();
  ContactEstimator(ContactEstimator&&) noexcept;
  ContactEstimator& operator=(ContactEstimator&&) noexcept;
  ContactEstimator(const ContactEstimator&);
  ContactEstimator& operator=(const ContactEstimator&);

  /// Evaluates one observation and commits it when the status is ok.
  EstimatorStatus observe(const fast::Config& c_o);
  /// The same, also reporting the step.
  EstimatorStatus observe(const fast::Config& c_o, EstimatorStep& step);
  /// The step observe(c_o) would take, without committing anything.
  EstimatorStep evaluate(const fast::Config& c_o) const;
  /// Back to the state after construction.
  void reset();

  fast::ContactType type() const;
  const fast::ContactFeatures& features() const;
  /// β_max (10)–(11) of the contact edge.
  const BetaMax& beta_max() const;
  /// The nominal geometry as point enclosures.
  const EnclosedGeometry& nominal_geometry() const;

  const EstimatorState& state() const;
  std::uint32_t observations() const;
  bool has_estimate() const;
  const BetaRange& beta_range() const;
  const Enclosure& beta_m() const;
  const Enclosure& beta_M() const;
  const Enclosure& beta_e() const;
  const EnclosedGeometry& geometry() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
