// Penetration depth of a simulated configuration in the actual C-obstacle
// (gur/sim/penetration.hpp).
#include "gur/sim/penetration.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <mutex>
#include <vector>

#include "gur/exact/slice.hpp"
#include "gur/fast/slice.hpp"

namespace gur::sim {

namespace {

constexpr double kU = 0x1p-53;

struct Seg {
  fast::Vec2 a;
  fast::Vec2 b;
  bool winds = true;  // a boundary piece (CB on its left); channels do not wind
};

double point_segment(fast::Vec2 p, fast::Vec2 a, fast::Vec2 b) {
  const fast::Vec2 ab = b - a;
  const double l2 = fast::dot(ab, ab);
  double t = l2 > 0.0 ? fast::dot(p - a, ab) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return fast::norm(p - (a + t * ab));
}

}  // namespace

struct PenetrationGauge::Impl {
  fast::Task task;
  bool have = false;
  std::uint64_t phi_bits = 0;
  std::vector<Seg> segs;
  std::vector<fast::Vec2> points;  // isolated vertices (exact fallback)
  double error = 0.0;              // slice part of the bound
  double extent = 0.0;             // largest vertex coordinate
  Penetration::Source source = Penetration::Source::float_slice;
  std::uint64_t computed = 0, exact_computed = 0;
  double radius_a = 0.0;

  void slice_at(double phi) {
    segs.clear();
    points.clear();
    extent = 0.0;
    ++computed;
    fast::SliceOptions so;
    so.decompose_free = false;
    const fast::Slice s = fast::compute_slice(task, phi, so);
    if (!s.uncertain) {
      double err = 0.0;
      for (const auto& v : s.vertices) {
        err = std::max(err, v.err);
        extent = std::max({extent, std::fabs(v.p.x), std::fabs(v.p.y)});
      }
      for (const auto& p : s.pieces)
        segs.push_back({s.vertices[p.source].p, s.vertices[p.target].p, true});
      error = std::sqrt(2.0) * err;
      source = Penetration::Source::float_slice;
      return;
    }
    ++exact_computed;
    // One exact slice at a time, whatever the threads: gur execute runs
    // executions in parallel, and CGAL's lazy kernel shares state.
    static std::mutex exact_mutex;
    const std::lock_guard<std::mutex> lock(exact_mutex);
    const exact::Slice e = exact::compute_slice(task, exact::HalfAngle::near(phi, 1e-12));
    for (const auto& v : e.vertices) {
      const fast::Vec2 p = v.p.approx();
      extent = std::max({extent, std::fabs(p.x), std::fabs(p.y)});
      if (v.isolated) points.push_back(p);
    }
    for (const auto& p : e.pieces) {
      segs.push_back({e.vertices[p.source].p.approx(), e.vertices[p.target].p.approx(),
                      p.kind == exact::PieceKind::boundary});
    }
    // Rounded rational vertices (1 ulp per coordinate) and A rotated by
    // |Δφ| ≤ 2·10⁻¹² (each C-face segment moves by ≤ |Δφ|·|a|).
    error = std::sqrt(2.0) * 2.0 * kU * extent + 2e-12 * radius_a;
    source = Penetration::Source::exact_slice;
  }
};

PenetrationGauge::PenetrationGauge(const fast::Task& actual) : impl_(std::make_unique<Impl>()) {
  impl_->task = actual;
  for (const auto& v : actual.moving.vertices)
    impl_->radius_a = std::max(impl_->radius_a, std::hypot(v.x, v.y));
}
PenetrationGauge::~PenetrationGauge() = default;
PenetrationGauge::PenetrationGauge(PenetrationGauge&&) noexcept = default;
PenetrationGauge& PenetrationGauge::operator=(PenetrationGauge&&) noexcept = default;

std::uint64_t PenetrationGauge::slices_computed() const noexcept { return impl_->computed; }
std::uint64_t PenetrationGauge::exact_slices_computed() const noexcept {
  return impl_->exact_computed;
}

Penetration PenetrationGauge::measure(const fast::Config& c) {
  Impl& s = *impl_;
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(c.phi);
  if (!s.have || bits != s.phi_bits) {
    s.slice_at(c.phi);
    s.have = true;
    s.phi_bits = bits;
  }
  const fast::Vec2 p = c.position();
  double dist = std::numeric_limits<double>::infinity();
  int winding = 0;
  for (const auto& g : s.segs) {
    dist = std::min(dist, point_segment(p, g.a, g.b));
    if (!g.winds) continue;
    const double o = fast::cross(g.b - g.a, p - g.a);
    if (g.a.y <= p.y && p.y < g.b.y && o > 0.0) ++winding;
    if (g.b.y <= p.y && p.y < g.a.y && o < 0.0) --winding;
  }
  for (const auto& q : s.points) dist = std::min(dist, fast::norm(p - q));
  Penetration r;
  r.source = s.source;
  r.distance = dist;
  r.inside = winding != 0;
  r.depth = r.inside ? dist : 0.0;
  r.error = s.error + 8.0 * kU * (std::fabs(p.x) + std::fabs(p.y) + s.extent);
  return r;
}

Penetration penetration(const fast::Task& actual, const fast::Config& c) {
  PenetrationGauge g(actual);
  return g.measure(c);
}

}  // namespace gur::sim
