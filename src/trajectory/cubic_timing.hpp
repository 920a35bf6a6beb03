#pragma once
// The rest-to-rest cubic timing law s(tau) = 3 tau^2 - 2 tau^3 on tau in [0, 1]: s(0) = 0,
// s(1) = 1, zero slope at both ends (Craig, Introduction to Robotics, eq. 7.3-7.6 with zero end
// velocities). Used by the point-to-point profile and by each Cartesian segment.
//
// Inputs : normalised time tau (clamped to [0, 1]).
// Outputs: path parameter s and its first and second derivatives with respect to tau.
#include <algorithm>

namespace armbench::trajectory {

struct CubicTiming {
  double s, ds, dds;
};

constexpr CubicTiming cubic_rest_to_rest(double tau) {
  if (tau <= 0.0) return {0.0, 0.0, 0.0};
  if (tau >= 1.0) return {1.0, 0.0, 0.0};
  return {tau * tau * (3.0 - 2.0 * tau), 6.0 * tau * (1.0 - tau), 6.0 - 12.0 * tau};
}

}  // namespace armbench::trajectory
