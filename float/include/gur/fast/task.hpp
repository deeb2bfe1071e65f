// The task model shared by every part of gur (SPEC §1–§3): the moving
// polygon A in {T}, the static polygons B_k in {W}, per-vertex uncertainty
// radii ε and manufacturing tolerances ε_t, their features, and the basic
// contacts of the task with stable labels.
//
// Building a Task allocates (std::vector, std::string); the on-line path works
// from features extracted once, and allocates nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gur/fast/geometry.hpp"

namespace gur::fast {

/// A simple polygon, vertices counter-clockwise, each with an uncertainty
/// radius ε (the actual vertex lies in the closed disk of radius ε around the
/// nominal one) and a manufacturing tolerance ε_t ≤ ε (SPEC §3).
/// `eps` and `eps_t` have one entry per vertex.
struct Polygon {
  std::vector<Vec2> vertices;
  std::vector<double> eps;
  std::vector<double> eps_t;

  std::size_t size() const noexcept { return vertices.size(); }
  friend bool operator==(const Polygon&, const Polygon&) = default;
};

/// A planar assembly task: A moves (vertices in {T}), the B_k are static
/// (vertices in {W}). `units` is the length unit of every coordinate and
/// radius (informational: gur never converts).
struct Task {
  std::string name;
  std::string units = "mm";
  Polygon moving;
  std::vector<Polygon> statics;

  friend bool operator==(const Task&, const Task&) = default;
};

/// A vertex of a polygon, in the polygon's own frame ({T} for A, {W} for B).
struct VertexFeature {
  std::uint32_t index = 0;
  Vec2 p;              ///< nominal position
  double eps = 0.0;    ///< uncertainty radius ε
  double eps_t = 0.0;  ///< manufacturing tolerance ε_t
  double h = 0.0;      ///< |p|: distance from the frame origin (SPEC §1, (h cos γ, h sin γ))
  double gamma = 0.0;  ///< atan2(p.y, p.x), in (−π, π]
};

/// Edge j of a polygon runs from vertex j to vertex j+1 (mod n), in the
/// polygon's own frame. Its outward normal is the edge direction turned by
/// −90° (SPEC §1).
///
/// Where the two endpoints have different radii, the edge uses the larger
/// one, for ε and for ε_t alike: the model of SPEC §3 has a single ε_e for
/// both endpoint disks, and taking the larger keeps every actual realization
/// inside the model (sound), at the price of a looser bound at the tighter
/// endpoint.
struct EdgeFeature {
  std::uint32_t index = 0;
  Vec2 a;            ///< start vertex (index j)
  Vec2 b;            ///< end vertex (index j+1 mod n)
  Vec2 direction;    ///< unit vector a → b
  Vec2 normal;       ///< unit outward normal, direction turned by −90°
  double psi = 0.0;  ///< orientation of the normal, atan2(normal), in (−π, π]
  double d =
      0.0;  ///< a·normal: oriented distance of the supporting line from the frame origin, (3)/(4)
  double length = 0.0;  ///< nominal length l₀
  double eps = 0.0;     ///< ε_e = max(ε[j], ε[j+1])
  double eps_t = 0.0;   ///< ε_te = max(ε_t[j], ε_t[j+1])
  /// l₀ > 2ε_e: the endpoint disks are disjoint and bound the edge's
  /// orientation. When false, no orientation bound follows from the disks
  /// alone (see β_max).
  bool orientation_bounded = true;
};

VertexFeature vertex_feature(const Polygon& poly, std::size_t i);
EdgeFeature edge_feature(const Polygon& poly, std::size_t j);

/// Type-A: an edge of A against a vertex of B. Type-B: a vertex of A against
/// an edge of B (SPEC §2).
enum class ContactType : std::uint8_t { A, B };

/// A basic contact, named as in the task file format:
///   type B: vertex `vertex` of A against edge `edge` of static object `object`;
///   type A: edge `edge` of A against vertex `vertex` of static object `object`.
struct Contact {
  ContactType type = ContactType::B;
  std::uint32_t vertex = 0;
  std::uint32_t edge = 0;
  std::uint32_t object = 0;

  friend constexpr bool operator==(const Contact&, const Contact&) = default;
};

/// The stable label of a contact: "B:A.v<i>-B<k>.e<j>" for type-B (vertex i of
/// A against edge j of static object k) and "A:A.e<i>-B<k>.v<j>" for type-A.
/// Labels depend only on the indices, so they are stable across runs and
/// tools, and parse_label(label(c)) == c.
std::string label(const Contact& c);
std::optional<Contact> parse_label(std::string_view text);

/// Whether every index of `c` exists in `task`.
bool in_range(const Task& task, const Contact& c) noexcept;

/// Every basic contact of the task, in a fixed order: first all type-A
/// (edge i of A ascending, then object k, then vertex j), then all type-B
/// (vertex i of A, then object k, then edge j).
std::vector<Contact> enumerate_contacts(const Task& task);

/// The features of a basic contact. For type-B the vertex is A's (in {T}) and
/// the edge is B_k's (in {W}); for type-A the edge is A's (in {T}) and the
/// vertex is B_k's (in {W}). Precondition: in_range(task, c).
struct ContactFeatures {
  ContactType type = ContactType::B;
  VertexFeature vertex;
  EdgeFeature edge;
};
ContactFeatures contact_features(const Task& task, const Contact& c);

/// The built-in default task: a planar peg-in-hole (a 10 × 40 peg, a 10.4 wide
/// and 15 deep hole, ε = 0.05, ε_t = 0.01 in mm), the same as
/// examples/peg-in-hole.json.
Task default_task();

}  // namespace gur::fast
