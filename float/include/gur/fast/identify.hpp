// Contact identification (beyond the paper): for one
// observed configuration c_o, which basic contacts of the task are
// compatible with it under the uncertainty model (SPEC §3), and why the
// others are excluded. docs/estimator.md, "Contact identification", states
// the rules and their soundness.
//
// Every basic contact is put through three tests, in this order; the first
// that certainly fails excludes it, and says by how much:
//
//   vertex_region      V_v ∩ E(0) is empty (12): the nominal contact vertex
//                      placed at c_o is farther than ε_v + ε_e from the nominal
//                      edge segment (D > ε_v + ε_e).
//   orientation_range  R_β of this observation alone is empty: no line within
//                      β_max of the nominal orientation meets D(V_a, ε_e),
//                      D(V_b, ε_e) and D(V, ε_v). (Implied by vertex_region
//                      except within its error bound: a non-empty region
//                      admits β = 0, docs/estimator.md.)
//   free_side          the contact cannot be realized from the free side: the
//                      wedge of the vertex's polygon at the contact vertex,
//                      with each of its two edges turned by at most that
//                      edge's β_max, cannot lie in the closed half-plane on
//                      the outer side of the contact edge turned by some β in
//                      R_β, at φ_o. Applied only when the contact point is
//                      certainly inside the actual edge (V_v meets neither
//                      endpoint disk, i.e. both pairs bound β): at an endpoint
//                      the contact is also vertex–vertex and the wedge may
//                      wrap around the corner.
//
// A test whose float decision is within its error bound of its threshold
// makes the contact `uncertain` (unless a later test certainly excludes it);
// a contact no test excludes and every test decided is `compatible`.
//
// Soundness: the actual contact — actual geometry inside the tolerances,
// the actual vertex on the interior of the actual edge, A locally on the
// free side — is never excluded (tests/float/test_identify*.cpp).
//
// Under a sensing tolerance δ (SPEC §6; create(task, EstimatorOptions{δ})),
// the first two tests use the estimator's grown disks (docs/estimator.md,
// "Sensing tolerance": V_v^δ, the grown endpoint disks, R_β dilated by δ_φ
// for type-A), and the free-side test widens its angular slack by δ_φ (the
// wedge and the contact edge turn with φ). δ = 0 is today's identification
// bit for bit.
//
// identify(c_o, span) is noexcept and allocates nothing; the ContactIdentifier
// is built once per task (it validates the task and allocates).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gur/fast/beta_max.hpp"
#include "gur/fast/contact_edge.hpp"
#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/uncertainty.hpp"

namespace gur::fast {

/// The verdict on one basic contact.
enum class Compatibility : std::uint8_t { compatible, excluded, uncertain };
const char* to_string(Compatibility c) noexcept;

/// The tests, in the order they are applied.
enum class ContactTest : std::uint8_t { none, vertex_region, orientation_range, free_side };
const char* to_string(ContactTest t) noexcept;

/// The free-side test's outcome.
enum class FreeSide : std::uint8_t {
  not_computed,    ///< an earlier test excluded the contact
  not_applicable,  ///< the contact point may be at an endpoint of the edge
  fits,            ///< certainly realizable from the free side
  excluded,        ///< certainly not
  uncertain,       ///< within the angle bound of the threshold
};
const char* to_string(FreeSide f) noexcept;

/// The verdict on one basic contact at c_o, with the evidence.
struct ContactVerdict {
  Contact contact;
  Compatibility verdict = Compatibility::uncertain;
  /// The test that excluded the contact, or the first test that was
  /// uncertain; none when compatible.
  ContactTest test = ContactTest::none;
  /// How far past its threshold the deciding test is, ≥ 0 when excluded: a
  /// length (vertex_region: D − (ε_v + ε_e)) or an angle in radians
  /// (orientation_range: the smallest |β| of a line meeting the three disks
  /// minus β_max, +∞ when no line meets them; free_side: the angular gap
  /// between the β the wedge needs and R_β, or for a reflex wedge the excess
  /// of its interior angle over π plus its edges' β_max). 0 otherwise.
  double amount = 0.0;
  /// The threshold the deciding test compares with: ε_v + ε_e, β_max, or
  /// (free_side) π for a reflex wedge and 0 otherwise.
  double threshold = 0.0;

