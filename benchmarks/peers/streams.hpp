// The contact streams every estimator of benchmarks/peers/ sees (docs/peers.md,
// "The streams"): an actual geometry drawn inside the tolerances
// (gur/fast/actual.hpp), one basic contact, and up to 50 contacts realized
// with it along a track; the readings are the realized configurations
// (exact) or those moved anywhere within a sensing tolerance δ (SPEC §6).
//   default: the default task, one of the four contacts of its insertion
//            (benchmarks/online_inputs.hpp) along the track of that phase;
//   random:  a random task (online_inputs.hpp's random_task), a random
//            contact, φ swept over 0.2 rad around a random orientation and
//            the contact point slid between two random points of the edge.
// Deterministic for a given seed.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "../online_inputs.hpp"
#include "gur/fast/actual.hpp"
#include "gur/fast/sensing.hpp"
#include "gur/fast/task.hpp"
#include "leuven.hpp"

namespace gur::peers {

using fast::Config;
using fast::Contact;
using fast::RealizedContact;
using fast::SensingTolerance;
using fast::Task;

inline constexpr std::size_t kStreamLength = 50;

enum class Family : std::uint8_t { default_task, random_task };
inline const char* to_string(Family f) { return f == Family::default_task ? "default" : "random"; }

struct Stream {
  Family family = Family::default_task;
  Task task;
  Task actual;
  Contact contact;
  LeuvenModel model;
  /// δ for the readings within a tolerance: δ_p = ε_v/5, δ_φ = δ_p/lever
  /// (so that both terms of ρ = δ_p + lever·δ_φ are equal).
  SensingTolerance delta;
  std::vector<RealizedContact> real;  ///< the actual contacts
  std::vector<Config> exact;          ///< their configurations
  std::vector<Config> sensed;         ///< the same, moved within δ
};

/// A configuration moved uniformly within δ (a disk of radius δ_p, an angle
/// within ±δ_φ), kept inside by a relative 10⁻¹² against rounding.
inline Config within(const Config& c, const SensingTolerance& s, std::mt19937_64& g) {
  const double k = 1.0 - 1e-12;
  const double r = std::sqrt(bench::u01(g)) * s.delta_p * k;
  const double a = 2.0 * M_PI * bench::u01(g);
  const double dphi = (2.0 * bench::u01(g) - 1.0) * s.delta_phi * k;
  return {c.x + r * std::cos(a), c.y + r * std::sin(a), c.phi + dphi};
}

/// Stream `index` of `family` for `seed`.
inline Stream make_stream(Family family, std::uint64_t seed, std::uint64_t index) {
  std::mt19937_64 g(seed * 0x9E3779B97F4A7C15ull + index * 2 + (family == Family::random_task));
  Stream s;
  s.family = family;
  double phi0, phi1, t0, t1;
  if (family == Family::default_task) {
    s.task = fast::default_task();
    // The insertion's phases (online_inputs.hpp insertion_sequence()).
    struct Track {
      Contact c;
      double phi0, phi1, t0, t1;
    };
    static constexpr Track kTracks[] = {
        {bench::kLeftWall, -0.04, -0.017, 0.9, 0.2},
        {bench::kRightSide, -0.02, -0.0025, 0.1, 0.24},
        {bench::kRightWall, 0.0, -0.014, 0.5, 0.85},
        {bench::kBottomV1, 0.0, 0.0007, 0.1, 0.45},
    };
    const Track& tr = kTracks[index % 4];
    s.contact = tr.c;
    phi0 = tr.phi0;
    phi1 = tr.phi1;
    t0 = tr.t0;
    t1 = tr.t1;
  } else {
    s.task = bench::random_task(g);
    const std::vector<Contact> all = fast::enumerate_contacts(s.task);
    s.contact = all[g() % all.size()];
    const double mid = (2.0 * bench::u01(g) - 1.0) * M_PI;
    phi0 = mid - 0.1;
    phi1 = mid + 0.1;
    t0 = 0.05 + 0.9 * bench::u01(g);
    t1 = 0.05 + 0.9 * bench::u01(g);
  }
  s.actual = fast::draw_actual_task(s.task, g).task;
  s.model = LeuvenModel::of(s.task, s.contact);
  s.delta.delta_p = s.model.eps_v / 5.0;
  s.delta.delta_phi = s.delta.delta_p / s.model.lever;
  for (std::size_t i = 0; i < kStreamLength; ++i) {
    const double u = static_cast<double>(i) / static_cast<double>(kStreamLength - 1);
    const RealizedContact r = fast::realize_contact(s.task, s.actual, s.contact,
                                                    phi0 + (phi1 - phi0) * u, t0 + (t1 - t0) * u);
    if (!r.ok) continue;
    s.real.push_back(r);
    s.exact.push_back(r.c);
    s.sensed.push_back(within(r.c, s.delta, g));
  }
  return s;
}

/// The peers' options for a stream (docs/peers.md, "The peers' setup"):
/// σ = bound/3 for the priors; σ_h = ρ/3 on readings within δ (ρ = δ_p +
/// lever·δ_φ, SPEC §6); on exact readings σ_h = ε_v/20, or 10⁻⁶·ε_v for
/// the Kalman filters when `hard` (the closure taken as nearly exact). The
/// particle filter's σ_h is never below ε_v/20.
inline PeerOptions peer_options(const Stream& s, bool sensed, bool hard = false) {
  PeerOptions o;
  const double rho = s.delta.delta_p + s.model.lever * s.delta.delta_phi;
  o.sigma_h = sensed ? rho / o.sigma_divisor : (hard ? 1e-6 : 0.05) * s.model.eps_v;
  o.pf_sigma_h = 0.05 * s.model.eps_v;
  o.pf_jitter = 1e-3;
  return o;
}

}  // namespace gur::peers
