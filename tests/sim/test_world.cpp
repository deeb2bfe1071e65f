// gur::sim: the MuJoCo world of an actual task — its geometry, rest, a
// press onto the default task's top surface, a sideways slide with friction,
// the penetration measured with gur's C-space, and determinism.
#include <algorithm>
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>

#include "gur/exact/convex_pieces.hpp"
#include "gur/fast/actual.hpp"
#include "gur/fast/task.hpp"
#include "gur/sim/penetration.hpp"
#include "gur/sim/world.hpp"

using namespace gur;
using fast::Config;
using fast::Vec2;

namespace {

fast::Task actual_task(std::uint64_t seed) {
  return fast::draw_actual_task(fast::default_task(), seed).task;
}

std::unique_ptr<sim::World> make(const fast::Task& t, Config start, sim::WorldOptions o = {}) {
  auto c = sim::World::create(t, start, o);
  INFO(c.message);
  REQUIRE(c.status == sim::WorldStatus::ok);
  REQUIRE(c.world);
  return std::move(c.world);
}

double area(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) a += fast::cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

// Convex hull (monotone chain) of points, CCW.
std::vector<Vec2> hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && fast::cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && fast::cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

constexpr double kEps = 0.05;  // the default task's ε

}  // namespace

TEST_CASE("sim: the model's geometry is the actual polygons' convex pieces", "[sim]") {
  for (std::uint64_t seed : {0u, 1u, 2u, 3u}) {
    // seed 0: the nominal task (its peg is a box), others: actual tasks.
    const fast::Task t = seed == 0 ? fast::default_task() : actual_task(seed);
    const Config start{-15.0, 1.0, 0.0};
    auto w = make(t, start);
    INFO("seed " << seed);
    const auto geoms = w->compiled_geoms();
    REQUIRE(geoms.size() == w->pieces().size());
    const double hz = 0.5 * w->options().thickness;
    // Per polygon: every corner of every geom is a vertex of the polygon
    // (placed by the start configuration for A), the union of the corners is
    // all the polygon's vertices, and the areas add up to the polygon's.
    auto polygon_of = [&](const sim::GeomOwner& o) -> std::vector<Vec2> {
      if (!o.moving) return t.statics[o.object].vertices;
      std::vector<Vec2> v;
      for (const auto& p : t.moving.vertices) v.push_back(fast::place(start, p));
      return v;
    };
    std::vector<std::set<std::size_t>> used(t.statics.size() + 1);
    std::vector<double> areas(t.statics.size() + 1, 0.0);
    int boxes = 0;
    for (const auto& g : geoms) {
      const auto poly = polygon_of(g.owner);
      const std::size_t slot = g.owner.moving ? t.statics.size() : g.owner.object;
      // Mesh vertices are floats (MuJoCo stores mesh_vert as float, relative
      // to the mesh's centroid): within 2⁻²³ of the coordinates' magnitude.
      const double tol = g.box ? 1e-12 : 0x1p-23 * 64.0;
      CHECK(g.z_max == Approx(hz).margin(tol));
      CHECK(g.z_min == Approx(-hz).margin(tol));
      for (const auto& c : g.corners) {
        std::size_t best = 0;
        double d = INFINITY;
        for (std::size_t i = 0; i < poly.size(); ++i) {
          const double di = fast::norm(c - poly[i]);
          if (di < d) d = di, best = i;
        }
        CHECK(d <= tol);
        used[slot].insert(best);
      }
      areas[slot] += area(hull(g.corners));
      boxes += g.box;
    }
    CHECK(boxes == (seed == 0 ? 1 : 0));
    for (std::size_t k = 0; k < t.statics.size(); ++k) {
      CHECK(used[k].size() == t.statics[k].size());
      CHECK(areas[k] == Approx(area(t.statics[k].vertices)).epsilon(1e-6));
    }
    CHECK(used.back().size() == t.moving.size());
    CHECK(areas.back() == Approx(area(t.moving.vertices)).epsilon(1e-6));
    // The model text has what it should.
    const auto& xml = w->model_xml();
    CHECK(xml.find("integrator=\"implicit\"") != std::string::npos);
    CHECK(xml.find("multiccd=\"enable\"") != std::string::npos);
    CHECK(xml.find("axis=\"0 0 1\"") != std::string::npos);
  }
}

