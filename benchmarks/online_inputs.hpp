// The inputs of the on-line benchmarks, shared by bench_online.cpp (float),
// bench_exact_online.cpp (the exact reference on the same observations) and
// callgrind_driver.cpp (instruction counts), so that every program times the
// same operations on the same data: the default task, an actual geometry
// drawn inside its tolerances with a fixed seed, and contacts realized with
// it. Everything here runs outside the timed regions.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "gur/fast/actual.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/validate.hpp"

namespace gur::bench {

using namespace gur::fast;

inline constexpr std::uint64_t kSeed = 20261213;
inline constexpr std::size_t kObservations = 1024;

// The default task's contacts (Contact{type, vertex, edge, object}).
inline constexpr Contact kLeftWall{ContactType::B, 0, 5, 0};   // A.v0 on the left wall
inline constexpr Contact kBottomV1{ContactType::B, 1, 4, 0};   // A.v1 on the bottom
inline constexpr Contact kRightWall{ContactType::B, 1, 3, 0};  // A.v1 on the right wall
inline constexpr Contact kRightSide{ContactType::A, 3, 1, 0};  // A's right side on w3

inline double u01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1p-53; }

inline ContactEstimator estimator(const Task& t, const Contact& c) {
  return *ContactEstimator::create(t, c).estimator;
}

// Observations of contact c realized with an actual geometry: orientation in
// [φ_lo, φ_hi], contact point anywhere on the edge.
inline std::vector<Config> realized(const Task& t, const Task& actual, const Contact& c,
                                    double phi_lo, double phi_hi, std::size_t n,
                                    std::mt19937_64& g) {
  std::vector<Config> v;
  v.reserve(n);
  while (v.size() < n) {
    const double phi = phi_lo + (phi_hi - phi_lo) * u01(g);
    const RealizedContact r = realize_contact(t, actual, c, phi, u01(g));
    if (r.ok) v.push_back(r.c);
  }
  return v;
}

// A random valid task: a star-shaped moving polygon and one static polygon,
// radii a few percent of the size (validate() must accept it).
inline Task random_task(std::mt19937_64& g) {
  auto star = [&g](double cx, double cy, double radius) {
    Polygon p;
    const int n = 3 + static_cast<int>(g() % 8);
    const double turn = u01(g);
    for (int i = 0; i < n; ++i) {
      const double th = 2 * M_PI * (i + turn + 0.45 * u01(g)) / n;
      const double r = radius * (0.4 + 0.6 * u01(g));
      p.vertices.push_back({cx + r * std::cos(th), cy + r * std::sin(th)});
    }
    double shortest = INFINITY;
    for (int i = 0; i < n; ++i) {
      const Vec2 d = p.vertices[(i + 1) % n] - p.vertices[i];
      shortest = std::min(shortest, std::hypot(d.x, d.y));
    }
    const double eps = shortest * (0.005 + 0.04 * u01(g));
    p.eps.assign(n, eps);
    p.eps_t.assign(n, eps * u01(g));
    return p;
  };
  for (;;) {
    Task t;
    t.name = "random";
    t.moving = star(0.0, 0.0, 1.0);
    t.statics.push_back(star(3.0, 0.0, 1.0));
    if (!has_errors(validate(t))) return t;
  }
}

// The default task, its actual geometry and realized observations:
//   wall: type-B, A.v0 on the left wall, φ ∈ [−0.05, 0];
//   side: type-A, A's right side on w3, φ ∈ [−0.05, 0].
struct DefaultInputs {
  Task task = default_task();
  ActualTask actual = draw_actual_task(task, kSeed);
  std::vector<Config> wall;
  std::vector<Config> side;
  DefaultInputs() {
    std::mt19937_64 g(kSeed);
    wall = realized(task, actual.task, kLeftWall, -0.05, 0.0, kObservations, g);
    side = realized(task, actual.task, kRightSide, -0.05, 0.0, kObservations, g);
  }
};
inline const DefaultInputs& inputs() {
  static const DefaultInputs in;
  return in;
}

