// Private to gur::exact: β_max in exact form, as the contact-edge code needs it
// (beta_max.cpp).
#pragma once

#include "gur/exact/beta_max.hpp"
#include "gur/exact/numbers.hpp"
#include "numeric.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {
namespace detail {

/// β_max, exactly, as the contact-edge code needs it.
struct BetaMaxData {
  InputStatus input = InputStatus::ok;
  BetaMaxCase kind = BetaMaxCase::tangent;
  Q m;                ///< l₀²
  Q2 e;               ///< the edge vector b − a (own frame)
  QS C;               ///< l₀·cos β_max, exactly
  QS S2;              ///< l₀²·sin² β_max = m − C² ≥ 0
  QS cosv;            ///< cos β_max
  bool zero = false;  ///< β_max = 0 (ε_e = 0)
  bool pi = false;    ///< β_max = π (unbounded)
  Ival value;
  Ival tangent_margin;
  Ival unbounded_margin;
  bool certified = false;
  BetaMaxData();
};
BetaMaxData beta_max_data(const Q2& a, const Q2& b, const Q& eps_e, const Q& eps_te,
                          mpfr_prec_t prec);

}  // namespace detail
}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
