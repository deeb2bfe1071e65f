// One observation of a basic contact in the exact reference (SPEC §3): the
// nominal contact vertex and contact edge placed at the observed
// configuration c_o = (x_o, y_o, φ_o). The exact twin of
// gur/fast/uncertainty.hpp: same names, same fields where they mean the same,
// enclosures where the float path has a value and a bound.
//
// Frames (SPEC §1–§3): type-B: the vertex is A's (in {T}, placed by c_o), the
// edge B's (in {W}); type-A: the edge is A's (placed), the vertex B's (in
// {W}). The reference works in the edge's own frame, where the edge does not
// move ({W} for type-B, {T} for type-A), with the vertex expressed in it:
// the geometry of an observation is then rational at the rational
// orientation φ_t of φ_o (numbers.hpp), and exactly one point, the vertex,
// depends on φ. Between φ_t and φ_o it moves by at most
//   η = h·|φ_t − φ_o|,  h = |p_T| (type-B) or |V − (x_o, y_o)| (type-A),
// which every enclosure below carries (docs/exact-reference.md, "φ").
#pragma once

#include "gur/exact/numbers.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

/// One observation of a basic contact, placed at c_o (enclosures at the
/// double φ_o). The exact twin of gur::fast::ObservedContact.
struct ObservedContact {
  InputStatus input = InputStatus::ok;
  fast::ContactType type = fast::ContactType::B;
  fast::Config c_o;
  Orientation orientation;  ///< the rational φ_t of φ_o
  EnclosedPoint a;          ///< edge start V_a (vertex j of the edge's polygon), in {W}
  EnclosedPoint b;          ///< edge end V_b (vertex j+1), in {W}
  EnclosedPoint v;          ///< contact vertex V, in {W}
  fast::Vec2 a_own;         ///< the edge's endpoints in its own frame, as in the task
  fast::Vec2 b_own;
  double eps_e = 0.0;   ///< ε_e of the edge (the larger of its endpoints')
  double eps_te = 0.0;  ///< ε_te of the edge
  double eps_v = 0.0;   ///< ε_v of the vertex
  Enclosure l0;         ///< |b_own − a_own|
  /// ψ_W(φ_o) and ψ_T(φ_o), ψ_W = ψ_T + φ_o + π (2): angles in (−π, π],
  /// enclosed modulo 2π (an end of an enclosure of ±π may pass ±π).
  Enclosure psi_W;
  Enclosure psi_T;
  /// The vertex in the edge's own frame at φ_t, exactly ("p/q").
  std::string v_own_x;
  std::string v_own_y;
  /// An upper bound on η, the vertex's displacement between φ_t and φ_o.
  double eta = 0.0;
};

/// Checks the inputs (finite, ε ≥ 0, ε_te ≤ ε_e, a non-degenerate edge) and
/// places the features at c_o. `f` is read for its task coordinates and
/// radii only (f.vertex.p, f.edge.a, f.edge.b, the ε's); its float-derived
/// fields are ignored.
ObservedContact observe_contact(const fast::ContactFeatures& f, const fast::Config& c_o,
                                unsigned bits = kDefaultBits);

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
