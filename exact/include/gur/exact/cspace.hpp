// Contact space in the exact reference: C-faces (1)–(6), C-edges (7), C-arc
// points (8)–(9), for the nominal geometry (exact) and for estimated
// geometry given as enclosures (the modified C-faces and C-edges (31)–(34)).
// The exact twin of gur/fast/cspace.hpp.
//
// Nominal, from the definition (SPEC §2): the C-face at φ is the set of
// positions (x, y) where the vertex, placed by (x, y, φ), lies on the edge's
// supporting line. With the edge vector e = b − a in the edge's own frame and
// N = perp_cw(e) (|N| = |e|, pointing out of the edge's polygon):
//   type-B: N·((x, y) + R(φ)p_T) = N·a           → N·(x, y) = N·a − N·R(φ)p_T;
//   type-A: N·(R(φ)ᵀ(V − (x, y))) = N·a          → (−R(φ)N)·(x, y) = −(R(φ)N)·V + N·a.
// At the rational orientation φ_t (numbers.hpp) the line A x + B y = C has
// rational coefficients, (A, B) = |e|·(cos ψ_W, sin ψ_W): returned exactly.
// ψ_W, d_f = C/|e| and the derivatives are enclosed at the double φ itself
// (MPFI on cos φ, sin φ: no orientation gap). The C-edge is the intersection
// of two C-face lines: exact at φ_t (CGAL's Line_2 intersection, exact
// parallelism), enclosed at φ.
//
// Estimated (31)–(34): the same definitions with the estimated vertex (in
// its own frame) and the estimated edge line (normal angle ψ + β_e and
// distance d_e in the edge's own frame), each given as an enclosure; the
// results are enclosures by interval arithmetic.
#pragma once

#include <cstdint>
#include <string>

#include "gur/exact/numbers.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

/// Estimated contact geometry as enclosures, in the frames of
/// gur::fast::ContactGeometry: type-B: the vertex is A's in {T} and the edge
/// line B's in {W}; type-A: the vertex is B's in {W} and the edge line A's
/// in {T}. The edge line is cos(edge_psi)·x + sin(edge_psi)·y = edge_d.
struct EnclosedGeometry {
  fast::ContactType type = fast::ContactType::B;
  EnclosedPoint vertex;
  Enclosure edge_psi;
  Enclosure edge_d;
};

/// The nominal geometry of a contact as (point) enclosures: the vertex as
/// in the task, the edge's outward normal angle and distance enclosed.
EnclosedGeometry enclosed_geometry(const fast::ContactFeatures& f, unsigned bits = kDefaultBits);

/// A C-face at φ.
struct CFace {
  InputStatus input = InputStatus::ok;
  fast::ContactType type = fast::ContactType::B;
  double phi = 0.0;
  Orientation orientation;
  /// Nominal only: the exact line A x + B y = C at φ_t ("p/q").
  bool exact_line = false;
  std::string A;
  std::string B;
  std::string C;
  /// At φ: (cos ψ_W, sin ψ_W), ψ_W (modulo 2π), d_f(φ) (1), dψ_W/dφ (0 or 1
  /// exactly) and dd_f/dφ (type-B: n_W × R(φ)p_T; type-A: n_W × p_W).
  EnclosedPoint normal;
  Enclosure psi;
  Enclosure d;
  Enclosure dpsi_dphi;
  Enclosure dd_dphi;
};

/// The nominal C-face of a contact at φ (f's task coordinates only).
CFace cface(const fast::ContactFeatures& f, double phi, unsigned bits = kDefaultBits);
/// The modified C-face (31)–(33) of estimated geometry at φ.
CFace cface(const EnclosedGeometry& g, double phi, unsigned bits = kDefaultBits);

/// The signed distance n_W·(x, y) − d_f(φ) of configuration c from the
/// nominal C-face at c.phi, exactly at φ_t (`exact_sign`) and enclosed at
/// c.phi. Positive on the free side.
struct CFaceResidual {
  InputStatus input = InputStatus::ok;
  int exact_sign = 0;
  std::string exact;  ///< at φ_t, "a + b*sqrt(k)"
  Enclosure value;
};
CFaceResidual cface_residual(const fast::ContactFeatures& f, const fast::Config& c,
                             unsigned bits = kDefaultBits);