// Random tasks: 64 tasks, one random contact each, 16 realized observations
// per task over every orientation.
struct RandomInputs {
  std::vector<Task> tasks;
  std::vector<Contact> contacts;
  std::vector<std::vector<Config>> obs;
  RandomInputs() {
    std::mt19937_64 g(kSeed + 1);
    for (int k = 0; k < 64; ++k) {
      const Task t = random_task(g);
      const ActualTask a = draw_actual_task(t, g);
      const std::vector<Contact> all = enumerate_contacts(t);
      const Contact c = all[g() % all.size()];
      tasks.push_back(t);
      contacts.push_back(c);
      obs.push_back(realized(t, a.task, c, -M_PI, M_PI, 16, g));
    }
  }
};

// A whole insertion on the default task, with its actual geometry: the peg
// tilted clockwise slides down the left wall on A.v0 (24 observations),
// jams against the corner w3 with its right side (both contacts observed,
// 8 + 8), straightens (A.v1 on the right wall, 8) and lands on the bottom
// (A.v1 on the bottom, 8): 56 observations, each for the estimator of its
// contact (index into insertion_contacts()).
struct InsertionStep {
  std::size_t estimator;
  Config c;
};
inline std::vector<Contact> insertion_contacts() {
  return {kLeftWall, kRightSide, kRightWall, kBottomV1};
}
inline std::vector<InsertionStep> insertion_sequence() {
  const Task& t = inputs().task;
  const Task& actual = inputs().actual.task;
  std::vector<InsertionStep> seq;
  for (int i = 0; i < 24; ++i) {
    const double phi = -0.04 + 0.001 * i;
    seq.push_back({0, realize_contact(t, actual, kLeftWall, phi, 0.9 - 0.03 * i).c});
  }
  for (int i = 0; i < 8; ++i) {
    const double phi = -0.02 + 0.0025 * i;
    seq.push_back({0, realize_contact(t, actual, kLeftWall, phi, 0.2).c});
    seq.push_back({1, realize_contact(t, actual, kRightSide, phi, 0.1 + 0.02 * i).c});
  }
  for (int i = 0; i < 8; ++i) {
    seq.push_back({2, realize_contact(t, actual, kRightWall, -0.002 * i, 0.5 + 0.05 * i).c});
  }
  for (int i = 0; i < 8; ++i) {
    seq.push_back({3, realize_contact(t, actual, kBottomV1, 0.0001 * i, 0.1 + 0.05 * i).c});
  }
  return seq;
}

// The errata's C-item: A.v1 on the bottom between the right wall and A's
// right side against w3, the face estimator having observed the actual
// contact; 256 configurations on the C-item for v_t.
struct ArcInputs {
  ContactEstimator face = estimator(inputs().task, kBottomV1);
  ContactEstimator first = estimator(inputs().task, kRightWall);
  ContactEstimator second = estimator(inputs().task, kRightSide);
  Config n_i, n_g;
  std::vector<Config> current;
  ArcInputs() {
    const Task& t = inputs().task;
    auto on_item = [&](double phi, double alpha) {
      const CEdge e1 = cedge(face.nominal_geometry(), first.nominal_geometry(), phi);
      const CEdge e2 = cedge(face.nominal_geometry(), second.nominal_geometry(), phi);
      const Vec2 p = e1.point + alpha * (e2.point - e1.point);
      return Config{p.x, p.y, phi};
    };
    n_i = on_item(-0.05, 0.25);
    n_g = on_item(-0.08, 0.75);
    face.observe(realize_contact_near(t, inputs().actual.task, kBottomV1, n_i).c);
    std::mt19937_64 g(kSeed + 2);
    for (int i = 0; i < 256; ++i) {
      const double s = u01(g);
      current.push_back(on_item(-0.05 - 0.03 * s, 0.25 + 0.5 * s));
    }
  }
};

}  // namespace gur::bench
