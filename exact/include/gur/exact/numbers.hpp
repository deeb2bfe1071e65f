// The vocabulary of gur::exact, the reference built from the geometric
// definitions of SPEC.md with exact arithmetic. CGAL-free: the exact number
// types (CGAL::Gmpq, CORE::Expr) and MPFI live inside exact/src/*.cpp.
//
// What the reference returns (docs/exact-reference.md has the details):
//   * exact decisions (empty or not, which case, parallel or not) as enums
//     and bools;
//   * real values as certified enclosures: lo ≤ true value ≤ hi, proven
//     (MPFI interval arithmetic from the exact inputs, rounded outward to
//     doubles); every function takes `bits`, the working precision, and a
//     call with more bits returns a tighter enclosure, down to adjacent
//     doubles;
//   * exact values where a caller may want them, as strings: a rational as
//     "p/q" (or "p"), an element of Q(√k) as "a + b*sqrt(k)" with rational
//     a, b, k.
//
// Inputs are doubles, each taken as the rational number it is. An
// orientation φ ≠ 0 has transcendental cos φ and sin φ: the reference works
// at the rational orientation φ_t = 2·atan(t), t = tan(φ/2) rounded to
// `bits` significant bits, where every placed coordinate is rational, and
// carries |φ_t − φ| ≤ delta into every enclosure (Orientation below). At
// φ = 0, t = 0 and φ_t = φ exactly.
//
// Namespace. The on-line reference (this header, angle.hpp, beta_max.hpp,
// contact_edge.hpp, contact_vertex.hpp, cspace.hpp, estimator.hpp, libm.hpp,
// sensing.hpp, uncertainty.hpp) lives in the inline namespace
// gur::exact::online: callers write gur::exact::beta_max, exact::ContactVertex
// and so on, the same names as gur::fast's. The C-slice, the partition and the
// plan (slice.hpp, partition.hpp, convex_pieces.hpp, plan.hpp,
// slice_minkowski.hpp) are declared in gur::exact itself. No type is named
// alike in both parts today; the inline namespace gives the on-line part its own
// mangled names, so that one of them may be reused by the other part later
// without a clash at link time (exact::online::X then names the on-line one).
#pragma once

#include <cstdint>
#include <string>

// The on-line reference is built twice (docs/certification.md, "The
// interval twin"): as itself, in gur::exact::online, and as its interval
// twin, in gur::exact::twin, where every rational is a double interval and a
// decision the interval does not settle throws. A translation unit compiled
// with GUR_EXACT_TWIN defined sees the twin under the same names. The value
// types below (Enclosure, EnclosedPoint, InputStatus) are shared by both.
#if defined(GUR_EXACT_TWIN)
#define GUR_EXACT_ONLINE twin
#else
#define GUR_EXACT_ONLINE online
#endif

namespace gur::exact {

/// Default working precision, in bits: t = tan(φ/2) is rounded to this many
/// significant bits (so |φ_t − φ| ≲ 2^−bits·|φ|) and the MPFI enclosures are
/// computed at this precision.
inline constexpr unsigned kDefaultBits = 128;
/// The smallest precision accepted (smaller requests are raised to it).
inline constexpr unsigned kMinBits = 64;

/// A certified enclosure of a real number: lo ≤ value ≤ hi, both finite or
/// infinite, lo ≤ hi. A point enclosure (lo == hi) means the value is that
/// double exactly.
///
/// The tails refine the ends below a double's resolution: the value lies in
/// [lo + lo_tail, hi + hi_tail] (real sums), with 0 ≤ lo_tail and
/// hi_tail ≤ 0, both finite. Computed enclosures (of an MPFI interval at
/// the reference's precision) carry them, so an enclosure narrower than an
/// ulp keeps its precision when it is compared (gur::compare) or fed back
/// into the reference; an enclosure built from two doubles has zero tails,
/// and [lo, hi] alone is always a valid, coarser enclosure.
struct Enclosure {
  double lo = 0.0;
  double hi = 0.0;
  double lo_tail = 0.0;
  double hi_tail = 0.0;

  constexpr bool contains(double v) const noexcept { return lo <= v && v <= hi; }
  constexpr double width() const noexcept { return hi - lo; }
  /// Whether every value of the enclosure is > 0 (resp. < 0).
  constexpr bool positive() const noexcept { return lo > 0.0; }
  constexpr bool negative() const noexcept { return hi < 0.0; }
  friend constexpr bool operator==(const Enclosure&, const Enclosure&) = default;
};

/// A certified enclosure of a point: a box.
struct EnclosedPoint {
  Enclosure x;
  Enclosure y;
  friend constexpr bool operator==(const EnclosedPoint&, const EnclosedPoint&) = default;
};

/// Why an input was refused. Only under `ok` are the results meaningful.
/// The reference has no magnitude limits: any finite double is accepted.
enum class InputStatus : std::uint8_t {
  ok,
  not_finite,                ///< a NaN or an infinity among the inputs
  negative_radius,           ///< an ε below zero
  tolerance_exceeds_radius,  ///< ε_te > ε_e (SPEC §3 requires ε_te ≤ ε_e)
  degenerate_edge,           ///< the two endpoints of the contact edge coincide
};

inline namespace GUR_EXACT_ONLINE {

/// "ok", "not_finite", "negative_radius", "tolerance_exceeds_radius",
/// "degenerate_edge".
const char* to_string(InputStatus s) noexcept;

/// The rational orientation the reference works at for a double φ.
struct Orientation {
  double phi = 0.0;  ///< the double asked for
  unsigned bits = kDefaultBits;
  std::string t;  ///< t = tan(φ_t/2), exactly, as "p/q"
  /// cos φ_t = (1 − t²)/(1 + t²) and sin φ_t = 2t/(1 + t²), exactly.
  std::string cos;
  std::string sin;
  /// An upper bound on |φ_t − φ| modulo 2π (0 exactly when φ_t = φ). The
  /// bound is |φ_t − φ| ≤ 2·|t − tan(φ/2)|, the derivative of 2·atan being at
  /// most 2, with tan(φ/2) enclosed by MPFI.
  double delta = 0.0;
  bool exact = true;  ///< φ_t == φ (only φ = 0, ±0)
};

/// The rational orientation for φ at `bits` bits. Throws
/// std::invalid_argument for a non-finite φ.
Orientation orientation(double phi, unsigned bits = kDefaultBits);

/// The exact rational value of a double, as "p/q" (or "p" for an integer).
/// Throws std::invalid_argument for a non-finite value.
std::string rational_string(double v);

/// A certified enclosure of the rational or algebraic number written as
/// rational_string() or as "a + b*sqrt(k)" (the forms the reference
/// returns), at `bits` bits. For tests and for callers that keep an exact
/// value and want it tighter. Throws std::invalid_argument on other text.
Enclosure enclose(const std::string& exact_value, unsigned bits = kDefaultBits);

/// The exact sign of x − y for two values written as above (each may have
/// its own radicand): −1, 0 or 1, by rational arithmetic only. Throws
/// std::invalid_argument on other text.
int compare_exact(const std::string& x, const std::string& y);

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
