// The Leuven model of one basic contact and Orocos BFL's filters over it
// (docs/peers.md): the established way to estimate contact geometry
// (Bruyninckx, De Schutter, Lefebvre), run on the same streams as gur's
// ContactEstimator by peers_report.cpp and bench_peers.cpp.
//
// State x = (dv_x, dv_y, β, e), static:
//   dv  the contact vertex's deviation from nominal, in its own frame ({T}
//       for type-B, {W} for type-A);
//   β   the contact edge's orientation deviation (its normal is R(β)·n₀);
//   e   the edge's offset: the actual supporting line is
//       { p : R(β)n₀ · (p − m₀) = e }, m₀ the nominal edge's midpoint, both
//       in the edge's own frame.
// Closure equation (the placed vertex lies on the actual edge line), an
// implicit measurement h(x; c) = 0 with the observed configuration c as the
// sensing parameter:
//   type-B  h = R(β)n₀ · (t + R(φ)(v₀ + dv) − m₀) − e        (edge in {W})
//   type-A  h = R(β)n₀ · (R(−φ)(v₀ + dv − t) − m₀) − e       (edge in {T})
// with t = (x, y). This header has no BFL types (BFL's headers stay inside
// leuven.cpp, the one translation unit that includes them).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "gur/fast/actual.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"

namespace gur::peers {

using State = std::array<double, 4>;
using Cov = std::array<std::array<double, 4>, 4>;

/// The nominal quantities of one basic contact the model needs.
struct LeuvenModel {
  fast::ContactType type = fast::ContactType::B;
  fast::Vec2 v0;  ///< nominal contact vertex, own frame
  fast::Vec2 a0;  ///< nominal edge endpoints, own frame
  fast::Vec2 b0;
  fast::Vec2 m0;  ///< (a₀ + b₀)/2
  fast::Vec2 n0;  ///< nominal outward unit normal of the edge
  double eps_v = 0.0;
  double eps_e = 0.0;
  double eps_te = 0.0;
  double beta_max = 0.0;
  /// A bound on |∂h/∂φ| over the tolerances: |v₀| + ε_v (type-B); the
  /// largest |endpoint| + ε_e of A's edge (type-A): SPEC §6's lever arm.
  double lever = 0.0;

  static LeuvenModel of(const fast::Task& task, const fast::Contact& c);
};

/// h(x; c); grad (when not null) receives ∂h/∂x.
double closure(const LeuvenModel& m, const State& x, const fast::Config& c, State* grad = nullptr);

/// The actual state of a realized contact (its actual vertex, β and line).
State truth(const LeuvenModel& m, const fast::RealizedContact& r);

/// The contact geometry a state stands for (for the modified C-face (31)–(33)).
fast::ContactGeometry geometry_of(const LeuvenModel& m, const State& x);

/// How the filters are set up (docs/peers.md, "The peers' setup").
struct PeerOptions {
  /// The Gaussian priors' σ = bound / sigma_divisor (ε_v per axis of dv,
  /// β_max for β, ε_e for e): 3 makes each tolerance the 3σ bound.
  double sigma_divisor = 3.0;
  /// σ of h's noise. Readings within δ: ρ/sigma_divisor with
  /// ρ = δ_p + lever·δ_φ (SPEC §6); exact readings: a floor.
  double sigma_h = 0.0;
  /// IEKF iterations per update.
  unsigned iterations = 5;
  /// Particle filter: number of particles, its σ of h (at least sigma_h,
  /// since a likelihood narrower than the particle spacing zeroes every
  /// weight), its resampling threshold (effective sample size, fraction of
  /// the particles) and its process noise σ relative to each prior bound
  /// (the jitter that keeps resampled particles apart).
  unsigned particles = 1000;
  double pf_sigma_h = 0.0;
  double pf_resample = 0.5;
  double pf_jitter = 0.0;
};

/// The same extended Kalman filter written out on fixed-size arrays (no
/// BFL, no allocation): the update BFL's ExtendedKalmanFilter performs,
/// x ← x − K·h, P ← P − K·H·P with K = P·Hᵀ/(H·P·Hᵀ + σ_h²). For the time
/// an EKF of this size costs without a library's overhead, and as a
/// cross-check of how BFL is called (peers_report --check).
struct PlainEkf {
  LeuvenModel model;
  State x{};
  Cov P{};
  double r = 0.0;  ///< σ_h²

  PlainEkf(const LeuvenModel& m, const PeerOptions& o);
  void update(const fast::Config& c_o) noexcept;
};

enum class PeerKind : std::uint8_t { ekf, iekf, pf };
const char* to_string(PeerKind k) noexcept;

/// BFL's ExtendedKalmanFilter, IteratedExtendedKalmanFilter or
/// BootstrapFilter over the model, with the priors of docs/peers.md
/// (Gaussian for the EKFs; for the particle filter, particles drawn from
/// `seed` uniformly in the tolerance disks with the length tolerance).
class PeerFilter {
 public:
  PeerFilter(PeerKind kind, const LeuvenModel& m, const PeerOptions& o, std::uint64_t seed);
  ~PeerFilter();
  PeerFilter(PeerFilter&&) noexcept;
  PeerFilter& operator=(PeerFilter&&) noexcept;

  PeerKind kind() const noexcept;
  /// One observation c_o (the sensing parameter of h = 0). False when BFL
  /// reports a failure (the particle filter's weights all zero).
  bool update(const fast::Config& c_o);
  /// The posterior mean and covariance (the particles' weighted mean and
  /// covariance for the particle filter).
  State mean() const;
  Cov covariance() const;
  /// The particle filter's particles (empty for the Kalman filters).
  std::vector<State> particles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gur::peers
