#include "kinematics/dh_row.hpp"

#include <cmath>

namespace armbench::kinematics {

Eigen::Isometry3d dh_transform(const DhRow& row, double q) {
  const double theta = row.theta + (row.variable == DhVariable::Theta ? q : 0.0);
  const double d = row.d + (row.variable == DhVariable::D ? q : 0.0);
  const double a = row.a + (row.variable == DhVariable::A ? q : 0.0);
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(row.alpha), sa = std::sin(row.alpha);
  // Closed form of Rz(theta) Tz(d) Tx(a) Rx(alpha) (Fu, Gonzalez & Lee, eq. 2.2-29).
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0.0, sa, ca, d,                  //
      0.0, 0.0, 0.0, 1.0;
  Eigen::Isometry3d t;
  t.matrix() = m;
  return t;
}

}  // namespace armbench::kinematics
