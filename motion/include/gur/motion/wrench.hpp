// A wrench on A at its reference point: what the controller measures and
// desires, and what gur::sim's world reports. Standard library only.
#pragma once

namespace gur::motion {

/// A wrench on A at its reference point, in {W}: force (fx, fy), torque tau
/// about +z.
struct Wrench {
  double fx = 0.0;
  double fy = 0.0;
  double tau = 0.0;
  friend constexpr bool operator==(const Wrench&, const Wrench&) = default;
};

}  // namespace gur::motion
