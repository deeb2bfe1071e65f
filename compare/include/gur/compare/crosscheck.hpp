// The cross-check of one case: every float result of the on-line path
// (gur::fast) against the exact reference (gur::exact), quantity by
// quantity, each giving certified / uncertain / violation (check.hpp), and,
// for physical cases, the soundness of the float and the exact results
// against the actual geometry. docs/certification.md defines every rule.
//
// A case is a `gur eval` estimate query — a task, a basic contact and a
// sequence of observed configurations — optionally with C-space extras (a
// second and a third contact for C-edges, a C-item and a C-arc) and, for
// physical cases, the actual geometry and the realized contacts. The
// observations are fed to a gur::fast::ContactEstimator and, in step, to the
// exact reference; while both accept or both reject they stay in the same
// state and every quantity is compared. When the float estimator says
// `uncertain` (or the two disagree, a violation) the states part and the
// rest of the sequence is not compared (counted in `steps_skipped`).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gur/compare/check.hpp"
#include "gur/exact/numbers.hpp"
#include "gur/fast/actual.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/sensing.hpp"
#include "gur/fast/task.hpp"

namespace gur::compare {

/// Every quantity the cross-check compares. The names (to_string) are
/// the rows of the `gur certify` report.
enum class Quantity : std::uint8_t {
  // β_max (10)–(11), per case.
  beta_max_case,
  beta_max_value,
  // The estimator's decision per observation.
  status,
  // The contact vertex (12)–(16), per observation.
  region_kind,
  estimate_case,
  vertex_distance,
  vertex_offset,
  vertex_estimate,
  vertex_radius,
  vertex_normal_width,
  vertex_estimate_T,
  vertex_h,
  vertex_gamma,
  // The pair bounds (24)–(27), per observation, both pairs.
  pair_kind,
  pair_r_norm,
  pair_delta,
  pair_xi,
  pair_beta_min,
  pair_beta_max,
  // The accumulated R_β (20)–(23), β_e (28), per accepted observation.
  range_kind,
  range_outer,
  range_inner,
  beta_m,
  beta_M,
  beta_e,
  range_width,
  // The estimated edge (29)–(30).
  edge_psi_W,
  edge_d_W,
  edge_psi_T,
  edge_d_T,
  // The nominal C-face (1)–(6) at φ_o, and the residual of c_o.
  cface_normal,
  cface_psi,
  cface_d,
  cface_dpsi,
  cface_dd,
  cface_residual,
  // The modified C-face (31)–(33) at φ_o, and the residual of c_o (≈ 0).
  mcface_normal,
  mcface_psi,
  mcface_d,
  mcface_dd,
  mcface_residual,
  // The nominal C-edge (7) with the second contact at φ_o.
  cedge_kind,
  cedge_point,
  cedge_dpoint,
  cedge_det,
  // The modified C-edge (34): the estimated contact with the second one.
  mcedge_kind,
  mcedge_point,
  mcedge_dpoint,
  mcedge_det,
  // The nominal C-item of (contact, second, third): α, C-arc points, v_t.
  citem_kind,
  citem_alpha,
  carc_point,
  carc_tangent,
  // Soundness against the actual geometry (physical cases).
  sound_status,
  sound_vertex,
  sound_beta,
  // The reference threw, or failed its own certificate.
  reference,
  count_
};

inline constexpr std::size_t kQuantityCount = static_cast<std::size_t>(Quantity::count_);

/// "beta_max.case", "vertex.estimate", "sound.beta", …
std::string_view to_string(Quantity q) noexcept;
/// The quantity of a name (nullopt for an unknown one).
std::optional<Quantity> quantity_from_name(std::string_view name) noexcept;

/// The C-space part of a case.
struct CSpaceExtras {
  /// The C-edge (contact, second) is compared at every φ_o, nominal and
  /// modified (the case's contact estimated, `second` nominal).
  fast::Contact second;
  /// The C-item: the C-face of the case's contact between its C-edges with
  /// `second` (e₁) and `third` (e₂); α at n_i and n_g, the C-arc from n_i to
  /// n_g at each of `arc_phis`, and v_t at (arc point, arc_phis[k]).
  fast::Contact third;
  fast::Config n_i;
  fast::Config n_g;
  std::vector<double> arc_phis;
};

/// The physical part of a case: the actual geometry and, per observation,
/// the contact realized with it (observations[k] == realized[k].c).
struct Physical {
  fast::Task actual;
  std::vector<fast::RealizedContact> realized;
};

/// One case of a campaign.
struct Case {
  std::string generator;    ///< which generator made it (empty: a replayed query)
  std::uint64_t seed = 0;   ///< the campaign seed
  std::uint64_t index = 0;  ///< the case index
  fast::Task task;
  fast::Contact contact;
  std::vector<fast::Config> observations;
  std::optional<CSpaceExtras> cspace;
  std::optional<Physical> physical;
  /// The sensing tolerance δ of SPEC §6 the case draws (docs/certification.md
  /// §5–§6). δ = 0: the case is checked as without it. δ ≠ 0: the
  /// cross-check of the δ = 0 path runs on the same readings (without the
  /// physical soundness rows: a reading within δ of a contact is not one),
  /// and the soundness rows are checked for the float estimator built with
  /// δ, against the actual vertex and β of the realized contacts. A type-B
  /// contact is certified under δ at the grown radius; a type-A one also
  /// has its pairs, R_β, region (the tapered stadium) and estimated edge
  /// certified against the exact §6 reference.
  fast::SensingTolerance sensing;
};

/// Counts of one quantity.
struct Tally {
  std::uint64_t checks = 0;
  std::uint64_t certified = 0;
  std::uint64_t uncertain = 0;
  std::uint64_t violations = 0;
  /// Still undecided at the highest precision (see check.hpp).
  std::uint64_t unresolved = 0;
  /// Soundness rows: checks that failed.
  std::uint64_t soundness_failures = 0;
  /// The largest error/bound ratio among the certified and violating checks
  /// (0 when none), and the case it was met in (set by Report::add).
  double worst_ratio = 0.0;
  std::uint64_t worst_case = 0;
  /// Checks decided by the filter tier (CrossCheckOptions::exact_only,
  /// docs/certification.md §10); the other checks − filtered by the exact
  /// path. Counted per check, whatever its outcome.
  std::uint64_t filtered = 0;
  /// Of the filtered checks, those the interval twin decided (the first
  /// tier; the others the 64-bit reference, docs/certification.md §10).
  std::uint64_t interval = 0;

