// Private to gur::exact: the exact R_β (contact_edge.hpp), kept as an
// incremental state so that the estimator can try an observation and commit
// it or not.
#pragma once

#include <vector>

#include "beta_max_internal.hpp"
#include "gur/exact/contact_edge.hpp"
#include "numeric.hpp"
#include "uncertainty_internal.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {
namespace detail {

/// A direction (never zero): a unit vector of Q(√k)², or a rational vector.
struct Dir {
  QS2 v;
  bool unit = false;
  Q n2;  ///< |v|² when !unit
};

/// One pair constraint: a line of direction u meets both disks iff
/// |u × w| ≤ ρ|u|. `bounds` iff |w| > ρ.
struct Pair {
  Q2 w;
  Q rho;
  bool bounds = false;
  bool implied = false;  ///< adds no breakpoint (the (V_a, V_b) pair)
  /// The (V_a, V_b) pair of the range's own edge (same ends and ε_e): the
  /// window ±β_max lies inside it, a theorem the twin takes as given.
  bool own_edge = false;
  Q k;       ///< |w|² − ρ²
  Ival eta;  ///< [0, η]: w's displacement between φ_t and φ_o
  Pair();
};

/// A breakpoint of R_β: ±β_max or a boundary direction of a pair.
struct Breakpoint {
  enum Kind { window_lo, window_hi, dir } kind = dir;
  Dir d;             ///< for `dir`
  int pair = -1;     ///< index into RangeState::pairs (for `dir`)
  int variant = -1;  ///< which of the pair's boundary directions (0–3)
  Ival angle;        ///< β at φ_t, enclosed
  Ival widening;     ///< [0, Λ]: how far β can move between φ_t and φ_o
  Breakpoint();
};

/// R_β as sorted disjoint closed intervals [ends[2i], ends[2i+1]] (an
/// isolated point has both ends equal).
class RangeState {
 public:
  RangeState(const Q2& a, const Q2& b, const Q& eps_e, const Q& eps_te, mpfr_prec_t prec);

  /// R_β ∩ (the observation's set). Pure: *this is not modified.
  RangeState with(const Obs& o) const;
  bool empty() const { return ends_.empty(); }
  std::uint32_t observations() const { return observations_; }
  const BetaMaxData& beta_max() const { return bm_; }
  const std::vector<Breakpoint>& ends() const { return ends_; }
  bool decided_at_phi() const { return decided_; }
  /// The public result, with the definition check of every end (`verify`).
  BetaRange result(bool verify) const;
  /// The exact direction of an end, as (C·e ± √S2·e⊥)/m for a window end.
  const Q2& edge() const { return e_; }

  /// Exact membership of a direction in the current set.
  bool contains(const Dir& d) const;
  /// The same from the definition: for every observation the line meets the
  /// three disks (pairwise, Helly), and the direction is that of a feasible
  /// edge (CORE::Expr). For rational directions only.
  /// 1: v is a member by the definition, 0: not; −1 (the twin only): its
  /// intervals do not decide.
  int member_by_definition(const Q2& v) const;
  bool member_exactly(const Q2& v) const;

  /// Pair constraints of one observation (a, v), (b, v) and (a, b).
  std::vector<Pair> pairs_of(const Obs& o) const;

  int compare(const Breakpoint& x, const Breakpoint& y) const;

 private:
  Q2 a_, b_, e_;
  Q m_;
  Q eps_e_, eps_te_;
  mpfr_prec_t prec_;
  BetaMaxData bm_;
  std::vector<Pair> pairs_;
  std::vector<Breakpoint> ends_;
  std::vector<fast::Config> seen_;
  std::uint32_t observations_ = 0;
  bool decided_ = true;

  int half(const Dir& d) const;
  int cos_cmp(const Dir& d) const;
  bool in_window(const Dir& d) const;
  bool in_pair(const Dir& d, const Pair& p) const;
  bool window_in_pair(int side, const Pair& p) const;
  Ival pair_widening(const Pair& p) const;
  /// `own`: the index in `pairs` of the pair x is a boundary direction of
  /// (−1: none), on whose boundary x lies by construction.
  bool point_in(const Breakpoint& x, const std::vector<Pair>& pairs, int own = -1) const;
  bool in_current(const Breakpoint& x) const;
  Ival angle_of(const Dir& d, mpfr_prec_t prec) const;
  Breakpoint window(Breakpoint::Kind k) const;
  bool feasible_direction(const Q2& v) const;
  /// A rational direction strictly between two breakpoints (x < y), with
  /// its angle inside (hi(x), lo(y)), at most `offset` from lo(y) when
  /// offset > 0 (from hi(x) when offset < 0).
  Q2 sample_between(const Breakpoint& x, const Breakpoint& y, int toward) const;
  Q2 sample_at_angle(const Ival& lo_excl, const Ival& hi_excl, int toward) const;
};

/// The pair constraint of (end, V) for the disk radii summing to rho, at φ_o
/// (enclosures widened for the vertex displacement η).
PairBound pair_bound(const Obs& o, const Q2& end, const Q& rho, mpfr_prec_t p);

/// The estimated edge (29)–(30) of an observation, as intervals: the normal
/// ψ + β_e and the offset through the vertex estimate (vx, vy) in {W}.
struct EstimatedEdgeIv {
  Ival psi_W, d_W, psi_T, d_T;
  explicit EstimatedEdgeIv(mpfr_prec_t p) : psi_W(p), d_W(p), psi_T(p), d_T(p) {}
};
EstimatedEdgeIv estimated_edge_iv(const Obs& o, const Ival& beta_e, const Ival& vx, const Ival& vy);

}  // namespace detail
}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