TEST_CASE("sim: refused inputs say why", "[sim]") {
  sim::WorldOptions bad;
  bad.timeconst = 1e-4;  // < 2·timestep
  auto c = sim::World::create(fast::default_task(), {}, bad);
  CHECK(c.status == sim::WorldStatus::invalid_options);
  CHECK(!c.world);
  fast::Task cw = fast::default_task();
  std::reverse(cw.statics[0].vertices.begin(), cw.statics[0].vertices.end());
  c = sim::World::create(cw, {0, 10, 0}, {});
  CHECK(c.status == sim::WorldStatus::invalid_task);
  CHECK(c.message.find("static[0]") != std::string::npos);
}

TEST_CASE("sim: A at rest without a command stays put", "[sim]") {
  const fast::Task t = actual_task(3);
  const Config start{-15.0, 1.0, 0.01};
  auto w = make(t, start);
  for (int k = 0; k < 2000; ++k) w->step();
  CHECK(w->configuration() == start);
  CHECK(w->contact_count() == 0);
  CHECK(w->reaction() == sim::Wrench{});
  CHECK(w->time() == Approx(0.2));
}

TEST_CASE("sim: pressed down onto the top surface, the reaction is up and balances the damper",
          "[sim]") {
  for (std::uint64_t seed : {3u, 5u, 7u}) {
    const fast::Task t = actual_task(seed);
    sim::WorldOptions o;
    auto w = make(t, {-15.0, 0.2, 0.0}, o);
    sim::PenetrationGauge gauge(t);
    const double v = 1.0;  // mm/s
    w->set_velocity({0.0, -v, 0.0});
    double pen = 0.0, pen_mj = 0.0, settled = 0.0, settled_mj = 0.0;
    for (int k = 0; k < 4000; ++k) {  // 0.4 s: ~0.17 s to contact, the impact, then settled
      w->step();
      if (w->contact_count() > 0) {
        const double d = gauge.measure(w->contact_configuration()).depth;
        pen = std::max(pen, d);
        pen_mj = std::max(pen_mj, w->mujoco_penetration());
        if (k >= 3000) {
          settled = std::max(settled, d);
          settled_mj = std::max(settled_mj, w->mujoco_penetration());
        }
      }
    }
    INFO("seed " << seed);
    REQUIRE(w->contact_count() > 0);
    const auto r = w->reaction();
    const auto j = w->joint_reaction();
    CHECK(r.fy > 0.0);
    CHECK(r.fy == Approx(o.kv * v).epsilon(0.02));
    CHECK(std::fabs(r.fx) < 1e-3 * r.fy);
    // Quasi-static: the reaction balances the damper's force kv·(v_cmd − v)
    // on every axis (A's inertia is negligible once settled).
    const Config vel = w->velocity();
    const double kvp = w->options().kv_phi;
    CHECK(r.fx == Approx(-o.kv * (0.0 - vel.x)).margin(1e-4 * r.fy));
    CHECK(r.fy == Approx(-o.kv * (-v - vel.y)).epsilon(1e-4));
    CHECK(r.tau == Approx(-kvp * (0.0 - vel.phi)).margin(1e-3 * r.fy));
    // The contact sum and A's joint constraint forces agree.
    CHECK(j.fx == Approx(r.fx).margin(1e-9 * r.fy));
    CHECK(j.fy == Approx(r.fy).epsilon(1e-9));
    CHECK(j.tau == Approx(r.tau).margin(1e-8 * r.fy));
    for (const auto& c : w->contacts()) {
      CHECK(c.normal.y > 0.99);
      CHECK(!c.b.moving);
      CHECK(c.a.moving);
    }
    // Penetration far below ε: the impact at 1 mm/s peaks near 2e-4 mm
    // (ε/250); settled it is below 1e-6 mm.
    CHECK(pen < kEps / 100);
    CHECK(pen_mj < kEps / 100);
    CHECK(settled < 1e-5);
    CHECK(settled_mj < 1e-5);
    // An actual task's edges are never exactly parallel: no exact fallback.
    CHECK(gauge.exact_slices_computed() == 0);
    std::printf(
        "press seed %llu: reaction (%.6g, %.6g, %.6g) contacts %d, penetration: impact C-space "
        "%.3g mm (MuJoCo %.3g), settled C-space %.3g mm (MuJoCo %.3g)\n",
        static_cast<unsigned long long>(seed), r.fx, r.fy, r.tau, w->contact_count(), pen, pen_mj,
        settled, settled_mj);
  }
}