  void add(const Check& c);
  void merge(const Tally& o);
};

/// One failed check, with what it compared.
struct Failure {
  Quantity quantity = Quantity::reference;
  int step = -1;  ///< the observation index (−1: per case)
  std::string detail;
};

/// Options of the cross-check.
struct CrossCheckOptions {
  /// The precision of the first attempt, and the highest one: a case with an
  /// undecided comparison is run again with twice the bits, up to max_bits.
  unsigned bits = exact::kDefaultBits;
  unsigned max_bits = 1024;
  /// Also describe, per quantity, the check with the largest ratio
  /// (CaseResult::worst; slower: for looking at one case). Runs the exact
  /// path only.
  bool explain = false;
  /// The filter tier (docs/certification.md §10): the case is first
  /// cross-checked with the reference at `filter_bits`, whose enclosures are
  /// as rigorous as at any precision, only wider; that attempt is the
  /// result when it decides every comparison (no undecided one, no
  /// violation, no reference or soundness failure, every soundness pass
  /// holding for every point of the enclosures). Otherwise the case goes on
  /// to the exact path (from `bits`), as with `exact_only`. Verdicts
  /// (outcomes) are the same either way; a filtered case's ratios are upper
  /// bounds from the filter's wider enclosures (§10).
  bool exact_only = false;
  unsigned filter_bits = exact::kMinBits;
  /// Before the 64-bit attempt, the interval twin of the reference
  /// (docs/certification.md §10.1, `gur certify --interval-twin`): about a
  /// third faster per case, but a case it decides reports upper bounds for
  /// its ratios that are often near 1, so a campaign's worst ratios say
  /// little; off by default.
  bool interval_twin = false;
};

/// The cross-check of one case.
struct CaseResult {
  std::array<Tally, kQuantityCount> tally{};
  std::vector<Failure> failures;
  /// With CrossCheckOptions::explain: per quantity, what its worst check
  /// compared (empty when none).
  std::array<std::string, kQuantityCount> worst{};
  /// The precision the final attempt used.
  unsigned bits = 0;
  /// Whether the filter tier decided the case (every tally's filtered ==
  /// checks); false: the exact path did.
  bool filtered = false;
  /// Whether the interval twin, the filter's first tier, decided it (then
  /// every tally's interval == checks).
  bool interval = false;
  /// Observations compared, and those skipped after the states parted.
  std::uint32_t steps_compared = 0;
  std::uint32_t steps_skipped = 0;

  bool failed() const noexcept;      ///< any violation or soundness failure
  bool unresolved() const noexcept;  ///< any comparison undecided at the highest precision
  bool uncertain() const noexcept;   ///< any uncertain check
};

/// Runs the cross-check of `c` (retrying undecided comparisons with more
/// bits). Never throws: a reference exception is a `reference` failure.
/// Precondition: c.contact is in range of c.task (a task the estimator
/// refuses is a `reference` failure with its message).
CaseResult cross_check(const Case& c, const CrossCheckOptions& opt = {});

/// One attempt at a fixed precision (undecided comparisons are left so).
CaseResult cross_check_at(const Case& c, unsigned bits, bool explain = false);

/// The filter tier's attempt at `filter_bits` with the sensed radii at
/// `bits` (docs/certification.md §10): the result, marked filtered, when it
/// decides the case under CrossCheckOptions' rule; nullopt otherwise.
std::optional<CaseResult> filter_attempt(const Case& c, const CrossCheckOptions& opt = {});

}  // namespace gur::compare
