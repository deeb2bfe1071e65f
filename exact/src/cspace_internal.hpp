// Private to gur::exact: what the C-face, C-edge and C-arc code share (the
// contact's features as rationals, the exact C-face line at φ_t, a C-face and
// a C-edge at the double φ as intervals). Defined in cface.cpp and cedge.cpp.
#pragma once

#include "gur/exact/cspace.hpp"
#include "gur/fast/task.hpp"
#include "numeric.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {
namespace detail {

// The task coordinates of a contact.
struct Feat {
  InputStatus input = InputStatus::ok;
  fast::ContactType type = fast::ContactType::B;
  Q2 vertex;  ///< own frame of the vertex ({T} for type-B, {W} for type-A)
  Q2 a;       ///< the edge, own frame
  Q2 b;
};

Feat feat(const fast::ContactFeatures& f);

// The exact C-face line A x + B y = C at φ_t, (A, B) = |e|(cos ψ_W, sin ψ_W).
struct LineQ {
  Q A, B, C;
  Q n2;      ///< A² + B² = |e|²
  Q2 n_own;  ///< the unrotated normal N: (A, B) = N (type-B) or −R(φ_t)·N (type-A)
  fast::ContactType type = fast::ContactType::B;
};

LineQ line_exact(const Feat& f, const Rot& r);

// A C-face at the double φ, as intervals.
struct FaceIv {
  Ival nx, ny, psi, d, dpsi, dd;
  explicit FaceIv(mpfr_prec_t p) : nx(p), ny(p), psi(p), d(p), dpsi(p), dd(p) {}
};

Ival cross_iv(const Ival& ax, const Ival& ay, const Ival& bx, const Ival& by);
FaceIv face_nominal(const Feat& f, const Rot& r, mpfr_prec_t p);
FaceIv face_enclosed(const EnclosedGeometry& g, const Rot& r, mpfr_prec_t p);
CFace to_public(const FaceIv& f, fast::ContactType type, double phi, unsigned bits);

// The intersection of two C-faces at φ and its derivative along φ.
struct EdgeIv {
  bool zero_in_det = false;
  Ival x, y, dx, dy, det;
  explicit EdgeIv(mpfr_prec_t p) : x(p), y(p), dx(p), dy(p), det(p) {}
};

EdgeIv edge_iv(const FaceIv& i, const FaceIv& j, mpfr_prec_t p);

// The exact C-edge at φ_t (CGAL); false when parallel.
bool edge_exact(const LineQ& li, const LineQ& lj, Q2& point);

}  // namespace detail
}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
