#include "gur/fast/task.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace gur::fast {

VertexFeature vertex_feature(const Polygon& poly, std::size_t i) {
  VertexFeature v;
  v.index = static_cast<std::uint32_t>(i);
  v.p = poly.vertices[i];
  v.eps = poly.eps[i];
  v.eps_t = poly.eps_t[i];
  v.h = norm(v.p);
  // + 0.0 turns a −0 into +0 (round to nearest), keeping γ in (−π, π].
  v.gamma = std::atan2(v.p.y + 0.0, v.p.x);
  return v;
}

EdgeFeature edge_feature(const Polygon& poly, std::size_t j) {
  const std::size_t n = poly.size();
  const std::size_t k = (j + 1) % n;
  EdgeFeature e;
  e.index = static_cast<std::uint32_t>(j);
  e.a = poly.vertices[j];
  e.b = poly.vertices[k];
  const Vec2 v = e.b - e.a;
  e.length = norm(v);
  e.direction = (1.0 / e.length) * v;
  // + 0.0 turns −0 components into +0 (round to nearest), so that ψ lies in
  // (−π, π] (atan2(−0, −1) would be −π) and d is never printed as −0.
  const Vec2 outward = perp_cw(e.direction);
  e.normal = {outward.x + 0.0, outward.y + 0.0};
  e.psi = std::atan2(e.normal.y, e.normal.x);
  e.d = dot(e.a, e.normal) + 0.0;
  e.eps = std::max(poly.eps[j], poly.eps[k]);
  e.eps_t = std::max(poly.eps_t[j], poly.eps_t[k]);
  e.orientation_bounded = e.length > 2.0 * e.eps;
  return e;
}

std::string label(const Contact& c) {
  const std::string k = std::to_string(c.object);
  if (c.type == ContactType::B) {
    return "B:A.v" + std::to_string(c.vertex) + "-B" + k + ".e" + std::to_string(c.edge);
  }
  return "A:A.e" + std::to_string(c.edge) + "-B" + k + ".v" + std::to_string(c.vertex);
}

namespace {

// Consumes `lit` from the front of `s`.
bool eat(std::string_view& s, std::string_view lit) {
  if (s.substr(0, lit.size()) != lit) return false;
  s.remove_prefix(lit.size());
  return true;
}

// Consumes a decimal index (no sign, no leading '+', at least one digit).
bool eat_index(std::string_view& s, std::uint32_t& out) {
  if (s.empty() || s.front() < '0' || s.front() > '9') return false;
  const auto* first = s.data();
  const auto* last = s.data() + s.size();
  const auto r = std::from_chars(first, last, out);
  if (r.ec != std::errc{}) return false;
  s.remove_prefix(static_cast<std::size_t>(r.ptr - first));
  return true;
}

}  // namespace

std::optional<Contact> parse_label(std::string_view s) {
  Contact c;
  if (eat(s, "B:A.v")) {
    c.type = ContactType::B;
    if (!eat_index(s, c.vertex) || !eat(s, "-B") || !eat_index(s, c.object) || !eat(s, ".e") ||
        !eat_index(s, c.edge)) {
      return std::nullopt;
    }
  } else if (eat(s, "A:A.e")) {
    c.type = ContactType::A;
    if (!eat_index(s, c.edge) || !eat(s, "-B") || !eat_index(s, c.object) || !eat(s, ".v") ||
        !eat_index(s, c.vertex)) {
      return std::nullopt;
    }
  } else {
    return std::nullopt;
  }
  if (!s.empty()) return std::nullopt;
  return c;
}

bool in_range(const Task& task, const Contact& c) noexcept {
  if (c.object >= task.statics.size()) return false;
  const Polygon& b = task.statics[c.object];
  if (c.type == ContactType::B) return c.vertex < task.moving.size() && c.edge < b.size();
  return c.edge < task.moving.size() && c.vertex < b.size();
}

std::vector<Contact> enumerate_contacts(const Task& task) {
  std::vector<Contact> out;
  std::size_t total = 0;
  for (const Polygon& b : task.statics) total += 2 * task.moving.size() * b.size();
  out.reserve(total);
  const auto na = static_cast<std::uint32_t>(task.moving.size());
  for (std::uint32_t i = 0; i < na; ++i) {
    for (std::uint32_t k = 0; k < task.statics.size(); ++k) {
      const auto nb = static_cast<std::uint32_t>(task.statics[k].size());
      for (std::uint32_t j = 0; j < nb; ++j) out.push_back({ContactType::A, j, i, k});
    }
  }
  for (std::uint32_t i = 0; i < na; ++i) {
    for (std::uint32_t k = 0; k < task.statics.size(); ++k) {
      const auto nb = static_cast<std::uint32_t>(task.statics[k].size());
      for (std::uint32_t j = 0; j < nb; ++j) out.push_back({ContactType::B, i, j, k});
    }
  }
  return out;
}

ContactFeatures contact_features(const Task& task, const Contact& c) {
  const Polygon& b = task.statics[c.object];
  ContactFeatures f;
  f.type = c.type;
  if (c.type == ContactType::B) {
    f.vertex = vertex_feature(task.moving, c.vertex);
    f.edge = edge_feature(b, c.edge);
  } else {
    f.vertex = vertex_feature(b, c.vertex);
    f.edge = edge_feature(task.moving, c.edge);
  }
  return f;
}

}  // namespace gur::fast
