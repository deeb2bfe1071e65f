// Planar vectors and configurations: the vocabulary types of gur::fast.
//
// Standard library only. Everything here is constexpr or a thin inline
// wrapper so that a controller can use these types without linking anything.
#pragma once

#include <cmath>

namespace gur::fast {

/// A point or a vector of the plane.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  friend constexpr bool operator==(const Vec2&, const Vec2&) = default;
};

constexpr Vec2 operator+(Vec2 a, Vec2 b) noexcept { return {a.x + b.x, a.y + b.y}; }
constexpr Vec2 operator-(Vec2 a, Vec2 b) noexcept { return {a.x - b.x, a.y - b.y}; }
constexpr Vec2 operator-(Vec2 a) noexcept { return {-a.x, -a.y}; }
constexpr Vec2 operator*(double s, Vec2 a) noexcept { return {s * a.x, s * a.y}; }
constexpr Vec2 operator*(Vec2 a, double s) noexcept { return {s * a.x, s * a.y}; }

/// Dot product a·b.
constexpr double dot(Vec2 a, Vec2 b) noexcept { return a.x * b.x + a.y * b.y; }
/// z component of the cross product a×b (positive when b is counter-clockwise of a).
constexpr double cross(Vec2 a, Vec2 b) noexcept { return a.x * b.y - a.y * b.x; }
/// Euclidean norm, without spurious overflow or underflow (std::hypot).
inline double norm(Vec2 a) noexcept { return std::hypot(a.x, a.y); }
/// a turned by +90° (counter-clockwise).
constexpr Vec2 perp_ccw(Vec2 a) noexcept { return {-a.y, a.x}; }
/// a turned by −90° (clockwise): the outward normal direction of a CCW edge.
constexpr Vec2 perp_cw(Vec2 a) noexcept { return {a.y, -a.x}; }
/// The unit vector at angle `angle` (radians) from the +x axis.
inline Vec2 unit(double angle) noexcept { return {std::cos(angle), std::sin(angle)}; }

/// A rotation, stored as its cosine and sine so that a configuration's
/// orientation is evaluated once and reused.
struct Rotation {
  double c = 1.0;
  double s = 0.0;

  static Rotation of(double phi) noexcept { return {std::cos(phi), std::sin(phi)}; }
  constexpr Vec2 apply(Vec2 p) const noexcept { return {c * p.x - s * p.y, s * p.x + c * p.y}; }
  constexpr Vec2 apply_inverse(Vec2 p) const noexcept {
    return {c * p.x + s * p.y, -s * p.x + c * p.y};
  }
};

/// A configuration c = (x, y, φ) of the moving object A: the origin and the
/// orientation (radians, counter-clockwise) of its frame {T} in the world
/// frame {W} (SPEC §1).
struct Config {
  double x = 0.0;
  double y = 0.0;
  double phi = 0.0;

  constexpr Vec2 position() const noexcept { return {x, y}; }
  friend constexpr bool operator==(const Config&, const Config&) = default;
};

/// A point p_T of A, given in {T}, placed in {W} by configuration c:
/// (x, y) + R(φ) p_T (SPEC §1).
inline Vec2 place(const Config& c, Vec2 p_T) noexcept {
  return c.position() + Rotation::of(c.phi).apply(p_T);
}

}  // namespace gur::fast
