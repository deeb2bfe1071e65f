// Private to gur::exact: one observation placed exactly, in the edge's own
// frame (uncertainty.cpp).
#pragma once

#include "gur/exact/numbers.hpp"
#include "gur/fast/task.hpp"
#include "numeric.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {
namespace detail {

/// The features of a basic contact placed at c_o, at φ_t, exactly. The edge
/// is in its own frame ({W} for type-B, {T} for type-A) and does not move
/// with φ; the vertex is expressed in that frame.
struct Obs {
  InputStatus input = InputStatus::ok;
  fast::ContactType type = fast::ContactType::B;
  fast::Config c_o;
  Rot rot;
  mpfr_prec_t prec = 0;
  Q2 c;           ///< (x_o, y_o)
  Q2 a;           ///< V_a, own frame (the task's coordinates)
  Q2 b;           ///< V_b, own frame
  Q2 v;           ///< V in the own frame at φ_t
  Q2 vertex_raw;  ///< the vertex as in the task ({T} for type-B, {W} for type-A)
  Q eps_e;
  Q eps_te;
  Q eps_v;
  /// [0, η]: how far V (own frame) moves between φ_t and φ_o, η = h·δ with
  /// h = |p_T| (type-B) or |V_W − c| (type-A).
  Ival eta;
  Obs();
};

/// Checks and places (throws nothing; a bad input sets `input`).
Obs place(const fast::ContactFeatures& f, const fast::Config& c_o, unsigned bits);

/// The own frame at φ_t to {W} and to {T}, exactly.
QS2 own_to_W(const Obs& o, const QS2& p);
QS2 own_to_T(const Obs& o, const QS2& p);
QS2 to_qs2(const Q2& p);

/// An enclosure of p at φ_o given p's exact position at φ_t in some frame
/// and a bound `radius` on its displacement: each coordinate ± radius.
EnclosedPoint box(const QS2& p, const Ival& radius, mpfr_prec_t prec);
/// The same as intervals.
struct IvalPoint {
  Ival x;
  Ival y;
};
IvalPoint ival_box(const QS2& p, const Ival& radius, mpfr_prec_t prec);

/// An angle interval shifted by a multiple of 2π so that its midpoint lies
/// in [−π, π] (an end may pass ±π: the angle is in it modulo 2π).
Ival reduce_angle(const Ival& x);

}  // namespace detail
}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
