// The simulation's own accuracy, measured with gur's C-space: how deep a
// simulated configuration c = (x, y, φ) lies inside the actual C-obstacle
// CB(φ) = B ⊕ (−R(φ)A) of SPEC §2.
//
// depth(c) = the distance from (x, y) to the boundary of CB(φ) when (x, y)
// is inside CB(φ) (the smallest translation at fixed φ that separates the
// actual interiors: the translational penetration depth), 0 outside.
//
// How: the float C-slice at φ (fast::compute_slice, boundary only), which is
// certified against the exact slice whenever it says so (not uncertain):
// then its boundary pieces are the exact slice's, with every vertex within
// its `err` per coordinate of the exact vertex at φ. Inside is the winding
// number of the pieces (CB on their left) about (x, y); the depth is the
// distance to the nearest piece. Error bound (`error`):
// √2·max vertex err + 8u·(|x| + |y| + the largest vertex coordinate):
// |depth − exact depth| ≤ error, except that a point within `error` of the
// boundary may be classified on the wrong side (its depth is then ≤ error
// either way). When the float slice is uncertain (an orientation at which a
// decision ties: parallel edges, three C-faces through a point), the exact
// slice at the rational t nearest tan(φ/2) (|Δt| ≤ 10⁻¹²·max(1, |t|)) is
// used instead, with its channel pieces and isolated vertices counted as
// boundary; its error adds 2·10⁻¹²·max|a| (A's rotation by |Δφ| ≤ 2·10⁻¹²)
// and the rounding of the rational vertices.
//
// Cost: the float slice of the default task is ~8 µs (benchmarks/bench_slice),
// the exact one some ms. The last slice is cached and reused while φ is the
// same double; the gauge allocates only when it computes a slice.
#pragma once

#include <cstdint>
#include <memory>

#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"

namespace gur::sim {

struct Penetration {
  double depth = 0.0;     ///< distance to ∂CB(φ) when inside, else 0
  double error = 0.0;     ///< bound on |depth − exact depth| (see above)
  double distance = 0.0;  ///< distance from (x, y) to ∂CB(φ), inside or not
  bool inside = false;
  enum class Source : std::uint8_t { float_slice, exact_slice } source = Source::float_slice;
};

class PenetrationGauge {
 public:
  /// Precondition: `actual` is a valid task (fast::validate).
  explicit PenetrationGauge(const fast::Task& actual);
  ~PenetrationGauge();
  PenetrationGauge(PenetrationGauge&&) noexcept;
  PenetrationGauge& operator=(PenetrationGauge&&) noexcept;

  Penetration measure(const fast::Config& c);
  /// How many slices were computed, and how many of them exact.
  std::uint64_t slices_computed() const noexcept;
  std::uint64_t exact_slices_computed() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-off: PenetrationGauge(actual).measure(c).
Penetration penetration(const fast::Task& actual, const fast::Config& c);

}  // namespace gur::sim