/// The same for a modified C-face (enclosure only).
Enclosure cface_residual(const EnclosedGeometry& g, const fast::Config& c,
                         unsigned bits = kDefaultBits);

/// What a C-edge is. `parallel`: the two C-face lines are exactly parallel
/// (nominal, decided at φ_t). `undetermined`: estimated inputs whose
/// determinant enclosure contains 0.
enum class CEdgeKind : std::uint8_t { point, parallel, undetermined };
const char* to_string(CEdgeKind k) noexcept;

struct CEdge {
  InputStatus input = InputStatus::ok;
  CEdgeKind kind = CEdgeKind::point;
  /// Nominal only: the exact intersection at φ_t ("p/q"), when a point.
  std::string x;
  std::string y;
  /// At φ: the point, its derivative along φ, and det = n_i × n_j.
  EnclosedPoint point;
  EnclosedPoint dpoint_dphi;
  Enclosure det;
  /// The kind decided at φ_t holds at φ (φ_t = φ, or both contacts of the
  /// same type, whose normals do not turn relative to each other, or det's
  /// enclosure at φ excludes 0).
  bool decided_at_phi = true;
};

/// The nominal C-edge of two contacts at φ.
CEdge cedge(const fast::ContactFeatures& fi, const fast::ContactFeatures& fj, double phi,
            unsigned bits = kDefaultBits);
/// The modified C-edge (34) of two estimated contacts at φ.
CEdge cedge(const EnclosedGeometry& gi, const EnclosedGeometry& gj, double phi,
            unsigned bits = kDefaultBits);

/// A C-item (SPEC §2): the C-face of `face` between its C-edges with
/// `first` and `second`.
struct CItem {
  fast::ContactFeatures face;
  fast::ContactFeatures first;
  fast::ContactFeatures second;
};

/// α of configuration c on the C-item at φ = c.phi: the projection
/// (c − e₁)·(e₂ − e₁)/|e₂ − e₁|², exactly at φ_t and enclosed at φ.
struct CAlpha {
  InputStatus input = InputStatus::ok;
  bool degenerate = false;  ///< e₁ = e₂ exactly at φ_t, or a C-edge does not exist
  std::string exact;        ///< at φ_t ("p/q")
  Enclosure alpha;
  Enclosure residual;  ///< cface_residual of c on the item's face, at φ
};
CAlpha citem_alpha(const CItem& item, const fast::Config& c, unsigned bits = kDefaultBits);

/// The C-arc (8)–(9) from n_i to n_g over the item, at orientation φ
/// (φ_i ≠ φ_g): c(φ) = e₁(φ) + α(φ)(e₂(φ) − e₁(φ)), α(φ) = α_i + (α_g −
/// α_i)(φ − φ_i)/(φ_g − φ_i), α_i from n_i and α_g from n_g. Enclosed at φ.
/// With a length scale L (finite, > 0; fast::characteristic_length), also
/// its unit tangent v_t = sign(φ_g − φ_i)·(c'_x, c'_y, 1)/√(|c'|² + L²),
/// c' = dc/dφ = e₁' + α'(e₂ − e₁) + α(e₂' − e₁') (fast::carc_tangent's
/// definition), each component enclosed at φ.
struct CArcPoint {
  InputStatus input = InputStatus::ok;
  bool degenerate = false;
  Enclosure alpha;
  EnclosedPoint position;
  bool has_tangent = false;  ///< a length scale was given
  Enclosure tangent_x;
  Enclosure tangent_y;
  Enclosure tangent_phi;
};
CArcPoint carc_point_at_phi(const CItem& item, const fast::Config& n_i, const fast::Config& n_g,
                            double phi, unsigned bits = kDefaultBits, double length = 0.0);

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
