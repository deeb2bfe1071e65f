// Contact space in double precision: C-faces (1)–(6), C-edges (7), C-arcs
// (8)–(9) and their tangent v_t, for nominal and for estimated (modified,
// (31)–(34)) contact geometry alike. Definitions and conventions: SPEC §1–§2,
// §4; the derivations of every bound are in docs/float-cspace.md and beside
// the code in float/src/c{face,edge,arc}.cpp.
//
// One representation, two uses. A basic contact's geometry is a
// ContactGeometry: the contact vertex in its own frame and the contact edge's
// supporting line n·p = d in the edge's own frame. contact_geometry(features)
// builds the nominal one; the estimator builds the estimated one from the
// estimated vertex and the estimated edge (normal angle ψ + β_e, distance
// d_e) with estimated_geometry(nominal, vertex, β_e, d_e). (31)–(34) are then
// the very same functions, cface / cedge / carc, on the estimated inputs.
//
// Error bounds. Every result carries an a priori bound on its forward error:
// |value − exact| ≤ err, where exact is the same quantity in real arithmetic
// on the same double inputs (the ContactGeometry doubles, φ as the double
// given, the configurations as given). Where the inputs themselves are
// uncertain (an estimate, or the nominal geometry against the exact line
// through the task's vertices), pass a GeometryError: the bounds then hold
// against the quantity computed from any geometry within those input errors.
// Decisions (parallel or not, on the C-face or not, e₁ = e₂ or not) closer to
// their threshold than their bound return CStatus::uncertain, never a guess.
//
// Everything is noexcept, allocates nothing and is deterministic. A
// non-finite or otherwise invalid input gives CStatus::invalid_input; a value
// or bound that would not be finite gives CStatus::uncertain; an "ok" result
// never holds a NaN.
#pragma once

#include <cstdint>
#include <string_view>

#include "gur/fast/bounds.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"

namespace gur::fast {

/// The outcome of a contact-space computation.
enum class CStatus : std::uint8_t {
  ok,             ///< the result holds, within its bound
  parallel,       ///< the two C-face lines are exactly parallel: no C-edge
  degenerate,     ///< exactly degenerate: e₁ = e₂ (no α), or a zero-length arc (no v_t)
  off_face,       ///< the configuration is certainly farther than the tolerance from the C-face
  uncertain,      ///< a decision is within its error bound of its threshold, or a value overflows
  invalid_input,  ///< a non-finite, out-of-range or inconsistent input
};

/// "ok", "parallel", "degenerate", "off_face", "uncertain", "invalid_input".
std::string_view to_string(CStatus s) noexcept;

// ---------------------------------------------------------------------------
// Basic contact geometry
// ---------------------------------------------------------------------------

/// The geometry of one basic contact, in the frames the contact lives in:
///   type-B (vertex of A against an edge of B): `vertex` is A's vertex in {T};
///          the edge line `edge_normal·p = edge_d` is B's, in {W};
///   type-A (edge of A against a vertex of B): `vertex` is B's vertex in {W};
///          the edge line is A's, in {T}.
/// `edge_normal` is the unit outward normal of the edge's own polygon
/// (the edge direction turned by −90°), (cos ψ, sin ψ) with ψ = ψ_W of (2) for
/// type-B and ψ = ψ_T for type-A; `edge_d` is (3) d_W, resp. (4) d_T.
///
/// The normal is stored as a vector, not as an angle, so that an
/// axis-aligned edge is exact (ψ = ±π/2 as doubles is not), exact parallelism
/// such as the peg-in-hole's at φ = 0 is decidable, and the exact reference
/// works with rational coefficients. It must be unit within
/// kNormalUnitTolerance (|n·n − 1| ≤ 2⁻⁴⁰); the bounds use |n| ≤ 1 + 2⁻⁴⁰.
struct ContactGeometry {
  ContactType type = ContactType::B;
  Vec2 vertex;
  Vec2 edge_normal{0.0, 1.0};
  double edge_d = 0.0;

