#pragma once
// The error the inverse kinematics (and anything sampled through it) throws when a target cannot
// be reached: the message names the failed condition with values in mm / degrees.
#include <stdexcept>
#include <string>

namespace armbench::kinematics {

class UnreachableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace armbench::kinematics