  /// V_v ∩ E(0) at c_o, and D = dist(V, [V_a, V_b]) with its bound.
  RegionKind region = RegionKind::uncertain;
  Bounded distance{0.0, kInfinity};
  double radius_sum = 0.0;  ///< ε_v + ε_e
  /// R_β of this observation alone (uncertain when not computed), and its
  /// outer hull (when not empty).
  RangeKind range = RangeKind::uncertain;
  BetaInterval range_hull{0.0, 0.0};
  double beta_max = 0.0;  ///< β_max of the contact edge (upper end of its enclosure)
  /// The free-side test: its outcome, the interval of β for which the wedge
  /// fits (the copy modulo 2π nearest to 0; lo > hi for a reflex wedge), and
  /// the wedge's nominal interior angle (radians, (0, 2π)).
  FreeSide free_side = FreeSide::not_computed;
  BetaInterval required{0.0, 0.0};
  double interior_angle = 0.0;
};

/// A readable sentence for a verdict, e.g. "B:A.v1-B0.e5 excluded: vertex
/// A.v1 is 10.2 from edge B0.e5, farther than ε_v + ε_e = 0.1 by 10.1
/// (V_v ∩ E(0) is empty)". Allocates.
std::string explain(const ContactVerdict& v);

/// "A.v<i>" or "B<k>.v<j>": the contact vertex; "B<k>.e<j>" or "A.e<i>": the edge.
std::string vertex_name(const Contact& c);
std::string edge_name(const Contact& c);

enum class IdentifyStatus : std::uint8_t {
  ok,
  invalid_input,     ///< c_o is not finite or out of range (`input` says which)
  buffer_too_small,  ///< the span is shorter than size()
};
const char* to_string(IdentifyStatus s) noexcept;

struct IdentifySummary {
  IdentifyStatus status = IdentifyStatus::ok;
  InputStatus input = InputStatus::ok;
  std::size_t written = 0;  ///< verdicts written (size() on ok, else 0)
  std::size_t compatible = 0;
  std::size_t excluded = 0;
  std::size_t uncertain = 0;
};

struct IdentifierCreated;

/// The identification of a task's basic contacts, prepared once.
class ContactIdentifier {
 public:
  /// Validates the options (invalid_sensing) and the task (invalid_task)
  /// and prepares every basic contact (enumerate_contacts order).
  static IdentifierCreated create(const Task& task, const EstimatorOptions& options = {});
  /// The sensing tolerance it was built with.
  const SensingTolerance& sensing() const noexcept { return sensing_; }

  /// The basic contacts, in enumerate_contacts(task) order.
  std::span<const Contact> contacts() const noexcept { return contacts_; }
  std::size_t size() const noexcept { return contacts_.size(); }

  /// Classifies every basic contact at c_o into out[0 .. size()), in the
  /// order of contacts(). Non-allocating. Nothing is written unless the
  /// status is ok.
  IdentifySummary identify(const Config& c_o, std::span<ContactVerdict> out) const noexcept;
  /// The same, allocating the result; empty when c_o is invalid.
  std::vector<ContactVerdict> identify(const Config& c_o) const;
  /// One contact (index into contacts()). An index out of range or an
  /// invalid c_o gives an uncertain verdict with test none.
  ContactVerdict classify(std::size_t index, const Config& c_o) const noexcept;

  /// The first test alone (vertex_region), for a caller that re-checks a
  /// few contacts every control cycle (gur::motion): `excluded` exactly when
  /// classify() excludes the contact by that test, `uncertain` when the
  /// region's decision is, `compatible` otherwise — the orientation_range
  /// and free_side tests are not applied, so a contact only they would
  /// exclude is reported compatible (a sound, coarser verdict). About a
  /// tenth of classify()'s cost. An index out of range or an invalid c_o
  /// gives uncertain.
  Compatibility region_verdict(std::size_t index, const Config& c_o) const noexcept;

  /// The per-contact data (public for tests and tools; built by create()).
  struct Entry {
    Contact contact;
    PreparedContact prepared;
    BetaMax beta_max;
    BetaRange initial;  ///< [−β_max, β_max]
    /// The vertex polygon's wedge at the contact vertex: y = θ_out − ψ + π/2
    /// (own frames, reduced to (−π, π]), θ_out the direction of the edge
    /// leaving the vertex, ψ the contact edge's outward normal; α the
    /// interior angle; b_out, b_in upper bounds and b_out_lo, b_in_lo lower
    /// bounds on the β_max of the edges leaving and entering the vertex.
    double y = 0.0;
    double alpha = 0.0;
    double b_out = 0.0;
    double b_in = 0.0;
    double b_out_lo = 0.0;
    double b_in_lo = 0.0;
    /// +1 for type-B (the vertex polygon A turns with φ), −1 for type-A
    /// (the edge polygon A turns).
    double phi_sign = 1.0;
    /// The grown disks under the sensing tolerance (inactive at δ = 0).
    SensedRadii sensed;
  };
  std::span<const Entry> entries() const noexcept { return entries_; }

 private:
  /// classify() with the rotation of c_o.phi given (identify() rotates once).
  ContactVerdict classify(std::size_t index, const Config& c_o, const Rotation& rot) const noexcept;

  std::vector<Contact> contacts_;
  std::vector<Entry> entries_;
  SensingTolerance sensing_;
};

struct IdentifierCreated {
  std::optional<ContactIdentifier> identifier;
  EstimatorError error = EstimatorError::none;
  std::string message;
  explicit operator bool() const noexcept { return identifier.has_value(); }
};

}  // namespace gur::fast