  friend constexpr bool operator==(const ContactGeometry&, const ContactGeometry&) = default;
};

/// Per-component absolute bounds on the errors of a ContactGeometry's
/// doubles against the geometry they stand for: |vertex.x − true.x| ≤ vertex,
/// likewise .y; each normal component within `normal`; the distance within
/// `d`. All zero (the default) means "the doubles are the geometry".
struct GeometryError {
  double vertex = 0.0;
  double normal = 0.0;
  double d = 0.0;
};

/// |n·n − 1| allowed for a ContactGeometry's edge normal.
inline constexpr double kNormalUnitTolerance = 0x1p-40;
/// Largest |coordinate| or |d| accepted (larger inputs are invalid_input, so
/// that no product in the formulas can overflow).
inline constexpr double kMaxMagnitude = 0x1p500;

/// Whether g is usable: a valid type, finite coordinates within
/// kMaxMagnitude, a unit normal within kNormalUnitTolerance.
bool is_valid(const ContactGeometry& g) noexcept;
/// Whether e is usable: every bound finite and non-negative.
bool is_valid(const GeometryError& e) noexcept;

/// The nominal geometry of a basic contact, from its features: the vertex,
/// the edge's normal `f.edge.normal` and distance `f.edge.d` as they are.
ContactGeometry contact_geometry(const ContactFeatures& f) noexcept;

/// Bounds on how far contact_geometry(f)'s normal and distance are from the
/// exact unit outward normal and distance of the line through f.edge.a and
/// f.edge.b (the vertex is exact): normal 9u per component, distance
/// 11u·(|a.x| + |a.y|), for features computed by edge_feature() (derivation
/// in float/src/cface.cpp). Use it to hold the nominal C-space against an
/// exact reference that starts from the task's vertices.
GeometryError contact_geometry_error(const ContactFeatures& f) noexcept;

/// The geometry whose edge normal has angle `edge_psi` (radians, in the
/// edge's own frame) and distance `edge_d`: normal (cos ψ, sin ψ). An
/// estimated contact can be built this way (vertex = the estimated vertex,
/// in {T} for type-B, in {W} for type-A; edge_psi = ψ + β_e; edge_d = d_e of
/// (29)/(30)), but estimated_geometry() below keeps axis-aligned normals exact.
ContactGeometry contact_geometry(ContactType type, Vec2 vertex, double edge_psi,
                                 double edge_d) noexcept;

/// The error of contact_geometry(type, vertex, psi, d)'s normal against the
/// exact (cos ψ, sin ψ): λ/(1 − λ) per component with λ = kLibmRelative; the
/// vertex and d are taken as given (error 0). Add the estimator's own bounds
/// on the estimate to this before passing it on.
GeometryError contact_geometry_error_from_angle() noexcept;

/// The estimated geometry of a basic contact, for (31)–(34): the nominal
/// edge normal turned by β_e, n_e = R(β_e)·nominal.edge_normal (normal angle
/// ψ + β_e, (31)), the estimated vertex (in the vertex's own frame, as in
/// ContactGeometry) and the estimated distance d_e. Preferred over
/// contact_geometry(type, vertex, ψ + β_e, d_e): at β_e = 0 the normal is the
/// nominal one bit for bit, so an axis-aligned edge stays exact and the
/// certain parallelism of the nominal C-space (φ = 0 on the peg-in-hole)
/// survives in the modified one.
ContactGeometry estimated_geometry(const ContactGeometry& nominal, Vec2 vertex, double beta_e,
                                   double edge_d) noexcept;

/// The error of estimated_geometry()'s normal against the exact
/// R(β_e)·nominal normal: kNormalA = 7u per component, 0 at β_e = 0; the
/// vertex and d are taken as given. Add the estimator's bounds on β_e (per
/// component |Δn| ≤ |Δβ_e|), on the vertex and on d_e.
GeometryError estimated_geometry_error(double beta_e) noexcept;

// ---------------------------------------------------------------------------
// C-faces (1)–(6)
// ---------------------------------------------------------------------------

/// The C-face of one basic contact at orientation φ (SPEC §2): the line
///   x cos ψ_W + y sin ψ_W = d_f(φ)                                      (1)
/// of the positions (x, y) where the vertex, placed by (x, y, φ), lies on the
/// edge's supporting line. ψ_W points into the free side:
///   type-B: ψ_W = ψ (B's outward edge normal), constant;
///           d_f = d_W − n_W·R(φ)p_T  ( = h cos(ψ_W + π − γ − φ) + d_W, (6) );
///   type-A: ψ_W = ψ_T + φ + π (2), i.e. n_W = −R(φ) n_T;
///           d_f = n_W·p_W + d_T     ( = x_v cos ψ_W + y_v sin ψ_W + d_T, (5) ).
/// Derivatives for v_t: dψ_W/dφ = 0 (type-B) or 1 (type-A);
///   type-B: dd_f/dφ = n_W × R(φ)p_T;  type-A: dd_f/dφ = n_W × p_W
/// (× the z component of the cross product).
struct CFace {
  CStatus status = CStatus::invalid_input;  ///< ok or invalid_input
  ContactType type = ContactType::B;
  double phi = 0.0;         ///< the orientation φ it was computed at
  Vec2 normal;              ///< (cos ψ_W, sin ψ_W), computed once
  double normal_err = 0.0;  ///< bound on each component's error
  Bounded psi;              ///< ψ_W = atan2(normal), in [−π, π]; its error is modulo 2π
  Bounded d;                ///< d_f(φ)
  Bounded dpsi_dphi;        ///< dψ_W/dφ: exactly 1 (type-A) or 0 (type-B)
  Bounded dd_dphi;          ///< dd_f/dφ
};

/// The C-face of `g` at φ. `input` bounds the errors of g's doubles (default:
/// none). Bounds (u = 2⁻⁵³, P = |p.x| + |p.y| for the vertex p, derivation in
/// float/src/cface.cpp; constants in namespace cspace_bounds):
///   normal: 0 for type-B, and for type-A at φ = 0 exactly; 7u for type-A;
///   d_f:    2u·|d| + 10u·P (+ 2⁻¹⁰⁷⁰(1 + P) for underflow);
///   dd_f/dφ: 9u·P (+ the same underflow allowance);
///   ψ_W:    1.7·normal_err + 13u;
/// each plus the propagation of `input`: normal += e_n (type-B) or 1.5·e_n
/// (type-A); d_f and dd_f/dφ += 1.42(e_n·P + e_v) + 2e_n·e_v (and e_d for d_f).
CFace cface(const ContactGeometry& g, double phi, const GeometryError& input = {}) noexcept;

/// The signed distance of position (c.x, c.y) from f's line, n·(x, y) − d_f,
/// with its bound (f is taken at f.phi; pass f = cface(g, c.phi)). Positive
/// on the free side. err is +∞ and value 0 when f is not ok.
Bounded cface_residual(const CFace& f, const Config& c) noexcept;

// ---------------------------------------------------------------------------
// C-edges (7)
// ---------------------------------------------------------------------------

/// The intersection of two C-face lines at one orientation, and its
/// derivative along φ:
///   x = (d_i n_jy − d_j n_iy)/det,  y = (n_ix d_j − n_jx d_i)/det,        (7)
///   det = n_i × n_j = sin(ψ_Wj − ψ_Wi),
/// computed from the unit normals (a cross product: no angle difference is
/// rounded), and e' = N⁻¹(d' − N'e), N' the rows ψ'_k·(−n_ky, n_kx).
struct CEdge {
  CStatus status = CStatus::invalid_input;  ///< ok, parallel, uncertain or invalid_input
  Vec2 point;                               ///< the C-edge (x, y) at φ
  double point_err = 0.0;                   ///< bound on each component's error
  Vec2 dpoint_dphi;                         ///< d(x, y)/dφ
  double dpoint_err = 0.0;                  ///< bound on each component's error
  Bounded det;  ///< n_i × n_j, whose |value| ≤ err means "parallel or uncertain"
};

/// The C-edge of two C-faces taken at the same φ (faces of different φ, or
/// not ok, give invalid_input, resp. their own status). parallel: certainly
/// parallel (both normals exactly known, i.e. normal_err = 0, and bitwise
/// equal or opposite); uncertain: |det.value| ≤ det.err, or an overflow;
/// ok: det certainly non-zero, point and derivative within their bounds.
CEdge cedge(const CFace& fi, const CFace& fj) noexcept;

/// The C-edge of basic contacts gi and gj at φ. Also reports `parallel` when
/// the two are certainly parallel for every φ: the same type and bitwise
/// equal or opposite edge normals with no normal error (two type-A contacts
/// on one edge of A or on two opposite edges, two type-B contacts on
/// parallel edges of B).
CEdge cedge(const ContactGeometry& gi, const ContactGeometry& gj, double phi,
            const GeometryError& ei = {}, const GeometryError& ej = {}) noexcept;

// ---------------------------------------------------------------------------
// C-items and C-arcs (8)–(9)
// ---------------------------------------------------------------------------

/// A C-item (SPEC §2): the C-face of `face` between its C-edges
///   e₁(φ) = cedge(face, first, φ),  e₂(φ) = cedge(face, second, φ),
/// the set { e₁ + α(e₂ − e₁) : α ∈ [0, 1] } at each φ of its interval.
/// For a modified C-item (31)–(34), pass estimated geometries and their
/// errors. Which φ-interval the C-item spans is the caller's knowledge.
struct CItem {
  ContactGeometry face;
  ContactGeometry first;
  ContactGeometry second;
  GeometryError face_err{};
  GeometryError first_err{};
  GeometryError second_err{};
};

/// α of a configuration on a C-item, and its distance from the C-face.
struct CAlpha {
  CStatus status = CStatus::invalid_input;
  Bounded alpha;     ///< (c − e₁)·(e₂ − e₁)/|e₂ − e₁|² at φ = c.phi
  Bounded residual;  ///< cface_residual(cface(face, c.phi), c)
};

/// α for configuration c: the projection of (c.x, c.y) onto the line through
/// e₁(c.phi) and e₂(c.phi), so c ≈ e₁ + α(e₂ − e₁); α ∈ [0, 1] on the C-item.
/// status: ok; off_face when |residual| > face_tolerance certainly;
/// uncertain when that decision or e₁ ≠ e₂ is within its bound; degenerate
/// when e₁ = e₂ exactly; parallel when a C-edge does not exist at c.phi;
/// invalid_input. face_tolerance ≥ 0; kInfinity skips the face check (the
/// modified C-arc projects nominal configurations onto the modified C-item).
CAlpha citem_alpha(const CItem& item, const Config& c, double face_tolerance) noexcept;

/// A C-arc (8)–(9) over a C-item from n_i (start) to n_g (goal):
///   c(φ) = e₁(φ) + α(φ)(e₂(φ) − e₁(φ)),
///   α(φ) = α_i + (α_g − α_i)(φ − φ_i)/(φ_g − φ_i),
/// α_i from n_i and α_g from n_g (SPEC; the printed (9) swaps them, see
/// docs/paper-errata.md). Where φ_g = φ_i (bitwise) the arc is a translation
/// at that φ and α is linear in the path parameter s ∈ [0, 1].
struct CArc {
  CItem item;
  Config start;              ///< n_i as given
  Config goal;               ///< n_g as given
  Bounded alpha_start;       ///< α_i
  Bounded alpha_goal;        ///< α_g
  bool translation = false;  ///< φ_g == φ_i
};

struct CArcResult {
  CStatus status = CStatus::invalid_input;  ///< the first non-ok status of the two endpoints
  CArc arc;
};

/// The C-arc from n_i to n_g over `item`; both endpoints checked with
/// citem_alpha(item, ·, face_tolerance).
CArcResult carc(const CItem& item, const Config& n_i, const Config& n_g,
                double face_tolerance) noexcept;

/// A configuration of a C-arc with per-component bounds.
struct CArcPoint {
  CStatus status = CStatus::invalid_input;
  Config c;
  double err_xy = 0.0;   ///< bound on the error of c.x and of c.y
  double err_phi = 0.0;  ///< bound on the error of c.phi
};

/// The point of the arc at orientation φ (a double, taken as exact): (9) then
/// (8). Requires a rotation arc (φ_g ≠ φ_i): on a translation it returns
/// invalid_input (use carc_point). err_phi = 0.
CArcPoint carc_point_at_phi(const CArc& arc, double phi) noexcept;

/// The point at path parameter s (s = 0: n_i's projection, s = 1: n_g's):
/// a translation: φ = φ_i, α = α_i + s(α_g − α_i); a rotation:
/// φ = fl(φ_i + s(φ_g − φ_i)) (err_phi bounds its rounding) and then the
/// point at that double φ, exactly as carc_point_at_phi.
CArcPoint carc_point(const CArc& arc, double s) noexcept;

/// v_t: the unit tangent of the C-arc at the current configuration, pointing
/// from n_i towards n_g, in (x, y, φ), normalized in (x, y, L·φ):
///   x² + y² + (L·phi)² = 1.
/// L is the length that one radian of rotation counts as (a characteristic
/// length of A, see characteristic_length). A rotation arc is evaluated at
/// φ = current.phi (the tangent there is ∝ (dc/dφ, 1)·sign(φ_g − φ_i)); a
/// translation's tangent is constant, sign(α_g − α_i)(e₂ − e₁)/|e₂ − e₁| at
/// φ_i with phi = 0, and only current's finiteness is checked.
struct Tangent {
  CStatus status = CStatus::invalid_input;
  double x = 0.0;
  double y = 0.0;
  double phi = 0.0;      ///< radians per unit of normalized length
  double err_xy = 0.0;   ///< bound on the error of x and of y
  double err_phi = 0.0;  ///< bound on the error of phi
  double length = 0.0;   ///< the L used
};

/// v_t with an explicit L (finite, > 0).
Tangent carc_tangent(const CArc& arc, const Config& current, double length) noexcept;

/// v_t with L = characteristic_length(task.moving).
Tangent carc_tangent(const CArc& arc, const Config& current, const Task& task) noexcept;

/// The largest distance from A's reference point (the origin of {T}) to a
/// vertex of A: how far a point of A moves, at most, per radian of rotation.
/// 0 for an empty polygon.
double characteristic_length(const Polygon& moving) noexcept;

// ---------------------------------------------------------------------------
// The constants of the bounds, for tests and for the exact reference.
// ---------------------------------------------------------------------------
namespace cspace_bounds {
/// |n| ≤ kNormMax for every normal accepted (|n·n − 1| ≤ 2⁻⁴⁰).
inline constexpr double kNormMax = 1.0 + 0x1p-40;
/// d_f: coefficient of |d| (one rounding) and of P = |p.x| + |p.y|.
inline constexpr double kDistanceD = 2.0 * kUnitRoundoff;
inline constexpr double kDistanceP = 10.0 * kUnitRoundoff;
/// dd_f/dφ: coefficient of P.
inline constexpr double kSlopeP = 9.0 * kUnitRoundoff;
/// Type-A normal n_W = −R(φ)n_T, per component (0 at φ = 0 exactly).
inline constexpr double kNormalA = 7.0 * kUnitRoundoff;
/// ψ_W = atan2(n): coefficient of the normal's per-component error, the
/// atan2 rounding, and the normal error above which only |err| = π holds.
inline constexpr double kPsiNormal = 1.7;
inline constexpr double kPsiLibm = 13.0 * kUnitRoundoff;
inline constexpr double kPsiNormalMax = 0x1p-10;
/// Absolute underflow allowance of the C-face formulas (times 1 + P).
inline constexpr double kUnderflow = 0x1p-1070;
/// Propagation of input errors: ≥ √2·kNormMax, and the normal factor of type-A.
inline constexpr double kPropagate = 1.42;
inline constexpr double kPropagateNormalA = 1.5;
/// contact_geometry_error(features): the nominal normal per component, and
/// the nominal distance per unit of |a.x| + |a.y|.
inline constexpr double kNominalNormal = 9.0 * kUnitRoundoff;
inline constexpr double kNominalD = 11.0 * kUnitRoundoff;
/// |φ| below which sin φ is taken as φ and cos φ as 1 (relative error
/// below 2⁻¹⁰⁰⁰, far inside the libm bound), so no libm call sees a tiny
/// or subnormal argument.
inline constexpr double kTinyAngle = 0x1p-500;
}  // namespace cspace_bounds

}  // namespace gur::fast