TEST_CASE("sim: sliding sideways, friction opposes the motion (f_x ≈ −μ f_y)", "[sim]") {
  for (std::uint64_t seed : {3u, 5u, 7u}) {
    for (double dir : {1.0, -1.0}) {
      const fast::Task t = actual_task(seed);
      sim::WorldOptions o;
      auto w = make(t, {-15.0, 0.2, 0.0}, o);
      sim::PenetrationGauge gauge(t);
      w->set_velocity({0.0, -1.0, 0.0});
      for (int k = 0; k < 3000; ++k) w->step();
      REQUIRE(w->contact_count() > 0);
      w->set_velocity({dir, -1.0, 0.0});
      for (int k = 0; k < 500; ++k) w->step();  // past the start transient
      w->reset_average();
      double pen = 0.0, max_fy = 0.0;
      const double x0 = w->configuration().x;
      for (int k = 0; k < 5000; ++k) {
        w->step();
        if (w->contact_count() > 0)
          pen = std::max(pen, gauge.measure(w->contact_configuration()).depth);
        max_fy = std::max(max_fy, w->reaction().fy);
      }
      const auto r = w->average_reaction();
      const auto c = w->configuration();
      INFO("seed " << seed << " dir " << dir);
      CHECK((c.x - x0) * dir > 0.0);  // it slid
      CHECK(r.fy == Approx(o.kv * 1.0).epsilon(0.03));
      CHECK(r.fx == Approx(-dir * o.mu * r.fy).epsilon(0.03));
      // The slide speed the damper leaves: (kv − μ f_y)/kv.
      CHECK(std::fabs(c.x - x0) / 0.5 == Approx(1.0 - o.mu).epsilon(0.03));
      // φ is only damped: where the actual bottom edge meets the actual top
      // surface at a corner first, A turns slowly towards flat.
      CHECK(std::fabs(c.phi) < 5e-3);
      CHECK(pen < kEps * 1e-3);
      CHECK(gauge.exact_slices_computed() == 0);
      std::printf(
          "slide seed %llu dir %+g: mean reaction (%.5g, %.5g, %.5g), f_x/f_y %.4f, per-step max "
          "f_y %.4g, contact in %d/%d steps, penetration %.3g mm, phi %.3g\n",
          static_cast<unsigned long long>(seed), dir, r.fx, r.fy, r.tau, r.fx / r.fy, max_fy,
          w->average_contact_steps(), w->average_steps(), pen, c.phi);
    }
  }
}

TEST_CASE("sim: the same inputs give the same trajectory bit for bit", "[sim]") {
  const fast::Task t = actual_task(11);
  auto run = [&] {
    auto w = make(t, {-15.0, 0.1, 0.0});
    std::vector<double> trace;
    for (int k = 0; k < 3000; ++k) {
      w->set_velocity(k < 1500 ? Config{0.0, -1.0, 0.0} : Config{0.8, -1.0, 0.01});
      w->step();
      const auto c = w->configuration();
      const auto r = w->reaction();
      trace.insert(trace.end(), {c.x, c.y, c.phi, r.fx, r.fy, r.tau});
    }
    return trace;
  };
  const auto a = run();
  const auto b = run();
  REQUIRE(a.size() == b.size());
  bool same = true;
  for (std::size_t i = 0; i < a.size(); ++i)
    same = same && std::bit_cast<std::uint64_t>(a[i]) == std::bit_cast<std::uint64_t>(b[i]);
  CHECK(same);
}

TEST_CASE("sim: penetration measured with the C-slice, by hand", "[sim][penetration]") {
  const fast::Task t = fast::default_task();
  const double phi = 0.05;
  // A's vertex 0 (−5, 0) is the lowest point: at y_ref − 5 sin φ. Over the
  // left top surface (y = 0) the C-face is y = 5 sin φ.
  const double face = 5.0 * std::sin(phi);
  sim::PenetrationGauge g(t);
  const auto in = g.measure({-15.0, face - 1e-3, phi});
  CHECK(in.inside);
  CHECK(in.source == sim::Penetration::Source::float_slice);
  CHECK(in.depth == Approx(1e-3).margin(1e-12 + in.error));
  CHECK(in.error < 1e-10);
  std::printf("penetration by hand: depth %.17g (1e-3 expected), error bound %.3g\n", in.depth,
              in.error);
  const auto out = g.measure({-15.0, face + 1e-3, phi});
  CHECK(!out.inside);
  CHECK(out.depth == 0.0);
  CHECK(out.distance == Approx(1e-3).margin(1e-12));
  CHECK(g.slices_computed() == 1);  // cached: same φ
  // Deep inside: the peg's reference point in the hole's wall material.
  const auto deep = g.measure({-20.0, -3.0, phi});
  CHECK(deep.inside);
  CHECK(deep.depth > 1.0);
  // Far away: free.
  CHECK(!g.measure({0.0, 100.0, phi}).inside);
  // The one-off function.
  CHECK(sim::penetration(t, {-15.0, face - 1e-3, phi}).depth == Approx(in.depth));
}
