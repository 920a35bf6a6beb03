#pragma once
// The error a trajectory throws when it is built from bad input (too few points, times not
// strictly increasing, mismatched dimensions, non-finite values, a non-positive sampling rate).
#include <stdexcept>

namespace armbench::trajectory {

class TrajectoryError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace armbench::trajectory
