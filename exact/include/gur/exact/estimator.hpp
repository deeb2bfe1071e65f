// The on-line estimator of one basic contact in the exact reference: the
// exact twin of the float estimator (issue 3, item 8). observe(c_o) takes one
// observed configuration, decides exactly whether it is consistent, and if
// so commits it: the vertex estimate of this observation, the accumulated
// R_β, β_e, the estimated edge (29)–(30), the estimated contact geometry and
// its modified C-face (31)–(33) at φ_o. A rejected observation leaves the
// state unchanged.
//
// Exactness. Everything is decided exactly at the rational φ_t of each φ_o
// (numbers.hpp). Besides the enclosures, each accepted step checks exactly,
// at φ_t, that the modified C-face built from the estimates passes through
// the observed position (SPEC §4): the estimated vertex, expressed in the
// other frame and placed back by c_o, lies on the estimated edge line. The
// residual is linear in the estimated edge normal, n_e·W, with W a vector
// of Q(√k)² computed from the exact estimate; W = 0 exactly proves it zero
// for every normal, the estimate's (the midpoint direction of R_β) included.
#pragma once

#include <cstdint>
#include <memory>

#include "gur/exact/beta_max.hpp"
#include "gur/exact/contact_edge.hpp"
#include "gur/exact/contact_vertex.hpp"
#include "gur/exact/cspace.hpp"
#include "gur/exact/numbers.hpp"
#include "gur/fast/task.hpp"

namespace gur::exact::inline online {

/// The outcome of one observation (exact: no `uncertain`).
enum class Status : std::uint8_t {
  ok,
  inconsistent_vertex,  ///< V_v ∩ E(0) is empty
  inconsistent_beta,    ///< R_β would become empty
  invalid_input,        ///< see `input`
};
const char* to_string(Status s) noexcept;

/// One step of the estimator.
struct Step {
  Status status = Status::ok;
  InputStatus input = InputStatus::ok;
  /// This observation's contact vertex (12)–(16) (also when rejected).
  ContactVertex vertex;
  /// R_β after the step: the committed one (ok), or the one the observation
  /// would give (inconsistent_beta), or the unchanged one (otherwise).
  BetaRange beta_range;
  /// (29)–(30) from this step's vertex estimate and β_e (ok only).
  EstimatedEdge edge;
  /// The estimated contact geometry after the step (ok only): the input of
  /// the modified C-faces and C-edges.
  EnclosedGeometry estimated;
  /// The modified C-face at φ_o (ok only), and its residual at c_o.
  CFace modified_cface;
  Enclosure modified_residual;
  /// Exactly at φ_t: the modified C-face passes through (x_o, y_o).
  bool passes_through_observed = false;
};

class Estimator {
 public:
  /// The estimator of contact c of the task. Throws std::invalid_argument
  /// when c is out of range or the contact's features are refused.
  Estimator(const fast::Task& task, const fast::Contact& c, unsigned bits = kDefaultBits);
  /// From features directly.
  explicit Estimator(const fast::ContactFeatures& f, unsigned bits = kDefaultBits);
  ~Estimator();
  Estimator(Estimator&&) noexcept;
  Estimator& operator=(Estimator&&) noexcept;
  Estimator(const Estimator&);
  Estimator& operator=(const Estimator&);

  const BetaMax& beta_max() const;
  /// The committed R_β (β_e = 0 before any observation).
  BetaRange beta_range() const;
  /// Accepted observations.
  std::uint32_t observations() const;
  /// The estimated geometry: the nominal one before any observation.
  EnclosedGeometry estimated() const;

  Step observe(const fast::Config& c_o);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gur::exact::inline online
